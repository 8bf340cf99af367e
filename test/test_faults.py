# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The fault-injection suite's quick subset (`python bench/faults.py --quick`, issue 13).

Every kind of fault the suite knows is tried at least once, against the real nodes: each case is
handled cleanly (a start-up error is exit code 2 and one line naming what was wrong; a hostile
message is named in the node's log and the node goes on working; a killed node is started again
and the run finishes), and no recorded turn is lost. The suite waits for log lines, answers and
turns, never for a fixed time; it runs on this session's DDS domain (and the run's on a free one
of the experiment runner's range).
"""

import json
import pathlib
import re
import subprocess
import sys

from conftest import bench_module, DOMAIN_ID, ROOT


faults = bench_module('faults')


def test_the_quick_fault_suite_tries_every_kind_handles_each_cleanly_and_loses_nothing(
        ros_env, tmp_path):
    summary = tmp_path / 'faults.json'
    out = subprocess.run([sys.executable, str(ROOT / 'bench' / 'faults.py'), '--quick',
                          '--domain-id', str(DOMAIN_ID), '--json', str(summary)],
                         env=ros_env, capture_output=True, text=True, timeout=600)
    report = out.stdout[-6000:] + out.stderr[-3000:]
    assert summary.exists(), report
    data = json.loads(summary.read_text())
    rows = {row['kind']: row for row in data['rows']}
    assert list(rows) == list(faults.KINDS) + ['total'], report
    assert all(rows[kind]['tried'] >= 1 for kind in faults.KINDS), report
    not_clean = [f"{c['kind']}: {c['case']}: {c['detail']}" for c in data['cases']
                 if not c['clean']]
    assert not not_clean, '\n'.join(not_clean)
    assert rows['total']['clean'] == rows['total']['tried'] and rows['total']['lost'] == 0
    assert out.returncode == 0, report
    assert '| kind | tried | handled cleanly | data lost |' in out.stdout
    # It removed its temporary folder (logs, bags) at the end.
    folder = re.search(r'\), in (\S+)$', out.stdout.splitlines()[0])
    assert folder and not pathlib.Path(folder.group(1)).exists(), out.stdout[:300]


def test_the_suite_lists_its_kinds_and_refuses_an_unknown_one(ros_env):
    script = str(ROOT / 'bench' / 'faults.py')
    listed = subprocess.run([sys.executable, script, '--list'], env=ros_env,
                            capture_output=True, text=True, timeout=60)
    assert listed.returncode == 0 and listed.stdout.split() == list(faults.KINDS)
    refused = subprocess.run([sys.executable, script, '--kinds', 'kill-bridge,bogus'],
                             env=ros_env, capture_output=True, text=True, timeout=60)
    assert refused.returncode == 2 and 'bogus' in refused.stderr
    assert 'Traceback' not in refused.stderr
