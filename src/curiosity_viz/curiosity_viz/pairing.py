# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A turn's messages brought together by their header stamp, in whatever order they arrive.

The curiosity node stamps a turn's Turn, frame and observation alike, on three topics: DDS
keeps no order between them. A small bounded buffer holds the parts of the newest turns; the
turn's own message says which other parts it comes with (a failed motion has no frame, a failed
perception no observation), so a turn is complete as soon as they are all there.
"""

from collections import deque, OrderedDict

from curiosity_common import status as turn_status

TURN, FRAME, OBSERVATION = 'turn', 'frame', 'observation'
KINDS = (TURN, FRAME, OBSERVATION)


def parts_of(status):
    """Return the parts besides the Turn that curiosity publishes for a turn of this status."""
    if status in (turn_status.STATUS_MOTION_FAILED, turn_status.STATUS_MOTION_TIMEOUT):
        return frozenset()                  # no motion result: neither frame nor observation
    if status in (turn_status.STATUS_PERCEPTION_FAILED, turn_status.STATUS_PERCEPTION_TIMEOUT):
        return frozenset({FRAME})
    return frozenset({FRAME, OBSERVATION})


class StampPairer:
    """
    Holds the parts of at most `capacity` turns by stamp; hands each turn over once complete.

    needs(turn) returns the kinds besides TURN that the turn comes with. add() returns the
    turn's parts {kind: value} when that add completed it, else None. A turn pushed out by newer
    ones before it was complete is counted in `dropped`; a part that arrives for a turn already
    handed over (or dropped) is ignored and counted in `late`.
    """

    def __init__(self, needs, capacity=16):
        """Pair with needs(turn) -> the other kinds it comes with; hold at most capacity."""
        if capacity < 1:
            raise ValueError(f'capacity must be >= 1, got {capacity}')
        self.needs = needs
        self.capacity = capacity
        self._pending = OrderedDict()       # stamp -> {kind: value}, oldest first
        self._closed = deque(maxlen=4 * capacity)
        self._closed_set = set()
        self.completed = 0
        self.dropped = 0
        self.late = 0

    def __len__(self):
        """Return the number of turns held, waiting for parts."""
        return len(self._pending)

    def add(self, stamp, kind, value):
        """Add one part of the turn stamped `stamp`; return its parts once complete, else None."""
        if kind not in KINDS:
            raise ValueError(f"kind '{kind}' is not one of {KINDS}")
        if stamp in self._closed_set:
            self.late += 1
            return None
        parts = self._pending.setdefault(stamp, {})
        parts[kind] = value                 # the same part again: the newest counts
        if TURN in parts and self.needs(parts[TURN]) <= parts.keys():
            del self._pending[stamp]
            self._close(stamp)
            self.completed += 1
            return parts
        while len(self._pending) > self.capacity:
            oldest, _ = self._pending.popitem(last=False)
            self._close(oldest)
            self.dropped += 1
        return None

    def _close(self, stamp):
        if len(self._closed) == self._closed.maxlen:
            self._closed_set.discard(self._closed[0])
        self._closed.append(stamp)
        self._closed_set.add(stamp)
