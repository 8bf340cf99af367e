# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What a run's bag says about its turns, in a form two runs can be compared by: a JSON digest.

    python test/turn_digest.py bags/<run> > digest.json

Per turn: the goal and whether it was random, the executed motion, capture and final pose, the
frame index, the competence, learning progress, region and category, the leaf count, the status,
and the length, sum and norm of the predicted and observed vectors; per tree (the first snapshot,
then the tree after every turn), a SHA-256 of its regions (ids, bounds, splits, point indices).
A bag of format 2 has a snapshot after every turn; a newer one has snapshots now and then and an
InterestTreeUpdate after every turn, which this file applies itself (its own few lines, not the
project's TreeState, so that the digest checks that reader too). Stamps and wall times are left
out: they change from run to run. Read with rosbags alone (the schemas stored in the bag), so
the digest of a bag does not depend on the project's own readers.

Integers, ids and the goals (drawn from the seeded generator inside boxes whose bounds are
midpoints of earlier goals) must be equal; values computed from the embeddings (vectors,
competence, progress) are compared within a relative 1e-6, since another CPU's floating-point
kernels may change their last bits without changing the run.
"""

import hashlib
import json
import math
import pathlib
import sys

import numpy as np
from rosbags.highlevel import AnyReader


CLOSE = ('predicted', 'observed', 'competence', 'learning_progress')


def _summary(values):
    array = np.asarray(values, np.float64)
    return [int(array.size), float(array.sum()), float(np.sqrt(array @ array))]


def _turn(t):
    final = getattr(t, 'final_pose', None)     # messages version 4 on
    extra = {} if final is None else {
        'final_pose': [final.x_mm, final.y_mm, final.heading_deg]}
    return {**extra, 'index': int(t.index), 'seed': int(t.seed),
            'goal': [t.goal.rotation_deg, t.goal.distance_mm],
            'goal_was_random': bool(t.goal_was_random),
            'executed': [t.executed.rotation_deg, t.executed.distance_mm],
            'capture_pose': [t.capture_pose.x_mm, t.capture_pose.y_mm,
                             t.capture_pose.heading_deg],
            'frame_index': int(t.frame_index), 'predicted': _summary(t.predicted_vector),
            'observed': _summary(t.observed_vector), 'object_present': bool(t.object_present),
            'encoder_name': t.encoder_name, 'competence': float(t.competence),
            'region_id': int(t.region_id), 'category_id': int(t.category_id),
            'learning_progress': float(t.learning_progress),
            'region_count': int(t.region_count), 'status': int(t.status)}


def _regions_digest(turn_index, regions):
    rows = [[int(r['id']), int(r['parent_id']), int(r['lower_child_id']),
             int(r['upper_child_id']), bool(r['is_leaf']), int(r['category_id']),
             [float(v) for v in r['lower_bounds']], [float(v) for v in r['upper_bounds']],
             int(r['split_axis']), float(r['split_value']),
             [int(i) for i in r['point_turn_indices']]]
            for r in sorted(regions, key=lambda r: int(r['id']))]
    text = json.dumps([int(turn_index), rows])
    return {'turn_index': int(turn_index),
            'regions': hashlib.sha256(text.encode()).hexdigest()[:16]}


def _record(region):
    names = ('id', 'parent_id', 'lower_child_id', 'upper_child_id', 'is_leaf', 'category_id',
             'lower_bounds', 'upper_bounds', 'split_axis', 'split_value', 'point_count',
             'point_turn_indices')
    lists = ('lower_bounds', 'upper_bounds', 'point_turn_indices')
    return {name: list(getattr(region, name)) if name in lists else getattr(region, name)
            for name in names}


def _trees(snapshots, updates):
    """Return the first snapshot and the tree after every update (or every snapshot, format 2)."""
    if not updates:
        return [_regions_digest(t.turn_index, [_record(r) for r in t.regions])
                for t in snapshots]
    first = snapshots[0]
    tree = {int(r.id): _record(r) for r in first.regions}
    out = [_regions_digest(first.turn_index, tree.values())]
    for update in sorted(updates, key=lambda u: int(u.turn_index)):
        root = tree.get(0)
        if int(update.base_point_count) < (root['point_count'] if root else 0):
            continue                    # the first snapshot already holds it (a resumed run)
        for region in update.regions:
            record = _record(region)
            old = tree.get(int(region.id))
            if old is not None:
                record['point_turn_indices'] = old['point_turn_indices'] + \
                    record['point_turn_indices']
            tree[int(region.id)] = record
        out.append(_regions_digest(update.turn_index, tree.values()))
    return out


def turn_digest(bag):
    """Return {'turns': [...], 'trees': [...]} of a run's bag folder."""
    turns, snapshots, updates = {}, [], []
    with AnyReader([pathlib.Path(bag)]) as reader:
        wanted = [c for c in reader.connections
                  if c.topic in ('/curiosity/turn', '/curiosity/interest_tree',
                                 '/curiosity/interest_tree_update')]
        for connection, _, data in reader.messages(connections=wanted):
            message = reader.deserialize(data, connection.msgtype)
            if connection.topic == '/curiosity/turn':
                turns.setdefault(int(message.index), _turn(message))
            elif connection.topic == '/curiosity/interest_tree':
                snapshots.append(message)
            else:
                updates.append(message)
    return {'turns': [turns[i] for i in sorted(turns)], 'trees': _trees(snapshots, updates)}


def _same(key, want, got):
    if key not in CLOSE:
        return want == got
    return all(math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9)
               for a, b in zip(np.ravel(want), np.ravel(got))) and \
        np.shape(want) == np.shape(got)


def first_difference(expected, actual):
    """Return a sentence naming the first turn or snapshot where two digests differ, or ''."""
    for kind in ('turns', 'trees'):
        for i, (want, got) in enumerate(zip(expected[kind], actual[kind])):
            fields = sorted(k for k in want if not _same(k, want[k], got.get(k)))
            if fields or set(want) != set(got):
                return f'{kind[:-1]} {i} differs in {fields}: expected {want}, got {got}'
        if len(expected[kind]) != len(actual[kind]):
            return (f'{len(actual[kind])} {kind} recorded, the reference has '
                    f'{len(expected[kind])}')
    return ''


if __name__ == '__main__':
    json.dump(turn_digest(sys.argv[1]), sys.stdout, indent=0)
    print()
