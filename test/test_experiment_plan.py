# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The plan of an experiment run (pure): perception per preset, fallbacks said, the commands."""

import re

from curiosity_bringup.experiment_plan import (BAG_TOPICS, Checkpoints, commands, make_plan,
                                               perception_for, unique_run_id)
import pytest


def test_baseline_uses_presence():
    params, notes = perception_for('baseline', Checkpoints())
    assert params == dict(detector='threshold', embedder='presence')
    assert len(notes) == 1 and 'YOLO' in notes[0]


def test_experiment3_falls_back_and_says_so():
    params, notes = perception_for('experiment3', Checkpoints())
    assert params == dict(detector='threshold', embedder='efficientnet')
    assert any('SAM' in n for n in notes) and any('DINOv2' in n for n in notes)
    params, notes = perception_for('experiment3', Checkpoints(sam_checkpoint='/m/sam.pth',
                                                              dinov2_model='/m/dino'))
    assert params == dict(detector='sam', sam_checkpoint='/m/sam.pth', embedder='dinov2',
                          dinov2_model='/m/dino') and notes == []


def test_clip_and_embedder_override():
    params, notes = perception_for('experiment2', Checkpoints(clip_model='/m/clip'))
    assert params['embedder'] == 'clip' and params['clip_model'] == '/m/clip'
    params, notes = perception_for('experiment1', Checkpoints(), embedder='presence')
    assert params['embedder'] == 'presence'
    assert not any('CLIP' in n for n in notes) and any('--embedder' in n for n in notes)


def test_run_ids_are_the_documented_format_and_never_reuse_a_folder(tmp_path):
    plan = make_plan('experiment2', 4, 20, tmp_path, '/cfg/experiment2.yaml')
    assert re.fullmatch(r'\d{8}T\d{6}Z_experiment2_s4', plan.run_id), plan.run_id
    (tmp_path / 'r1').mkdir()
    assert unique_run_id(tmp_path, 'r1') == 'r1-1'
    (tmp_path / 'r1-1.logs').mkdir()
    assert unique_run_id(tmp_path, 'r1') == 'r1-2'
    assert unique_run_id(tmp_path, 'r2') == 'r2'


def test_commands(tmp_path):
    plan = make_plan('experiment2', 4, 20, tmp_path, '/cfg/experiment2.yaml', run_id='r1')
    argv = dict(commands(plan))
    assert list(argv) == ['recorder', 'wac', 'bridge', 'perception', 'curiosity']
    assert argv['curiosity'][-8:] == ['--params-file', '/cfg/experiment2.yaml', '-p', 'seed:=4',
                                      '-p', 'turns:=20', '-p', 'run_id:=r1']
    # The run's id goes to curiosity only: the recorder learns it from the run's RunInfo.
    assert f'bag_root:={tmp_path}' in argv['recorder']
    assert not any('run_id' in a for a in argv['recorder'])
    assert 'seed:=4' in argv['bridge'] and 'backend:=sim' in argv['bridge']
    assert plan.bag == tmp_path / 'r1' and plan.logs == tmp_path / 'r1.logs'
    plan.recorder = 'bag'
    assert dict(commands(plan))['recorder'] == ['ros2', 'bag', 'record', '-o',
                                                str(tmp_path / 'r1'), *BAG_TOPICS]


@pytest.mark.parametrize('preset, seed, turns',
                         [('bogus', 0, 1), ('baseline', -1, 1), ('baseline', 0, 0)])
def test_bad_plans(preset, seed, turns, tmp_path):
    with pytest.raises(ValueError):
        make_plan(preset, seed, turns, tmp_path, 'x.yaml')
