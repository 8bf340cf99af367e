# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Synthetic runs for tests and demonstrations: an interest tree, exemplars and ground truth.

The tree splits its leaves breadth-first (ids in creation order, the category id of a leaf is
its node id, as in the curiosity core) until it has ``n_categories`` leaves. Each leaf shows
one object (round-robin over ``objects``), so several categories show the same object, as the
paper's "similar categories" do. A category's exemplars are Gaussian around its centre, which is
its object's centre plus a category offset: ``separation`` scales how far categories are apart,
``object_share`` how much of the centre the object explains. A share ``impurity`` of exemplars
shows a random other object (vector and ground truth both), so purity is below 1.

``python -m grounding.synthetic`` prints the evaluation report of one such run.
"""

import argparse
import sys

import numpy as np


def synthetic_run(n_categories=8, per_category=20, dim=16, separation=4.0, noise=1.0,
                  object_share=0.0, impurity=0.0, objects=('cat', 'elephant', 'none'), seed=0):
    """Return a dict: regions (Region-like dicts), X, y, turns, objects, frames per turn."""
    if n_categories < 1:
        raise ValueError('n_categories must be >= 1')
    rng = np.random.default_rng(seed)
    nodes = [{'id': 0, 'parent_id': -1, 'children': []}]
    queue = [0]
    leaves = 1
    while leaves < n_categories:
        parent = queue.pop(0)
        for _ in range(2):
            child = len(nodes)
            nodes.append({'id': child, 'parent_id': parent, 'children': []})
            nodes[parent]['children'].append(child)
            queue.append(child)
        leaves += 1
    leaf_ids = [n['id'] for n in nodes if not n['children']]
    object_centres = {name: rng.normal(0.0, separation, dim) for name in objects}
    X, y, turns, shown = [], [], [], []
    turn = 0
    points = {leaf: [] for leaf in leaf_ids}
    for k, leaf in enumerate(leaf_ids):
        own = objects[k % len(objects)]
        centre = object_share * object_centres[own] + (1 - object_share) * rng.normal(
            0.0, separation, dim)
        for _ in range(per_category):
            name, mean = own, centre
            if impurity and rng.random() < impurity:
                name = objects[rng.integers(len(objects))]
                mean = object_centres[name]
            X.append(mean + rng.normal(0.0, noise, dim))
            y.append(leaf)
            turns.append(turn)
            shown.append(name)
            points[leaf].append(turn)
            turn += 1
    order = rng.permutation(len(turns))     # turns arrive interleaved, as a run's do
    turns = [int(t) for t in np.array(turns)[order]]
    X, y = np.array(X)[order], np.array(y)[order]
    shown = [shown[i] for i in order]
    new_index = {old: new for new, old in enumerate(int(i) for i in order)}
    points = {leaf: sorted(new_index[t] for t in ts) for leaf, ts in points.items()}
    turns = [new_index[t] for t in turns]

    def under(node_id):
        node = nodes[node_id]
        if not node['children']:
            return points[node_id]
        return sorted(t for c in node['children'] for t in under(c))

    regions = [{'id': n['id'], 'parent_id': n['parent_id'], 'is_leaf': not n['children'],
                'category_id': -1 if n['children'] else n['id'],
                'lower_child_id': n['children'][0] if n['children'] else -1,
                'upper_child_id': n['children'][1] if n['children'] else -1,
                'point_turn_indices': under(n['id'])} for n in nodes]
    return {'regions': regions, 'X': X, 'y': y, 'turns': np.array(turns), 'objects': shown,
            'frames': {t: 1000 + 3 * t for t in turns}}


def chain_regions(n_leaves, per_leaf=1):
    """
    Return a chain-shaped tree (the deepest a binary tree gets): regions as Region dicts.

    Each inner region has a leaf and the next inner region as children; leaf k holds turns
    k * per_leaf ... (k + 1) * per_leaf - 1.
    """
    regions, turn, inner = [], 0, 0
    regions.append({'id': 0, 'parent_id': -1, 'is_leaf': False, 'category_id': -1,
                    'lower_child_id': 1, 'upper_child_id': 2, 'point_turn_indices': []})
    for k in range(n_leaves - 1):
        leaf, nxt = 2 * k + 1, 2 * k + 2
        last = k == n_leaves - 2
        for node_id, is_leaf in ((leaf, True), (nxt, last)):
            points = list(range(turn, turn + per_leaf)) if is_leaf else []
            turn += len(points)
            regions.append({'id': node_id, 'parent_id': inner, 'is_leaf': is_leaf,
                            'category_id': node_id if is_leaf else -1,
                            'lower_child_id': -1 if is_leaf else nxt + 1,
                            'upper_child_id': -1 if is_leaf else nxt + 2,
                            'point_turn_indices': points})
        inner = nxt
    return regions


def main(argv=None):
    """Print the evaluation report of a synthetic run (defaults: the paper's 16 categories)."""
    from .category_tree import CategoryTree
    from .evaluation import evaluate
    from .report import render_markdown

    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--categories', type=int, default=16)
    parser.add_argument('--per-category', type=int, default=19)
    parser.add_argument('--dim', type=int, default=64)
    parser.add_argument('--separation', type=float, default=1.0)
    parser.add_argument('--noise', type=float, default=1.0)
    parser.add_argument('--object-share', type=float, default=0.7)
    parser.add_argument('--impurity', type=float, default=0.1)
    parser.add_argument('--seed', type=int, default=0)
    args = parser.parse_args(argv)
    run = synthetic_run(args.categories, args.per_category, args.dim, args.separation,
                        args.noise, args.object_share, args.impurity, seed=args.seed)
    tree = CategoryTree(run['regions'])
    result = evaluate(run['X'], run['y'], run['turns'], run['objects'],
                      tree.all_neighbour_rings(), seed=args.seed)
    sys.stdout.write(render_markdown(result, 'WAC evaluation of a synthetic run'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
