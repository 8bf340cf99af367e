# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The experiment runner end to end.

`ros2 run curiosity_bringup experiment` starts the five nodes, runs a short experiment (presence
embedder, for speed), stops every process it started and writes the report from the bag; two runs
with one seed record the same turns; and Ctrl-C in the middle of a run leaves no process running
and a bag that reads back.
"""

import pathlib
import re
import signal
import subprocess
import time

from conftest import DOMAIN_ID
import pytest
import yaml

NODES = ('recorder', 'wac', 'bridge', 'perception', 'curiosity')


def _alive(pid):
    try:
        state = pathlib.Path(f'/proc/{pid}/stat').read_text().split()[2]
    except OSError:
        return False
    return state != 'Z'


def _runner(ros_env, out, turns, *extra):
    return subprocess.Popen(
        ['ros2', 'run', 'curiosity_bringup', 'experiment', '--preset', 'experiment2',
         '--turns', str(turns), '--seed', '1', '--embedder', 'presence', '--out', str(out),
         '--domain-id', str(DOMAIN_ID), *extra],
        env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _run(ros_env, out, turns, *extra):
    """Run the experiment runner to its end; return its output, asserting it exited 0."""
    runner = _runner(ros_env, out, turns, *extra)
    try:
        output, _ = runner.communicate(timeout=120)
    finally:
        if runner.poll() is None:
            runner.kill()
            runner.wait()
    assert runner.returncode == 0, output
    return output


def _bag(out):
    bags = [p for p in out.iterdir() if (p / 'metadata.yaml').is_file()]
    assert len(bags) == 1, list(out.iterdir())
    return bags[0]


def test_short_run_end_to_end(ros_env, tmp_path):
    output = _run(ros_env, tmp_path, 20)
    assert re.search(r'turn 20/20 \| \d+ categories \| [\d.]+ turns/s', output), output
    bag = _bag(tmp_path)
    run = yaml.safe_load((bag / 'experiment.yaml').read_text())
    assert sorted(run['pids']) == sorted(NODES)
    assert run['exit_codes'] == dict.fromkeys(NODES, 0), run
    assert not any(_alive(pid) for pid in run['pids'].values())
    assert run['evaluation'] == 'done' and run['embedder'] == 'presence'
    assert f'report: {bag}/report/index.md' in output
    page = (bag / 'report' / 'index.md').read_text()
    for name in ('grid', 'polar', 'progress', 'object_share'):
        assert f']({name}.png)' in page and (bag / 'report' / f'{name}.png').is_file()
    assert '| turns recorded | 20 |' in page
    assert 'WAC evaluation' in page and 'No WAC evaluation' not in page
    for name in NODES:
        assert (bag / 'logs' / f'{name}.log').is_file()
    assert f'logs:   {bag}/logs' in output          # where they end, not where they were
    # The report again, from the bag alone.
    again = subprocess.run(['ros2', 'run', 'curiosity_report', 'report', str(bag),
                            '--out', str(tmp_path / 'again')], env=ros_env, capture_output=True,
                           text=True, timeout=60)
    assert again.returncode == 0, again.stderr
    assert (tmp_path / 'again' / 'grid.png').is_file()


def test_the_same_seed_gives_the_same_turns_in_separate_runs(ros_env, tmp_path):
    # Through five processes and DDS: a goal run twice by a lost response (ros2/rclpy#1123)
    # or any timing-dependent draw would show here as a differing executed motion or frame.
    # The second run spins its nodes with rclpy's Python executors (CURIOSITY_EXECUTOR=rclpy),
    # the first with the default EventsExecutor.
    from curiosity_bag.bag_reader import RunBag
    turns = []
    for name, env in (('first', ros_env), ('second', {**ros_env, 'CURIOSITY_EXECUTOR': 'rclpy'})):
        out = tmp_path / name
        out.mkdir()
        _run(env, out, 40)
        turns.append([(t.goal.rotation_deg, t.goal.distance_mm, t.executed.rotation_deg,
                       t.executed.distance_mm, list(t.predicted_vector), list(t.observed_vector),
                       t.competence, t.region_id, t.frame_index, t.status)
                      for t in RunBag(_bag(out)).turns()])
    assert len(turns[0]) == 40
    assert turns[0] == turns[1]


def test_ctrl_c_stops_everything(ros_env, tmp_path):
    runner = _runner(ros_env, tmp_path, 100000)
    lines = []
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            line = runner.stdout.readline()
            lines.append(line)
            if re.search(r'turn \d+/100000', line) or not line:
                break
        assert any('turn ' in line for line in lines), ''.join(lines)
        runner.send_signal(signal.SIGINT)
        output, _ = runner.communicate(timeout=60)
    finally:
        if runner.poll() is None:
            runner.kill()
            runner.wait()
    output = ''.join(lines) + output
    assert runner.returncode == 130, output
    bag = _bag(tmp_path)
    run = yaml.safe_load((bag / 'experiment.yaml').read_text())
    assert run['interrupted'] and sorted(run['exit_codes']) == sorted(NODES), run
    assert not any(_alive(pid) for pid in run['pids'].values())
    assert (bag / 'report' / 'index.md').is_file()
    assert 'Interrupted (Ctrl-C)' in (bag / 'report' / 'index.md').read_text()


@pytest.mark.parametrize('argv, message', [
    (['--preset', 'bogus'], 'invalid choice'),
    (['--turns', '0'], 'turns >= 1'),
])
def test_bad_arguments(ros_env, argv, message):
    done = subprocess.run(['ros2', 'run', 'curiosity_bringup', 'experiment', *argv], env=ros_env,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and message in done.stderr, done.stderr


def test_the_arena_a_run_asked_for_reaches_its_bag_and_report(ros_env, tmp_path):
    from curiosity_bag.bag_reader import RunBag
    _run(ros_env, tmp_path, 10, '--layout', 'close_pair')
    bag = _bag(tmp_path)
    arena = RunBag(bag).arena
    assert arena['source'].endswith('close_pair.yaml')
    assert [o['name'] for o in arena['layout']['objects']] == ['toy_cat', 'duck', 'elephant']
    assert 0.4 < arena['object_in_view_share'] < 0.55
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())
    custom = meta['rosbag2_bagfile_information']['custom_data']
    assert custom['arena_sha256'] == arena['sha256']
    assert yaml.safe_load((bag / 'experiment.yaml').read_text())['layout'] == arena['source']
    page = (bag / 'report' / 'index.md').read_text()
    assert '`close_pair.yaml`' in page and 'from the arena' in page
