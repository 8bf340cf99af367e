# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Side-by-side check of our interest tree against Explauto 1.4.0's InterestTree.

    /tmp/explauto-venv/bin/python bench/explauto_check.py [--points 3000]

Runs in an interpreter that can import explauto (a throw-away venv, never the project's; our
curiosity_core and curiosity_common need only numpy, scipy and numba there). The same sequences of motor points and
competences go to both trees; after every 100 points (and at the end) the two trees are walked
together and must agree node by node: leaf or split, split axis, split value, the points under
each node (by index, in time order), bounds, learning progress and max leaf progress. Explauto
computes the competence itself from the point it is given, so the competence rides along as a
third coordinate and its competence_measure reads it back. Split rules: best interest
('best_interest_diff'), median and middle, each on a uniform sequence with random competences
and on a sequence whose competence improves over time in one corner (so that progress, and the
best-interest split, matter). One JSON line per case; exit code 1 on any mismatch.
"""

import argparse
import json
import pathlib
import sys
import warnings

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'curiosity_core'))
sys.path.insert(0, str(ROOT / 'src' / 'curiosity_common'))
sys.path.insert(0, str(ROOT / 'bench'))

from core import explauto_shims  # noqa: E402
from curiosity_core.interest_tree import InterestTree  # noqa: E402

LOW, HIGH = np.array([-180.0, -80.0]), np.array([180.0, 80.0])
RULES = {'best_interest': 'best_interest_diff', 'median': 'median', 'middle': 'middle'}


def sequences(n, seed):
    """Yield (name, points, competences)."""
    rng = np.random.default_rng(seed)
    points = LOW + (HIGH - LOW) * rng.random((n, 2))
    yield 'uniform', points, rng.random(n)
    points = LOW + (HIGH - LOW) * rng.random((n, 2)) ** 2       # denser near the low corner
    t = np.arange(n)
    near = np.exp(-np.linalg.norm((points - LOW) / (HIGH - LOW), axis=1) * 3)
    learning = near * (1 - np.exp(-t / (n / 4)))
    yield 'progressing', points, np.clip(learning + rng.normal(0, 0.05, n), 0, 1)


def compare(ours, theirs, node, other, where, worst):
    """Walk both trees from node / other; return a list of mismatches."""
    problems = []

    def check(what, a, b, exact=True):
        if exact:
            same = a == b
        else:
            diff = float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))
            worst[what] = max(worst.get(what, 0.0), diff)
            same = diff <= 1e-12
        if not same:
            problems.append(f'{where} node {node.id}: {what} ours {a!r} explauto {b!r}')

    check('leaf', node.is_leaf, bool(other.leafnode))
    check('points', ours.points_of(node), [int(i) for i in other.idxs])
    check('bounds', np.stack([node.low, node.high]), other.bounds_x, exact=False)
    check('progress', node.progress, float(other.progress), exact=False)
    check('max_leaf_progress', node.max_leaf_progress, float(other.max_leaf_progress),
          exact=False)
    if problems or node.is_leaf:
        return problems
    check('split_axis', node.axis, int(other.split_dim))
    check('split_value', node.split_value, float(other.split_value), exact=False)
    return (problems + compare(ours, theirs, node.lower, other.lower, where, worst)
            + compare(ours, theirs, node.upper, other.greater, where, worst))


def run_case(rule, name, points, competences):
    """Feed one sequence to both trees; return the case's JSON-able result."""
    from explauto.interest_model.tree import InterestTree as ExplautoTree
    from explauto.utils.config import make_configuration
    conf = make_configuration(list(LOW), list(HIGH), [0.0], [1.0])
    theirs = ExplautoTree(conf, [0, 1], max_points_per_region=30, max_depth=20,
                          split_mode=RULES[rule], competence_measure=lambda xy, ms: xy[2],
                          progress_win_size=10, progress_measure='abs_deriv_smooth',
                          sampling_mode={'mode': 'greedy', 'multiscale': False,
                                         'volume': False})
    ours = InterestTree(LOW, HIGH, max_points_per_region=30, max_depth=20, progress_window=10,
                        split_rule=rule)
    problems, worst, checkpoints = [], {}, 0
    for i, (x, c) in enumerate(zip(points, competences)):
        xy = np.array([x[0], x[1], c])
        theirs.update(xy, xy)
        ours.add(x, c)
        if (i + 1) % 100 == 0 or i + 1 == len(points):
            checkpoints += 1
            problems += compare(ours, theirs, ours.root, theirs.tree, f'after {i + 1}', worst)
            if problems:
                break
    splits = sum(1 for n in ours.nodes if not n.is_leaf)
    return {'rule': rule, 'explauto_split_mode': RULES[rule], 'sequence': name,
            'points': len(points), 'checkpoints': checkpoints, 'nodes': len(ours.nodes),
            'splits': splits, 'leaves': len(ours.leaves),
            'max_abs_diff': {k: float(f'{v:.3g}') for k, v in worst.items()},
            'match': not problems, 'first_mismatches': problems[:3]}


def main():
    """Print one JSON line per (rule, sequence); return 1 on a mismatch."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('--points', type=int, default=3000)
    parser.add_argument('--seed', type=int, default=0)
    args = parser.parse_args()
    warnings.simplefilter('ignore')
    explauto_shims()
    try:
        import explauto
    except ImportError as error:
        print(json.dumps({'status': f'explauto: not available ({error})'}))
        return 0
    ok = True
    for rule in RULES:
        for name, points, competences in sequences(args.points, args.seed):
            result = run_case(rule, name, points, competences)
            result['explauto'] = explauto.__version__
            ok &= result['match']
            print(json.dumps(result), flush=True)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
