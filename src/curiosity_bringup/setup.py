# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
from glob import glob

from setuptools import find_packages, setup

package_name = 'curiosity_bringup'

setup(
    name=package_name,
    version='0.2.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # `ros2 launch curiosity_bringup experiment.launch.xml` (docs/launch.md)
        ('share/' + package_name + '/launch', sorted(glob('launch/*.launch.xml'))),
        # the presets' perception and wac parameters that the launch file reads
        ('share/' + package_name + '/config', sorted(glob('config/*.yaml'))),
    ],
    install_requires=['setuptools', 'PyYAML'],
    zip_safe=True,
    maintainer='Curious Cozmo maintainers',
    maintainer_email='maintainers@curious-cozmo.invalid',
    description=(
        'Bring-up of a whole experiment on the simulator: starts every node, shows '
        'progress, ends with the report.'),
    license='Apache-2.0',
    # colcon runs pytest itself; `tests_require` would make it run 0 tests on setuptools >= 72.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'experiment = curiosity_bringup.experiment:main',
            'sweep = curiosity_bringup.sweep:main',
        ],
    },
)
