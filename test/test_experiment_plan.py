# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The plan of an experiment run (pure): perception per preset, fallbacks said, the commands."""

import pathlib
import re

from curiosity_bringup.experiment_plan import (BAG_TOPICS, Checkpoints, commands, make_plan,
                                               OUR_PERCEPTION, OUR_WAC, parse_overrides,
                                               perception_for, shipped_layouts, unique_run_id)
import pytest
import yaml


def test_baseline_uses_presence():
    params, notes = perception_for('baseline', Checkpoints())
    assert params == {'detector': 'threshold', 'embedder': 'presence'}
    assert len(notes) == 1 and 'YOLO' in notes[0]


def test_experiment3_falls_back_and_says_so():
    params, notes = perception_for('experiment3', Checkpoints())
    assert params == {'detector': 'threshold', 'embedder': 'efficientnet'}
    assert any('SAM' in n for n in notes) and any('DINOv2' in n for n in notes)
    params, notes = perception_for('experiment3', Checkpoints(sam_checkpoint='/m/sam.pth',
                                                              dinov2_model='/m/dino'))
    assert params == {'detector': 'sam', 'sam_checkpoint': '/m/sam.pth', 'embedder': 'dinov2',
                      'dinov2_model': '/m/dino'} and notes == []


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


def test_the_layout_reaches_the_bridge(tmp_path):
    plan = make_plan('experiment2', 0, 5, tmp_path, 'x.yaml', run_id='r1')
    assert plan.layout == ''
    assert not any('layout_file' in a for a in dict(commands(plan))['bridge'])
    layout = tmp_path / 'one_cat.yaml'
    layout.write_text('objects:\n  - name: cat\n    look: cat\n    bearing_deg: 0\n'
                      '    distance_mm: 200\n    size_mm: [80, 95]\n')
    plan = make_plan('experiment2', 0, 5, tmp_path, 'x.yaml', run_id='r1', layout=str(layout))
    assert f'layout_file:={layout.resolve()}' in dict(commands(plan))['bridge']
    # A shipped arena by name.
    paper = make_plan('experiment2', 0, 5, tmp_path, 'x.yaml', layout='paper_arena').layout
    assert paper.endswith('paper_arena.yaml') and paper in map(str, shipped_layouts().values())


@pytest.mark.parametrize('content, message', [
    (None, 'neither a file nor a shipped arena'),
    ('objects:\n  - name: cat\n    look: dragon\n', 'objects[0].look'),
])
def test_a_bad_layout_is_refused_before_anything_starts(tmp_path, content, message):
    layout = tmp_path / 'bad.yaml'
    if content is not None:
        layout.write_text(content)
    with pytest.raises(ValueError, match=re.escape(message)):
        make_plan('experiment2', 0, 5, tmp_path, 'x.yaml', layout=str(layout))


def test_set_overrides_reach_their_node_last(tmp_path):
    overrides = parse_overrides(['perception.positional_features=true', 'wac.C=0.5',
                                 'curiosity.epsilon=0.2', 'wac.negatives=all'])
    assert overrides == {'perception': {'positional_features': True},
                         'wac': {'C': 0.5, 'negatives': 'all'}, 'curiosity': {'epsilon': 0.2}}
    plan = make_plan('experiment2', 0, 5, tmp_path, 'x.yaml', overrides=overrides)
    argv = dict(commands(plan))
    assert argv['perception'][-2:] == ['-p', 'positional_features:=true']
    assert argv['wac'][-4:] == ['-p', 'C:=0.5', '-p', 'negatives:=all']
    assert argv['curiosity'][-2:] == ['-p', 'epsilon:=0.2']
    for bad in ('nodot=1', 'camera.x=1', 'wac.C', 'wac.=1'):
        with pytest.raises(ValueError, match='NODE.NAME=VALUE'):
            parse_overrides([bad])


def test_our_preset_is_experiment2_plus_its_options_and_the_papers_are_not(tmp_path):
    ours = make_plan('experiment2_grounding', 0, 5, tmp_path, 'x.yaml')
    paper = make_plan('experiment2', 0, 5, tmp_path, 'x.yaml')
    assert ours.perception == {**paper.perception, **OUR_PERCEPTION}
    assert ours.wac == OUR_WAC and paper.wac == {}
    assert dict(commands(paper))['wac'][-3:] == ['--ros-args', '-p', 'seed:=0']


def test_the_launch_files_preset_of_ours_holds_the_runners_options():
    # The launch file reads ours from a YAML file, the runner from OUR_*: one must not drift.
    config = yaml.safe_load((pathlib.Path(__file__).parents[1] / 'src' / 'curiosity_bringup' /
                             'config' / 'experiment2_grounding.yaml').read_text())
    assert config['/perception']['ros__parameters'] == OUR_PERCEPTION
    assert config['/wac']['ros__parameters'] == OUR_WAC


def test_the_bridge_streams_no_camera_during_a_run_unless_asked(tmp_path):
    # Each turn's frame comes in the motion's result; a 15 Hz stream nobody reads costs CPU.
    bridge = dict(commands(make_plan('experiment2', 0, 5, tmp_path, 'x.yaml')))['bridge']
    assert 'camera_rate_hz:=0.0' in bridge
    asked = make_plan('experiment2', 0, 5, tmp_path, 'x.yaml',
                      overrides=parse_overrides(['bridge.camera_rate_hz=15.0']))
    assert dict(commands(asked))['bridge'][-2:] == ['-p', 'camera_rate_hz:=15.0']
