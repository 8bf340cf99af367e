# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Do `--jobs 1`, `--jobs 2` and a Dask LocalCluster give the same sweep? Same table, same turns.

    source ros2_ws/setup.bash
    python bench/sweep_equivalence.py [--turns 30] [--seeds 0-1] [--arenas paper_arena,close_pair]
                                      [--presets experiment2] [--out /tmp/sweep-equivalence]

Runs the same subset (default 2 seeds x 2 arenas, experiment 2) three times, into
OUT/jobs1, OUT/jobs2 and OUT/dask2 (`ros2 run curiosity_bringup sweep ... --jobs 1`,
`--jobs 2`, `--local-cluster 2`), each from nothing, then compares:

- the tables (curiosity_bringup.sweep_table.compare_tables: every per-seed value of every
  metric, timing columns aside);
- the turns of each run: test/turn_digest.py's digest of each bag, compared with its
  first_difference (integers and goals exactly, embedding-derived values within 1e-6).

A sweep in which a run failed (on a loaded machine the recorder can miss turns, and the run
says so) is run again, resumed, up to --resume times: what the sweep is for. Prints one line per
comparison and the sweeps' wall times, and exits 1 on any difference.
"""

import argparse
import pathlib
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'test'))

from curiosity_bringup.sweep_table import compare_tables  # noqa: E402
from turn_digest import first_difference, turn_digest  # noqa: E402

MODES = {'jobs1': ['--jobs', '1'], 'jobs2': ['--jobs', '2'], 'dask2': ['--local-cluster', '2']}


def _sweep(args, name):
    """Run one mode's sweep from nothing; resume it up to --resume times if a run failed."""
    out = pathlib.Path(args.out) / name
    shutil.rmtree(out, ignore_errors=True)
    argv = ['ros2', 'run', 'curiosity_bringup', 'sweep', '--presets', args.presets, '--seeds',
            args.seeds, '--arenas', args.arenas, '--turns', str(args.turns), '--out', str(out),
            '--domain-base', str(args.domain_base), *MODES[name]]
    seconds, logs = 0.0, []
    for attempt in range(1 + args.resume):
        started = time.monotonic()
        done = subprocess.run(argv, capture_output=True, text=True)
        seconds += time.monotonic() - started
        logs.append(done.stdout + done.stderr)
        print(f'{name}: {"resumed, " if attempt else ""}exit {done.returncode} in '
              f'{time.monotonic() - started:.1f} s ({" ".join(MODES[name])})', flush=True)
        if done.returncode != 1:            # 1: some run failed (its folder set aside)
            break
    (pathlib.Path(args.out) / f'{name}.log').write_text('\n'.join(logs))
    return out, done.returncode, seconds


def _bags(out):
    """Return {arena/preset/s<seed>: bag folder} of a sweep."""
    return {str(p.parent.parent.relative_to(out / 'runs')): p.parent
            for p in sorted((out / 'runs').glob('*/*/s*/*/experiment.yaml'))
            if '.failed-' not in str(p)}


def main(argv=None):
    """Run the three sweeps, compare them, print the result; exit 1 on a difference."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--turns', type=int, default=30)
    parser.add_argument('--seeds', default='0-1')
    parser.add_argument('--arenas', default='paper_arena,close_pair')
    parser.add_argument('--presets', default='experiment2')
    parser.add_argument('--out', default='/tmp/sweep-equivalence')
    parser.add_argument('--domain-base', type=int, default=200)
    parser.add_argument('--resume', type=int, default=1,
                        help='run a sweep again this often when a run failed (default 1)')
    parser.add_argument('--compare-only', action='store_true',
                        help='compare the three sweeps already in --out; run nothing')
    args = parser.parse_args(argv)
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    if args.compare_only:
        results = {name: (pathlib.Path(args.out) / name, 0, 0.0) for name in MODES}
    else:
        results = {name: _sweep(args, name) for name in MODES}
    same = all(code == 0 for _, code, _ in results.values())
    reference_out = results['jobs1'][0]
    reference_bags = _bags(reference_out)
    digests = {run: turn_digest(bag) for run, bag in reference_bags.items()}
    print(f'jobs1: {len(reference_bags)} runs, '
          f'{sum(len(d["turns"]) for d in digests.values())} turns in all')
    for name in ('jobs2', 'dask2'):
        out = results[name][0]
        problems = compare_tables(reference_out / 'table.csv', out / 'table.csv')
        print(f'table jobs1 vs {name}: ' + ('same (timing aside)' if not problems else
                                            f'{len(problems)} differences: ' +
                                            '; '.join(problems[:5])))
        bags = _bags(out)
        if set(bags) != set(reference_bags):
            print(f'runs jobs1 vs {name}: {sorted(reference_bags)} and {sorted(bags)}')
            same = False
        turns_same = True
        for run in sorted(set(bags) & set(reference_bags)):
            difference = first_difference(digests[run], turn_digest(bags[run]))
            if difference:
                turns_same = False
                print(f'turns jobs1 vs {name}, {run}: {difference[:300]}')
        print(f'turns jobs1 vs {name}: ' + ('same in every run' if turns_same else 'DIFFER'))
        same = same and not problems and turns_same
    print('sweep equivalence: ' + ('SAME' if same else 'DIFFERENT') + ' | wall: ' +
          ', '.join(f'{n} {s:.1f} s' for n, (_, _, s) in results.items()))
    return 0 if same else 1


if __name__ == '__main__':
    sys.exit(main())
