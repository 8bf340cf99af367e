# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What a run's bag says about its turns, in a form two runs can be compared by: a JSON digest.

    python test/turn_digest.py bags/<run> > digest.json

Per turn: the goal and whether it was random, the executed motion and capture pose, the frame
index, the competence, learning progress, region and category, the leaf count, the status, and
the length, sum and norm of the predicted and observed vectors; per snapshot, a SHA-256 of its
regions (ids, bounds, splits, point indices). Stamps and wall times are left out: they change
from run to run. Read with rosbags alone (the schemas stored in the bag), so the digest of a bag
does not depend on the project's own readers.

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
    return {'index': int(t.index), 'seed': int(t.seed),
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


def _tree(tree):
    regions = [[int(r.id), int(r.parent_id), int(r.lower_child_id), int(r.upper_child_id),
                bool(r.is_leaf), int(r.category_id), [float(v) for v in r.lower_bounds],
                [float(v) for v in r.upper_bounds], int(r.split_axis), float(r.split_value),
                [int(i) for i in r.point_turn_indices]]
               for r in tree.regions]
    text = json.dumps([int(tree.turn_index), regions])
    return {'turn_index': int(tree.turn_index),
            'regions': hashlib.sha256(text.encode()).hexdigest()[:16]}


def turn_digest(bag):
    """Return {'turns': [...], 'trees': [...]} of a run's bag folder."""
    turns, trees = {}, []
    with AnyReader([pathlib.Path(bag)]) as reader:
        wanted = [c for c in reader.connections
                  if c.topic in ('/curiosity/turn', '/curiosity/interest_tree')]
        for connection, _, data in reader.messages(connections=wanted):
            message = reader.deserialize(data, connection.msgtype)
            if connection.topic == '/curiosity/turn':
                turns.setdefault(int(message.index), _turn(message))
            else:
                trees.append(_tree(message))
    return {'turns': [turns[i] for i in sorted(turns)], 'trees': trees}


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
