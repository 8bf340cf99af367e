# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
from setuptools import find_packages, setup

package_name = 'curiosity_bag'

setup(
    name=package_name,
    version='0.2.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools', 'PyYAML', 'numpy', 'rosbags', 'mcap'],
    zip_safe=True,
    maintainer='Curious Cozmo maintainers',
    maintainer_email='maintainers@curious-cozmo.invalid',
    description=(
        'The run bag: its layout, writer, reader, run identity and metadata, format '
        'versions, recovery, and the recorder node.'),
    license='Apache-2.0',
    # colcon runs pytest itself; `tests_require` would make it run 0 tests on setuptools >= 72.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'recorder = curiosity_bag.recorder_node:main',
            'reindex = curiosity_bag.recovery:main',
            'upgrade = curiosity_bag.upgrade:main',
        ],
    },
)
