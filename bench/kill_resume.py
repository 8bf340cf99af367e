# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Kill and resume: a run killed twice mid-run and resumed records the uninterrupted run's turns.

A run whose curiosity node, then whose bridge, is SIGKILLed mid-run and resumed.

    source ros2_ws/setup.bash
    python bench/kill_resume.py [--preset experiment2] [--seed 0] [--turns 300]
                                [--kill-curiosity-at 100] [--kill-bridge-at 200]
                                [--bridge-down-s S] [--domain-id N] [--keep DIR] [--json FILE]

Starts the nodes of the experiment runner's plan (`ros2 run curiosity_bringup experiment`:
recorder, bridge, perception, curiosity; wac is left out, it records nothing), each a process of
its own, on a DDS domain of its own, twice:

1. uninterrupted: the run, whole;
2. interrupted: the same run; once the curiosity node has logged turn --kill-curiosity-at, it
   is SIGKILLed, its recorder is stopped (Ctrl-C) and the run is resumed as docs/nodes.md says
   (a new recorder, `curiosity -p resume_from:=<bag>` for the turns left; bridge and perception
   go on). Once the run is at turn --kill-bridge-at, the bridge is SIGKILLed and started again
   (--bridge-down-s later); the curiosity node's motion times out, and its retry puts the new
   bridge's robot where the turn started (/cozmo/set_pose) before it sends the goal again (no
   goal while no bridge can be placed).

Then it compares every turn of the interrupted run's bags (the run and its resumed child, read
with curiosity_bag's RunBag) with the uninterrupted run's, field by field: indices, goals,
executed motions, capture and final poses, frame indices, regions, categories and statuses
equal; vectors, competence and learning progress within a relative 1e-6 (as the same-seed
reference test); and the interest tree after the last turn. Prints the counts and exits 1 on any
difference, or when a recorded turn was lost.
"""

import argparse
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from curiosity_bag.bag_reader import lineage, RunBag
from curiosity_bringup.experiment_plan import commands, make_plan
from curiosity_core.interest_tree import diff_regions
import numpy as np

EXACT = ('index', 'seed', 'goal', 'goal_was_random', 'executed', 'capture_pose', 'final_pose',
         'frame_index', 'object_present', 'encoder_name', 'region_id', 'category_id',
         'region_count', 'status')
CLOSE = ('predicted_vector', 'observed_vector', 'competence', 'learning_progress')
PAIRS = {'goal': ('rotation_deg', 'distance_mm'), 'executed': ('rotation_deg', 'distance_mm'),
         'capture_pose': ('x_mm', 'y_mm', 'heading_deg'),
         'final_pose': ('x_mm', 'y_mm', 'heading_deg')}


def turn_fields(turn):
    """Return a turn's compared fields as plain values."""
    out = {}
    for name in EXACT + CLOSE:
        value = getattr(turn, name)
        if name in PAIRS:
            value = tuple(float(getattr(value, part)) for part in PAIRS[name])
        elif name.endswith('_vector'):
            value = np.asarray(value, np.float64)
        out[name] = value
    return out


def differences(mine, theirs):
    """Return the names of the fields in which two turns differ."""
    a, b = turn_fields(mine), turn_fields(theirs)
    wrong = [name for name in EXACT if a[name] != b[name]]
    for name in CLOSE:
        x, y = np.atleast_1d(a[name]), np.atleast_1d(b[name])
        if x.shape != y.shape or not np.allclose(x, y, rtol=1e-6, atol=1e-9):
            wrong.append(name)
    return wrong


class Graph:
    """The run's processes, each logging to a file; stopped by pid."""

    def __init__(self, env, logs):
        self.env, self.logs, self.procs = env, logs, {}
        logs.mkdir(parents=True, exist_ok=True)

    def start(self, name, argv, log_name=None):
        log = open(self.logs / f'{log_name or name}.log', 'w')
        self.procs[name] = subprocess.Popen(argv, env=self.env, stdout=log,
                                            stderr=subprocess.STDOUT, start_new_session=True)
        log.close()
        return self.procs[name]

    def log(self, name):
        return (self.logs / f'{name}.log').read_text(errors='replace')

    def wait_for(self, log_name, pattern, timeout, proc=None):
        """Wait until the log matches pattern; False after timeout or when proc exited."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if re.search(pattern, self.log(log_name), re.MULTILINE):
                return True
            if proc is not None and proc.poll() is not None:
                return bool(re.search(pattern, self.log(log_name), re.MULTILINE))
            time.sleep(0.05)
        return False

    def kill(self, name):
        """SIGKILL the named process (and the node under its `ros2 run`)."""
        proc = self.procs.pop(name)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()

    def stop(self, name, timeout=30.0):
        """Ctrl-C the named process; kill it if it is still there after timeout s."""
        proc = self.procs.pop(name)
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
        try:
            return proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            return proc.wait()

    def stop_all(self):
        return {name: self.stop(name) for name in list(self.procs)}


def _turn_line(count):
    return rf'turn {count}/\d+:'


def run_whole(plan, env, logs):
    """Run the uninterrupted run; return its bag folder."""
    graph, planned = Graph(env, logs), dict(commands(plan))
    try:
        for name in ('recorder', 'bridge', 'perception'):
            graph.start(name, planned[name])
        curiosity = graph.start('curiosity', planned['curiosity'] + [
            '-p', 'wait_for_turn_subscribers:=1'])
        if curiosity.wait(timeout=600) != 0:
            raise RuntimeError('the uninterrupted curiosity node failed:\n'
                               + graph.log('curiosity')[-2000:])
        graph.procs.pop('curiosity')
        graph.procs['recorder'].wait(timeout=60)     # it closes its bag at the run's end
        graph.procs.pop('recorder')
    finally:
        graph.stop_all()
    return plan.bag


def run_interrupted(plan, env, logs, kill_curiosity_at, kill_bridge_at, bridge_down_s=0.0):
    """Run the run with its two kills; return (parent bag, child bag, what happened)."""
    graph, planned = Graph(env, logs), dict(commands(plan))
    events = {}
    # Faster recovery than the defaults' 60 s; none of these changes a turn.
    patient = ['-p', 'action_timeout_s:=5.0', '-p', 'service_timeout_s:=5.0',
               '-p', 'retries:=5', '-p', 'wait_for_turn_subscribers:=1']
    try:
        for name in ('recorder', 'bridge', 'perception'):
            graph.start(name, planned[name])
        curiosity = graph.start('curiosity', planned['curiosity'] + patient)
        if not graph.wait_for('curiosity', _turn_line(kill_curiosity_at), 600, curiosity):
            raise RuntimeError('curiosity never reached the first kill:\n'
                               + graph.log('curiosity')[-2000:])
        graph.kill('curiosity')
        events['curiosity_killed_after_turn'] = kill_curiosity_at
        # The recorder closes its bag when the run's publisher leaves; Ctrl-C if it lingers.
        graph.stop('recorder', timeout=30.0)
        parent = plan.bag
        recorded = len(RunBag(parent).turns())
        events['parent_turns_recorded'] = recorded
        child_id = f'{plan.run_id}-resumed'
        graph.start('recorder', planned['recorder'], log_name='recorder-child')
        child_argv = _replace(planned['curiosity'], 'turns', str(plan.turns - recorded))
        child_argv = _replace(child_argv, 'run_id', child_id)
        curiosity = graph.start('curiosity', child_argv + patient + [
            '-p', f'resume_from:={parent}'], log_name='curiosity-child')
        left = kill_bridge_at - recorded
        if left > 0:
            if not graph.wait_for('curiosity-child', _turn_line(left), 600, curiosity):
                raise RuntimeError('the resumed run never reached the bridge kill:\n'
                                   + graph.log('curiosity-child')[-2000:])
            graph.kill('bridge')
            events['bridge_killed_after_turn'] = recorded + left
            time.sleep(bridge_down_s)       # the outage: curiosity's tries find no bridge
            graph.start('bridge', planned['bridge'], log_name='bridge-restarted')
        if curiosity.wait(timeout=600) != 0:
            raise RuntimeError('the resumed curiosity node failed:\n'
                               + graph.log('curiosity-child')[-2000:])
        graph.procs.pop('curiosity')
        graph.procs['recorder'].wait(timeout=60)
        graph.procs.pop('recorder')
        events['placed'] = re.findall(r'robot put back at (\(.*?\))',
                                      graph.log('curiosity-child'))
        # The turns that name the bridge's restart (so the report names it).
        events['restarts_named'] = [int(i) for i in re.findall(
            r'turn (\d+): the bridge restarted before this turn', graph.log('curiosity-child'))]
    finally:
        graph.stop_all()
    return parent, plan.out / child_id, events


def _replace(argv, name, value):
    return [f'{name}:={value}' if arg.startswith(f'{name}:=') else arg for arg in argv]


def last_tree_differences(whole, resumed, whole_problems, resumed_problems):
    """Say how two last trees ((turn, regions)) differ and what their bags' trees said."""
    out = diff_regions(whole[1], resumed[1])[:5] + [
        f'uninterrupted bag: {p}' for p in whole_problems[:3]] + [
        f'resumed bag: {p}' for p in resumed_problems[:3]]
    if not out:
        out = ['the regions differ only within 1e-9 (the last bits of floats)']
    if whole[0] != resumed[0]:
        out.insert(0, f'last tree at turn {whole[0]} uninterrupted, {resumed[0]} resumed')
    return out


def compare(whole_bag, child_bag):
    """Return the comparison of the uninterrupted run's turns with the resumed chain's."""
    whole = {int(t.index): t for t in RunBag(whole_bag).turns()}
    chain = lineage(child_bag)
    resumed = {}
    for run in chain:
        for turn in run.turns():
            resumed[int(turn.index)] = turn
    different = {}
    for index in sorted(set(whole) & set(resumed)):
        wrong = differences(resumed[index], whole[index])
        if wrong:
            different[index] = wrong
    whole_problems, resumed_problems = [], []
    last_whole = RunBag(whole_bag).final_tree(whole_problems)
    last_resumed = chain[-1].final_tree(resumed_problems)
    same_tree = last_whole[1] == last_resumed[1]
    tree_differences = [] if same_tree else last_tree_differences(
        last_whole, last_resumed, whole_problems, resumed_problems)
    return {'turns_uninterrupted': len(whole), 'turns_interrupted': len(resumed),
            'missing': sorted(set(whole) - set(resumed)),
            'extra': sorted(set(resumed) - set(whole)),
            'equal': len(set(whole) & set(resumed)) - len(different),
            'different': {str(k): v for k, v in list(different.items())[:20]},
            'different_count': len(different),
            'last_tree_equal': same_tree, 'last_tree_differences': tree_differences}


def main(argv=None):
    """Run both runs, compare them, print the summary; exit 1 on any difference."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('--preset', default='experiment2')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--turns', type=int, default=300)
    parser.add_argument('--kill-curiosity-at', type=int, default=None,
                        help='turn after which curiosity is killed (default: a third, + 2: '
                        'off the recentres every 5 turns, so the robot is off-centre)')
    parser.add_argument('--kill-bridge-at', type=int, default=None,
                        help='turn after which the bridge is killed (default: two thirds, '
                        '+ 2)')
    parser.add_argument('--bridge-down-s', type=float, default=0.0,
                        help='seconds between the bridge kill and its new start (default 0)')
    parser.add_argument('--domain-id', type=int, default=None)
    parser.add_argument('--keep', default='', help='keep the bags and logs in this folder')
    parser.add_argument('--json', default='', help='write the summary to this file')
    args = parser.parse_args(argv)
    first = args.kill_curiosity_at or args.turns // 3 + 2
    second = args.kill_bridge_at or 2 * args.turns // 3 + 2
    if not 0 < first < second < args.turns:
        parser.error('expected 0 < --kill-curiosity-at < --kill-bridge-at < --turns')
    domain = args.domain_id if args.domain_id is not None else 150 + os.getpid() % 40
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               ROS_STATIC_PEERS='127.0.0.1', PYTHONUNBUFFERED='1')
    out = pathlib.Path(args.keep) if args.keep else pathlib.Path(tempfile.mkdtemp(
        prefix='kill-resume-'))
    out.mkdir(parents=True, exist_ok=True)
    params = _params_file(args.preset)
    started = time.monotonic()
    try:
        whole = make_plan(args.preset, args.seed, args.turns, out / 'whole', params,
                          run_id=f'{args.preset}_s{args.seed}_whole')
        print(f'uninterrupted run: {args.turns} turns, {args.preset}, seed {args.seed}, '
              f'ROS_DOMAIN_ID {domain}', flush=True)
        whole_bag = run_whole(whole, env, out / 'whole' / 'logs')
        cut = make_plan(args.preset, args.seed, args.turns, out / 'interrupted', params,
                        run_id=f'{args.preset}_s{args.seed}_killed')
        print(f'interrupted run: curiosity SIGKILLed after turn {first} and resumed, the '
              f'bridge SIGKILLed after turn {second} and started again', flush=True)
        parent, child, events = run_interrupted(cut, env, out / 'interrupted' / 'logs',
                                                first, second, args.bridge_down_s)
        summary = dict(compare(whole_bag, child), **events, preset=args.preset, seed=args.seed,
                       seconds=round(time.monotonic() - started, 1))
    finally:
        if not args.keep:
            shutil.rmtree(out, ignore_errors=True)
    ok = (not summary['missing'] and not summary['extra'] and not summary['different_count']
          and summary['last_tree_equal'])
    print(f"turns: uninterrupted {summary['turns_uninterrupted']}, killed and resumed "
          f"{summary['turns_interrupted']} (parent bag {summary['parent_turns_recorded']}); "
          f"equal {summary['equal']}, different {summary['different_count']}, missing "
          f"{len(summary['missing'])}, extra {len(summary['extra'])}; last tree "
          f"{'equal' if summary['last_tree_equal'] else 'DIFFERENT'}; robot put back at "
          f"{', '.join(summary['placed']) or 'no pose'}; {summary['seconds']} s")
    if summary['different_count']:
        print(f"first differences (turn: fields): {summary['different']}")
    if not summary['last_tree_equal']:
        print(f"last tree: {'; '.join(summary['last_tree_differences'])}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(summary, indent=1) + '\n')
    print('PASS' if ok else 'FAIL')
    return 0 if ok else 1


def _params_file(preset):
    """Return the installed params file of a preset (as the runner finds it)."""
    from ament_index_python.packages import get_package_share_directory
    path = pathlib.Path(get_package_share_directory('curiosity')) / 'config' / f'{preset}.yaml'
    if not path.is_file():
        raise SystemExit(f'{path}: no such params file (is the workspace built and sourced?)')
    return path


if __name__ == '__main__':
    sys.exit(main())
