# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Replay: rebuild the model from recorded turns and check it against the recorded tree.

Turns, snapshots and tree updates may arrive interleaved in any order (topics of a played bag).
A snapshot is compared once the rebuilt model holds exactly its points: as many learned turns
as its root's point_count, and the turn of its turn_index processed (an initial snapshot, with
no points, is compared before any turn). An update is compared with what the rebuilt tree
changed in the same turn (curiosity_common.tree_updates), kept when that turn was learned, so
updates may come before or after the turns past them. Only STATUS_OK turns
are learned, as in the live loop. A second copy of a turn is ignored: silently when it is the
same turn again (a re-delivery), named in `duplicates` when its values differ.
"""

from dataclasses import dataclass, field
import hashlib

from curiosity_core.agent import CuriosityAgent, InvalidObservation
from curiosity_core.interest_tree import diff_regions
import numpy as np


@dataclass
class SnapshotCheck:
    """The verdict on one recorded snapshot."""

    turn_index: int
    regions: int
    problems: list = field(default_factory=list)
    update: bool = False          # an InterestTreeUpdate's regions, not a whole snapshot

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
        self.duplicates = []          # (turn index, reason) of other copies of a turn, ignored
        self._fingerprints = {}       # turn index -> digest of the copy processed
        self.competence_mismatches = 0
        self.checks = []
        self._pending = []            # (turn_index, regions, base point count or None)
        self._changes = {}            # turn index -> the regions its learning changed
        self.gaps = []                # (first, last): turns that never came before a later one
        self._last_heard = -1         # the highest turn index heard, any copy

    def on_turn(self, index, ok, goal, prediction, observed, competence=None):
        """Take one recorded turn; return the snapshot checks it made possible."""
        # A bag plays its turns in order, from 0: a jump means turns lost on the way (the
        # player began before this node's subscriptions matched, say), and nothing after it
        # can match; the node says so once rather than in every comparison.
        if index > self._last_heard + 1:
            self.gaps.append((self._last_heard + 1, index - 1))
        self._last_heard = max(self._last_heard, index)
        fingerprint = _fingerprint(ok, goal, prediction, observed, competence)
        if index in self.processed:
            if self._fingerprints.get(index) != fingerprint:
                self.duplicates.append((index, 'another copy with other values came after the '
                                               'one replayed; ignored'))
            return []
        if ok:
            mark = self.agent.tree_mark()
            try:
                outcome = self.agent.learn(index, goal, prediction, observed)
            except InvalidObservation as error:
                # Not processed: a corrupt copy must not shadow the real turn if it follows.
                self.refused.append((index, str(error)))
                return []
            if competence is not None and abs(outcome.competence - competence) > 1e-9:
                self.competence_mismatches += 1
            self._changes[index] = self.agent.regions_since(mark)
        self.processed.add(index)
        self._fingerprints[index] = fingerprint
        return self._compare_ready()

    def on_snapshot(self, turn_index, regions):
        """Take one recorded snapshot (Region.msg-shaped dicts); return the checks made."""
        self._pending.append((turn_index, regions, None))
        return self._compare_ready()

    def on_update(self, turn_index, base_point_count, regions):
        """Take one recorded InterestTreeUpdate (its regions as dicts); return the checks made."""
        self._pending.append((turn_index, regions, base_point_count))
        return self._compare_ready()

    def _ready(self, turn_index, regions, base):
        if base is not None:
            return turn_index in self.processed
        points = regions[0]['point_count'] if regions else 0
        return points == self.agent.learned and (points == 0 or turn_index in self.processed)

    def _compare_ready(self):
        done = []
        for item in list(self._pending):
            turn_index, regions, base = item
            if self._ready(turn_index, regions, base):
                self._pending.remove(item)
                if base is None:
                    problems = diff_regions(regions, self.agent.regions())
                else:           # a failed or refused turn changed nothing
                    problems = diff_regions(regions, self._changes.pop(turn_index, []))
                check = SnapshotCheck(turn_index, len(regions), problems, base is not None)
                self.checks.append(check)
                done.append(check)
        return done

    @property
    def pending(self):
        """Return the turn indices of the snapshots and updates not compared yet."""
        return [turn_index for turn_index, _, _ in self._pending]


def _fingerprint(ok, goal, prediction, observed, competence):
    """Return a short digest of a turn's values (a digest: a run's vectors are kilobytes)."""
    digest = hashlib.blake2b(digest_size=16)
    digest.update(repr((bool(ok), [float(v) for v in goal], competence)).encode())
    for vector in (prediction, observed):
        digest.update(np.asarray(vector, np.float64).tobytes())
    return digest.digest()
