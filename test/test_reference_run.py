# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The same seed still records the same turns.

The README's main command, experiment 2 with seed 0 for 300 turns through the whole graph (default
perception), against the reference digest test/reference/experiment2_s0_300.json, which a run
recorded before the package split.

A change meant to alter turns says so and updates the reference in the same commit:
    python test/turn_digest.py bags/<its run> > test/reference/experiment2_s0_300.json
"""

import json
import subprocess

from conftest import DOMAIN_ID, ROOT
from turn_digest import first_difference, turn_digest

REFERENCE = ROOT / 'test' / 'reference' / 'experiment2_s0_300.json'


def test_experiment2_seed0_records_the_reference_turns(ros_env, tmp_path):
    done = subprocess.run(
        ['ros2', 'run', 'curiosity_bringup', 'experiment', '--preset', 'experiment2',
         '--turns', '300', '--seed', '0', '--out', str(tmp_path),
         '--domain-id', str(DOMAIN_ID)],
        env=ros_env, capture_output=True, text=True, timeout=480)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    bags = [p for p in tmp_path.iterdir() if (p / 'metadata.yaml').is_file()]
    assert len(bags) == 1, done.stdout
    recorded = json.loads(json.dumps(turn_digest(bags[0])))
    reference = json.loads(REFERENCE.read_text())
    assert first_difference(reference, recorded) == ''
