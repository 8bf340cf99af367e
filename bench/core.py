# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Benchmark of the curiosity core (interest tree + LWLR), one JSON line per case.

    python bench/core.py [--explauto-python /tmp/explauto-venv/bin/python] [--quick]

Our agent: sensory dimension 2 (best interest split, Euclidean competence: Explauto's own
configuration, for the side-by-side) and 384 and 1280 (the paper's experiment 2: cosine
competence, variance-of-cosine split), at 300, 3,000 and 30,000 turns. Each case runs in a
subprocess of its own, so its memory figure (peak RSS growth over the process before the agent
existed) is its own. Only the agent's calls are timed (propose + observe), not the toy world,
and not the first load of the compiled (numba) kernels, which agent.warm_up pays and
jit_warmup_s reports (about 0.2 s from numba's cache, a few seconds the first time ever).

Explauto 1.4.0 (Agent + InterestTree 'best_interest_diff' + LWLR, the same 2-D world and
parameters) runs in the interpreter given by --explauto-python (a throw-away venv: never the
project's), at 300 and 3,000 turns (and 30,000 with --explauto-long); without it a line says
'explauto: not available'.
"""

import argparse
import json
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
MOTOR_LOW, MOTOR_HIGH = (-180.0, -80.0), (180.0, 80.0)
PARAMS = dict(max_points_per_region=30, max_depth=20, progress_window=10, epsilon=0.1, k=10)
REPEATS = {300: 5, 3000: 2, 30000: 1}


class World:
    """A toy arena with the paper's motor space: objects near +55 and 180 deg, else -1s."""

    def __init__(self, dim, seed):
        self.dim = dim
        self.rng = np.random.default_rng(seed)
        self.prototypes = np.random.default_rng(1000 + dim).normal(size=(3, dim))

    def __call__(self, goal):
        rotation, distance = float(goal[0]), float(goal[1])
        if self.dim == 2:
            # A smooth 2-D effect: where the robot ends up, in units of 100 mm.
            r = (100.0 + distance) / 100.0
            angle = np.radians(rotation)
            return np.array([r * np.cos(angle), r * np.sin(angle)]) + self.rng.normal(0, .01, 2)
        if abs(rotation - 55.0) < 30.0:
            base = self.prototypes[0] + self.prototypes[2] * distance / 80.0
        elif abs(rotation) > 150.0:
            base = self.prototypes[1]
        else:
            return -np.ones(self.dim)
        return base + self.rng.normal(0, 0.05, self.dim)


def _rss_bytes():
    with open('/proc/self/statm') as statm:
        return int(statm.read().split()[1]) * os.sysconf('SC_PAGE_SIZE')


def run_ours(dim, turns, seed):
    """Run our agent for turns turns; return timing and memory figures."""
    sys.path.insert(0, str(ROOT / 'src' / 'curiosity_core'))
    sys.path.insert(0, str(ROOT / 'src' / 'curiosity_common'))
    from curiosity_core.agent import CuriosityAgent, warm_up
    from curiosity_core.config import AgentConfig
    if dim == 2:
        config = AgentConfig(competence='euclidean_exp', split_rule='best_interest',
                             sensory_dim=2, sensory_bounds=(-2.0, 2.0), **PARAMS)
    else:
        config = AgentConfig(competence='cosine', split_rule='variance_cosine',
                             sensory_dim=dim, **PARAMS)
    # The compiled kernels load (or, the first time ever, compile) on first call: once per
    # process, before the timed turns, and reported apart.
    warmup_s = warm_up()
    world = World(dim, seed)
    rss_before = _rss_bytes()
    agent = CuriosityAgent(config, seed)
    durations = np.empty(turns)
    for t in range(turns):
        start = time.perf_counter()
        proposal = agent.propose()
        propose_done = time.perf_counter()
        observed = world(proposal.goal)
        observe_start = time.perf_counter()
        agent.observe(proposal, observed)
        durations[t] = (propose_done - start) + (time.perf_counter() - observe_start)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    arrays = (agent.sensorimotor.neighbours.points.nbytes + agent.sensorimotor._sensory.nbytes
              + agent.tree.motor.nbytes + agent.tree.competences.nbytes
              + agent.tree.turn_indices.nbytes)
    return {'turns_per_s': turns / durations.sum(),
            'ms_per_turn': 1e3 * durations.mean(),
            'ms_per_turn_last_1000': 1e3 * durations[-1000:].mean(),
            'peak_rss_growth_mb': max(peak - rss_before, 0) / 2**20,
            'array_mb': arrays / 2**20,
            'leaves': len(agent.tree.leaves), 'max_depth_reached': max(
                n.depth for n in agent.tree.nodes),
            'jit_warmup_s': warmup_s}


def explauto_shims():
    """Let Explauto 1.4.0 import on numpy 2 / Python 3.11, without editing it."""
    import collections
    import collections.abc
    for name, value in (('float', float), ('int', int), ('object', object),
                        ('product', np.prod)):
        if not hasattr(np, name):
            setattr(np, name, value)
    for name in ('MutableMapping', 'Mapping', 'Sequence', 'Iterable', 'Callable'):
        if not hasattr(collections, name):
            setattr(collections, name, getattr(collections.abc, name))


def run_explauto(turns, seed):
    """Run Explauto's own Agent on the 2-D world; return iterations/s."""
    import logging
    import warnings
    warnings.simplefilter('ignore')
    explauto_shims()
    logging.disable(logging.WARNING)      # its bootstrap warnings, one per early turn
    from explauto.agent.agent import Agent
    from explauto.interest_model.competences import competence_exp
    from explauto.interest_model.tree import InterestTree
    from explauto.sensorimotor_model.non_parametric import NonParametric
    from explauto.utils.config import make_configuration
    np.random.seed(seed)
    conf = make_configuration(list(MOTOR_LOW), list(MOTOR_HIGH), [-2.0, -2.0], [2.0, 2.0])
    interest = InterestTree(
        conf, conf.m_dims, max_points_per_region=30, max_depth=20,
        split_mode='best_interest_diff',
        competence_measure=lambda target, reached: competence_exp(target, reached, 0., 10.),
        progress_win_size=10, progress_measure='abs_deriv_smooth',
        sampling_mode={'mode': 'epsilon_greedy', 'param': 0.1, 'multiscale': False,
                       'volume': False})
    sensorimotor = NonParametric(conf, fwd='LWLR', inv='NN', k=10, sigma=20.0,
                                 sigma_explo_ratio=0.0)
    agent = Agent(conf, sensorimotor, interest)
    world = World(2, seed)
    total = 0.0
    for _ in range(turns):
        start = time.perf_counter()
        movement = agent.produce()
        produced = time.perf_counter()
        observed = world(movement)
        perceive_start = time.perf_counter()
        agent.perceive(observed)
        total += (produced - start) + (time.perf_counter() - perceive_start)
    return {'iterations_per_s': turns / total, 'ms_per_iteration': 1e3 * total / turns,
            'leaves': len(interest.tree.get_leaves())}


def _child(args, python=sys.executable):
    out = subprocess.run([python, __file__] + args, capture_output=True, text=True,
                         timeout=900)
    if out.returncode != 0:
        raise RuntimeError(f'{args} failed:\n{out.stderr[-2000:]}')
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    """Print one JSON line per case, then a summary line."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('--explauto-python', help='interpreter that can import explauto')
    parser.add_argument('--quick', action='store_true', help='300 and 3,000 turns only')
    parser.add_argument('--explauto-long', action='store_true',
                        help="also Explauto at 30,000 turns (about a minute: its tree sorts "
                        "every node's points on each insert)")
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--case', nargs=3, help=argparse.SUPPRESS)      # ours DIM TURNS
    args = parser.parse_args()
    if args.case:
        kind, a, b = args.case
        result = (run_ours(int(a), int(b), args.seed) if kind == 'ours'
                  else run_explauto(int(b), args.seed))
        print(json.dumps(result))
        return 0
    turn_counts = (300, 3000) if args.quick else (300, 3000, 30000)
    ours = {}
    for dim in (2, 384, 1280):
        for turns in turn_counts:
            runs = [_child(['--case', 'ours', str(dim), str(turns), '--seed',
                            str(args.seed + r)]) for r in range(REPEATS[turns])]
            best = statistics.median_high([r['turns_per_s'] for r in runs])
            result = next(r for r in runs if r['turns_per_s'] == best)
            ours[(dim, turns)] = result
            print(json.dumps({'impl': 'curiosity_core', 'sensory_dim': dim, 'turns': turns,
                              'repeats': len(runs),
                              **{k: round(v, 4) if isinstance(v, float) else v
                                 for k, v in result.items()}}), flush=True)
    if not args.explauto_python:
        print(json.dumps({'impl': 'explauto', 'status': 'explauto: not available '
                          '(pass --explauto-python PATH)'}))
        return 0
    explauto_turns = [n for n in turn_counts if n < 30000 or args.explauto_long]
    for turns in explauto_turns:
        try:
            runs = [_child(['--case', 'explauto', '2', str(turns), '--seed',
                            str(args.seed + r)], python=args.explauto_python)
                    for r in range(REPEATS[turns])]
        except (RuntimeError, OSError) as error:
            print(json.dumps({'impl': 'explauto', 'status': f'explauto: not available '
                              f'({str(error).splitlines()[-1]})'}))
            return 0
        result = statistics.median_high([r['iterations_per_s'] for r in runs])
        result = next(r for r in runs if r['iterations_per_s'] == result)
        speedup = ours[(2, turns)]['turns_per_s'] / result['iterations_per_s']
        print(json.dumps({'impl': 'explauto-1.4.0', 'sensory_dim': 2, 'turns': turns,
                          'repeats': len(runs),
                          **{k: round(v, 4) if isinstance(v, float) else v
                             for k, v in result.items()},
                          'ours_over_explauto': round(speedup, 1)}), flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
