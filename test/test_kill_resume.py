# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A run SIGKILLed mid-run and resumed records the uninterrupted run's turns (bench/kill_resume.py).

Experiment 2, seed 0, 45 turns here (the bench's default is 300): the curiosity node is killed
after turn 17 and the run resumed from its bag, then the bridge is killed after turn 32 and
started again 7 s later (longer than the node's 5 s wait for a bridge: a try finds none, and no
goal goes out before the new bridge's robot is put back); every turn of the two bags equals the
uninterrupted run's, the last tree too.
"""

import json
import subprocess
import sys

from conftest import DOMAIN_ID, ROOT


def test_a_run_killed_twice_and_resumed_records_the_uninterrupted_turns(ros_env, tmp_path):
    summary = tmp_path / 'summary.json'
    done = subprocess.run(
        [sys.executable, str(ROOT / 'bench' / 'kill_resume.py'), '--turns', '45',
         '--kill-curiosity-at', '17', '--kill-bridge-at', '32', '--bridge-down-s', '7',
         '--domain-id', str(DOMAIN_ID),
         '--keep', str(tmp_path / 'runs'), '--json', str(summary)],
        env=ros_env, capture_output=True, text=True, timeout=420)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    result = json.loads(summary.read_text())
    assert result['turns_uninterrupted'] == result['turns_interrupted'] == 45
    assert result['equal'] == 45 and result['different_count'] == 0
    assert result['missing'] == [] and result['extra'] == [] and result['last_tree_equal']
    # The parent bag kept every turn the killed node had published (a few more than 17 on a
    # busy machine), and the robot was put back where the resumed run starts and before the
    # motion retried on the new bridge.
    assert 17 <= result['parent_turns_recorded'] < 32
    assert len(result['placed']) >= 2
    # One turn names the restart, though the killed bridge stays in the graph for its lease:
    # the first turn after the kill, or one of the next few on a busy machine.
    assert len(result['restarts_named']) == 1, result
    assert 0 <= result['restarts_named'][0] - result['bridge_killed_after_turn'] <= 3, result
