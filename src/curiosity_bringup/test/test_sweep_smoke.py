# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The real sweep, once: experiment 2 on the paper's arena, seeds 0 and 1, 30 turns, --jobs 2.

It ends with a table of n = 2; the same command again runs nothing. The two runs use
ROS_DOMAIN_IDs base and base + 1: CURIOSITY_SWEEP_TEST_DOMAIN_BASE, else one in the
experiment runner's range 200-230 (never the tests' 100-199, where other packages' tests run
at the same time), kept on this host.
"""

import csv
import os
import subprocess

SWEEP_TIMEOUT_S = 240.0


def _domain_base():
    explicit = os.environ.get('CURIOSITY_SWEEP_TEST_DOMAIN_BASE')
    return int(explicit) if explicit else 200 + os.getpid() % 30


def _sweep(out):
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               ROS_STATIC_PEERS='127.0.0.1', PYTHONUNBUFFERED='1')
    argv = ['ros2', 'run', 'curiosity_bringup', 'sweep', '--presets', 'experiment2',
            '--seeds', '0-1', '--arenas', 'paper_arena', '--turns', '30', '--jobs', '2',
            '--out', str(out), '--domain-base', str(_domain_base())]
    return subprocess.run(argv, env=env, capture_output=True, text=True,
                          timeout=SWEEP_TIMEOUT_S)


def _state(out):
    return sorted((str(p.relative_to(out)), p.stat().st_mtime_ns)
                  for p in (out / 'runs').rglob('*') if p.is_file())


def test_two_runs_make_a_table_of_n2_and_a_second_sweep_runs_nothing(tmp_path):
    out = tmp_path / 'smoke'
    first = _sweep(out)
    assert first.returncode == 0, first.stdout[-3000:] + first.stderr[-3000:]
    assert '2 runs (1 presets x 1 arenas x 2 seeds, 30 turns)' in first.stdout
    assert '2 done, 0 running, 0 failed, 0 left' in first.stdout
    with open(out / 'table.csv', newline='') as stream:
        rows = {(r['arena'], r['preset'], r['metric']): r for r in csv.DictReader(stream)}
    # 30 turns make too few categories for WAC to score (its accuracy is NaN, n = 0): the run's
    # own numbers are there for both seeds.
    assert ('paper_arena', 'experiment2', 'wac_exact_accuracy') in rows
    turns = rows[('paper_arena', 'experiment2', 'turns')]
    assert (turns['n'], turns['mean'], turns['seed_0'], turns['seed_1']) == (
        '2', '30.0', '30.0', '30.0')
    assert rows[('paper_arena', 'experiment2', 'snapshots')]['n'] == '2'
    assert (out / 'table.md').read_text().count('experiment2 (n=2)') == 1
    assert (out / 'table.png').stat().st_size > 10000
    for seed in (0, 1):
        folder = out / 'runs' / 'paper_arena' / 'experiment2' / f's{seed}'
        assert (folder / 'sweep.log').is_file()
        assert len(list(folder.glob('*/report/metrics.json'))) == 1
    before = _state(out)

    second = _sweep(out)
    assert second.returncode == 0, second.stdout[-3000:] + second.stderr[-3000:]
    assert '2 done already, 0 to run' in second.stdout
    assert _state(out) == before                     # nothing ran, nothing was moved
    assert not list(out.glob('runs/*/*/*.failed-*'))
    with open(out / 'table.csv', newline='') as stream:
        again = {(r['arena'], r['preset'], r['metric']): r for r in csv.DictReader(stream)}
    assert again == rows                             # the same table from the same runs
