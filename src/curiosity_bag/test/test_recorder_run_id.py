# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The bag folder of a RunInfo's run id: never outside bag_root (bench/faults.py found it)."""

import re

from curiosity_bag.recorder_node import bag_folder_name
import pytest


def test_a_good_run_id_names_the_folder_as_it_is():
    assert bag_folder_name('20261217T065734Z_experiment2_s0', 'experiment2', 0) == (
        '20261217T065734Z_experiment2_s0', None)


def test_no_run_id_gives_the_id_of_preset_and_seed():
    name, problem = bag_folder_name('', 'experiment2', 7)
    assert re.fullmatch(r'\d{8}T\d{6}Z_experiment2_s7', name) and problem is None


@pytest.mark.parametrize('announced, folder', [
    ('../escaped', 'escaped'),
    ('/tmp/abs', 'tmp-abs'),
    ('a/../../b', 'a-..-..-b'),
    ('run\tid', 'run-id'),
])
def test_a_run_id_that_is_no_folder_name_is_made_one(announced, folder):
    name, problem = bag_folder_name(announced, 'experiment2', 0)
    assert name == folder and "may hold only letters, digits, '_', '.' and '-'" in problem
    assert '/' not in name and name not in ('', '.', '..')


@pytest.mark.parametrize('announced', ['..', '.', '/', '../..', '\t'])
def test_nothing_left_gives_the_id_of_preset_and_seed(announced):
    name, problem = bag_folder_name(announced, 'bad/preset', 3)
    assert re.fullmatch(r'\d{8}T\d{6}Z_bad-preset_s3', name) and problem
