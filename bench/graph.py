# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
End-to-end turns per second through the node graph, and where the time of a turn goes.

    source ros2_ws/setup.bash
    python bench/graph.py [--preset experiment2] [--turns 300] [--seed 0] [--embedder NAME]

Runs `ros2 run curiosity_bringup experiment` (the five nodes, each its own process, on a DDS domain
of its own) into a temporary folder and prints, from its experiment.yaml and its bag:

- turns per second between the first and the last turn the runner saw, and the whole run's
  wall time (start-up, turns, stop, report);
- the wall time of a turn split by the Turn's stage fields: motion (the ExecuteMotion action,
  goal to result), perception (the Perceive call), model (prediction + both updates), and the
  rest (publishing the turn and the tree, DDS, the loop);
- CPU seconds per turn of each process while the turns ran (the recorder's = recording), and
  the recorder's lag: receipt time in the bag minus the Turn's stamp.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile

import yaml


def main():
    """Run the experiment once and print the figures; exit 1 when the run failed."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--preset', default='experiment2')
    parser.add_argument('--turns', type=int, default=300)
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--embedder', default='')
    parser.add_argument('--keep', help='folder to keep the bag in (default: a temporary one)')
    args = parser.parse_args()
    out = pathlib.Path(args.keep or tempfile.mkdtemp(prefix='bench-graph-'))
    argv = ['ros2', 'run', 'curiosity_bringup', 'experiment', '--preset', args.preset,
            '--turns', str(args.turns), '--seed', str(args.seed), '--out', str(out)]
    if args.embedder:
        argv += ['--embedder', args.embedder]
    done = subprocess.run(argv, capture_output=True, text=True)
    bags = [p for p in out.iterdir() if (p / 'experiment.yaml').is_file()]
    if done.returncode != 0 or not bags:
        print(done.stdout[-3000:], done.stderr[-3000:], sep='\n', file=sys.stderr)
        return 1
    bag = bags[0]
    run = yaml.safe_load((bag / 'experiment.yaml').read_text())
    from curiosity_report.bag import read_run
    turns = [t for t in read_run(bag).turns if t.status == 0]
    n = len(turns)
    per_turn = 1.0 / run['turns_per_s'] if run.get('turns_per_s') else None
    stages = {name: statistics.fmean(t.times[i] for t in turns)
              for i, name in enumerate(('motion', 'perception', 'model'))}
    figures = dict(
        preset=args.preset, turns=n, embedder=run['embedder'], detector=run['detector'],
        turns_per_s=run.get('turns_per_s'), startup_s=run.get('startup_s'),
        turns_s=run.get('turns_s'), stop_s=run.get('stop_s'), report_s=run.get('report_s'),
        total_s=run.get('total_s'),
        turn_ms={k: round(1000 * v, 2) for k, v in stages.items()})
    if per_turn:
        figures['turn_ms']['other'] = round(1000 * (per_turn - sum(stages.values())), 2)
        figures['turn_ms']['total'] = round(1000 * per_turn, 2)
    cpu = run.get('cpu_s_during_turns') or {}
    figures['cpu_ms_per_turn'] = {k: round(1000 * v / max(1, n), 2) for k, v in cpu.items()}
    figures['recorder_lag_ms'] = round(1000 * statistics.median(
        t.log_time_s - t.stamp_s for t in turns), 2) if turns else None
    print(json.dumps(figures, indent=1))
    print(f"\n{args.preset}, {n} turns: {figures['turns_per_s']} turns/s end to end; a turn "
          f"{figures['turn_ms'].get('total')} ms = " + ', '.join(
              f'{k} {v} ms' for k, v in figures['turn_ms'].items() if k != 'total'))
    print('CPU per turn: ' + ', '.join(f'{k} {v} ms' for k, v in
                                       figures['cpu_ms_per_turn'].items())
          + f" (recording = the recorder); recorder lag {figures['recorder_lag_ms']} ms")
    print(f'bag: {bag}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
