# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
from setuptools import find_packages, setup

package_name = 'grounding'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Curious Cozmo maintainers',
    maintainer_email='maintainers@curious-cozmo.invalid',
    description=(
        'Words-as-Classifiers over the discovered categories: teachable words and '
        'evaluation.'),
    license='Apache-2.0',
    # colcon runs pytest itself; `tests_require` would make it run 0 tests on setuptools >= 72.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'wac = grounding.node:main',
            'evaluate = grounding.cli:evaluate_main',
            'categories = grounding.cli:categories_main',
        ],
    },
)
