# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
import glob

from setuptools import find_packages, setup

package_name = 'cozmo_bridge'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob.glob('config/*.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Curious Cozmo maintainers',
    maintainer_email='maintainers@curious-cozmo.invalid',
    description=(
        'The robot bridge: the simulated Cozmo arena (default) or the real Cozmo through '
        'the Anki SDK, behind a camera topic and motion actions.'),
    license='Apache-2.0',
    # colcon runs pytest itself; `tests_require` would make it run 0 tests on setuptools >= 72.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'bridge = cozmo_bridge.node:main',
            'render_arena = cozmo_bridge.render_arena:main',
        ],
        # What a motor command sees in a layout: the report's arena areas (its view_areas).
        'curiosity.arena_views': [
            'sim = cozmo_bridge.sim.chance:layout_view',
        ],
    },
)
