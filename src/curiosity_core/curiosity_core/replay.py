# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Replay: rebuild the model from recorded turns and check it against recorded tree snapshots.

Turns and snapshots may arrive interleaved in any order (two topics of a played bag). A
snapshot is compared once the rebuilt model holds exactly its points: as many learned turns as
its root's point_count, and the turn of its turn_index processed (an initial snapshot, with no
points, is compared before any turn). Only STATUS_OK turns are learned, as in the live loop.
"""

from dataclasses import dataclass, field

from curiosity_core.agent import CuriosityAgent, InvalidObservation
from curiosity_core.interest_tree import diff_regions


def region_dict(region):
    """Return a Region message (rclpy or rosbags) as the dict CuriosityAgent.regions() gives."""
    out = {}
    for name in ('id', 'parent_id', 'lower_child_id', 'upper_child_id', 'depth', 'is_leaf',
                 'category_id', 'split_axis', 'split_value', 'point_count',
                 'learning_progress', 'max_leaf_progress'):
        out[name] = getattr(region, name)
    for name in ('lower_bounds', 'upper_bounds', 'point_turn_indices'):
        out[name] = [value.item() if hasattr(value, 'item') else value
                     for value in getattr(region, name)]
    return out


@dataclass
class SnapshotCheck:
    """The verdict on one recorded snapshot."""

    turn_index: int
    regions: int
    problems: list = field(default_factory=list)

    @property
    def matches(self):
        """Return True when the rebuilt regions equal the recorded ones."""
        return not self.problems


class ReplayChecker:
    """Feeds recorded turns to a fresh agent and compares recorded snapshots."""

    def __init__(self, config, seed=0):
        self.agent = CuriosityAgent(config, seed)
        self.processed = set()        # turn indices seen, any status
        self.refused = []             # (turn index, reason) of OK turns that could not be learned
        self.competence_mismatches = 0
        self.checks = []
        self._pending = []            # (turn_index, regions) not comparable yet

    def on_turn(self, index, ok, goal, prediction, observed, competence=None):
        """Take one recorded turn; return the snapshot checks it made possible."""
        if index in self.processed:
            return []
        if ok:
            try:
                outcome = self.agent.learn(index, goal, prediction, observed)
            except InvalidObservation as error:
                # Not processed: a corrupt copy must not shadow the real turn if it follows.
                self.refused.append((index, str(error)))
                return []
            if competence is not None and abs(outcome.competence - competence) > 1e-9:
                self.competence_mismatches += 1
        self.processed.add(index)
        return self._compare_ready()

    def on_snapshot(self, turn_index, regions):
        """Take one recorded snapshot (Region.msg-shaped dicts); return the checks made."""
        self._pending.append((turn_index, regions))
        return self._compare_ready()

    def _ready(self, turn_index, regions):
        points = regions[0]['point_count'] if regions else 0
        return points == self.agent.learned and (points == 0 or turn_index in self.processed)

    def _compare_ready(self):
        done = []
        for item in list(self._pending):
            turn_index, regions = item
            if self._ready(turn_index, regions):
                self._pending.remove(item)
                check = SnapshotCheck(turn_index, len(regions),
                                      diff_regions(regions, self.agent.regions()))
                self.checks.append(check)
                done.append(check)
        return done

    @property
    def pending(self):
        """Return the turn indices of the snapshots not compared yet."""
        return [turn_index for turn_index, _ in self._pending]
