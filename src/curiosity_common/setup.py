# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
from setuptools import find_packages, setup

package_name = 'curiosity_common'

setup(
    name=package_name,
    version='0.2.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools', 'numpy'],
    zip_safe=True,
    maintainer='Curious Cozmo maintainers',
    maintainer_email='maintainers@curious-cozmo.invalid',
    description=(
        'What several packages of the graph must agree on: topic names, motor bounds, '
        'turn status, the nothing-seen vector, the object-in-view rule, QoS profiles, '
        'the node main() and a race-free ActionClient.'),
    license='Apache-2.0',
    # colcon runs pytest itself; `tests_require` would make it run 0 tests on setuptools >= 72.
    extras_require={'test': ['pytest']},
)
