# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
import glob

from setuptools import find_packages, setup

package_name = 'curiosity_core'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', sorted(glob.glob('config/*.yaml'))),
    ],
    install_requires=['setuptools', 'numpy', 'scipy', 'PyYAML', 'rosbags', 'mcap'],
    zip_safe=True,
    maintainer='Curious Cozmo maintainers',
    maintainer_email='maintainers@curious-cozmo.invalid',
    description=(
        'The Intelligent Adaptive Curiosity loop (interest tree, LWLR sensorimotor model)'
        ' and the turn recorder.'),
    license='Apache-2.0',
    # colcon runs pytest itself; `tests_require` would make it run 0 tests on setuptools >= 72.
    extras_require={'test': ['pytest', 'hypothesis']},
    entry_points={
        'console_scripts': [
            'curiosity = curiosity_core.node:main',
            'recorder = curiosity_core.recorder_node:main',
            'experiment = curiosity_core.experiment:main',
            'report = curiosity_core.report.cli:main',
            'reindex = curiosity_core.recovery:main',
        ],
    },
)
