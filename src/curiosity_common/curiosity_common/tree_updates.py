# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The interest tree on the wire: full snapshots now and then, and what each turn changed.

Publishing the whole tree every turn costs O(points x depth) a turn, so a run's bytes grow with
the square of its length. The curiosity node therefore publishes a full InterestTree snapshot
only at turns 0, 1, 3, 7, ... (2^k - 1), at the run's last turn and when a new subscriber
matches, and after every turn an InterestTreeUpdate with only the nodes that turn changed:

- the path of its point from the root (counts and progress changed), and the nodes a split
  created;
- each node's point_turn_indices holds only the points this update adds to it (all of them for
  a node the update creates), oldest first;
- base_point_count is the root's point count of the tree the update applies to, so that a
  reader knows whether the update follows on from what it holds.

TreeState rebuilds the full tree from a snapshot and the updates after it, in any mix of old
(a snapshot every turn) and new streams; its regions() equal the snapshot the node would have
published at that turn, field for field. No rclpy here: messages of rclpy or rosbags alike.
"""

SCALAR_FIELDS = ('id', 'parent_id', 'lower_child_id', 'upper_child_id', 'depth', 'is_leaf',
                 'category_id', 'split_axis', 'split_value', 'point_count',
                 'learning_progress', 'max_leaf_progress')
LIST_FIELDS = ('lower_bounds', 'upper_bounds', 'point_turn_indices')


class TreeUpdateError(ValueError):
    """An update that does not apply to the tree held (a gap, or a malformed region)."""


def region_dict(region):
    """Return a Region message (rclpy or rosbags) as a dict of plain Python values."""
    out = {name: _plain(getattr(region, name)) for name in SCALAR_FIELDS}
    for name in LIST_FIELDS:
        out[name] = [_plain(value) for value in getattr(region, name)]
    return out


def _plain(value):
    return value.item() if hasattr(value, 'item') else value


def is_snapshot_turn(turn_index):
    """Return True for the turns after which the node publishes a full snapshot (2^k - 1)."""
    return turn_index >= 0 and (turn_index + 1) & turn_index == 0


class TreeState:
    """The full tree, rebuilt from snapshots and updates (region dicts by id)."""

    def __init__(self):
        self.regions_by_id = {}
        self.turn_index = None        # the turn the tree is at; None before the first snapshot
        self.changes = 0              # bumped whenever the tree changes (for lazy consumers)

    @property
    def point_count(self):
        """Return the root's point count (0 before the first snapshot)."""
        root = self.regions_by_id.get(0)
        return 0 if root is None else root['point_count']

    @property
    def ready(self):
        """Return True once a snapshot was taken."""
        return self.turn_index is not None

    def apply_snapshot(self, turn_index, regions):
        """Replace the tree with a full snapshot (Region messages or dicts)."""
        self.regions_by_id = {}
        for region in regions:
            record = region if isinstance(region, dict) else region_dict(region)
            self.regions_by_id[record['id']] = dict(record,
                                                    point_turn_indices=list(
                                                        record['point_turn_indices']))
        self.turn_index = int(turn_index)
        self.changes += 1

    def apply_update(self, turn_index, base_point_count, regions):
        """
        Apply one turn's update; return True if applied, False if the tree already holds it.

        Raises TreeUpdateError when the update cannot follow on from the tree held (no snapshot
        yet, or points missing in between: take the next snapshot) or is malformed; the tree
        held is unchanged then.
        """
        records = [r if isinstance(r, dict) else region_dict(r) for r in regions]
        if not self.ready:
            raise TreeUpdateError(f'update of turn {turn_index}: no snapshot taken yet')
        result = records[0]['point_count'] if records and records[0]['id'] == 0 \
            else base_point_count
        held = self.point_count
        if base_point_count != held:
            if result <= held:
                return False            # a snapshot already brought the tree past it
            raise TreeUpdateError(f'update of turn {turn_index} applies to a tree of '
                                  f'{base_point_count} points; the tree held has {held} (turn '
                                  f'{self.turn_index}): updates are missing in between')
        # Check everything first, then change the tree: a refused update leaves it as it was.
        created = set()
        for record in records:
            old = self.regions_by_id.get(record['id'])
            parent = record['parent_id']
            if parent != -1 and parent not in self.regions_by_id and parent not in created:
                raise TreeUpdateError(f"update of turn {turn_index}: region {record['id']}'s "
                                      f'parent {parent} is unknown')
            held_points = 0 if old is None else len(old['point_turn_indices'])
            points = held_points + len(record['point_turn_indices'])
            if points != record['point_count']:
                raise TreeUpdateError(f"update of turn {turn_index}: region {record['id']} "
                                      f'would hold {points} points but says '
                                      f"{record['point_count']}")
            if old is None:
                created.add(record['id'])
        # The points are appended in place: copying the root's list (every point) at every
        # turn would make an update cost O(run) instead of O(depth).
        for record in records:
            old = self.regions_by_id.get(record['id'])
            if old is None:
                self.regions_by_id[record['id']] = dict(
                    record, point_turn_indices=list(record['point_turn_indices']))
            else:
                points = old['point_turn_indices']
                points.extend(record['point_turn_indices'])
                old.update(record, point_turn_indices=points)
        self.turn_index = max(self.turn_index, int(turn_index))
        if records:
            self.changes += 1
        return True

    def regions(self):
        """
        Return every region dict by id (root first), as a snapshot lists them.

        The dicts and their lists are the state's own, changed in place by the next update:
        deep-copy (copy.deepcopy) what you keep.
        """
        return [self.regions_by_id[i] for i in sorted(self.regions_by_id)]


def tree_states(snapshots, updates, problems=None):
    """
    Yield (turn index, region dicts) of the tree after every turn, from recorded messages.

    snapshots: InterestTree messages, updates: InterestTreeUpdate messages, each in any order
    (a bag's topics have no order between them: a late joiner gets a topic's history late).
    From the earliest snapshot, the updates are applied in turn order; where one does not
    follow on (a message lost), the next snapshot past it resynchronises and the fault goes to
    ``problems``. Without updates (a bag that recorded a snapshot every turn) the snapshots
    themselves come in turn order. The regions are the state's own, changed in place by the
    next step: deep-copy what you keep.
    """
    snapshots = sorted(snapshots, key=lambda t: (int(t.turn_index), _root_count(t.regions)))
    if not snapshots:
        return
    state = TreeState()
    if not updates:
        for snapshot in snapshots:
            state.apply_snapshot(snapshot.turn_index, snapshot.regions)
            yield state.turn_index, state.regions()
        return
    state.apply_snapshot(snapshots[0].turn_index, snapshots[0].regions)
    yield state.turn_index, state.regions()
    later = snapshots[1:]
    for update in sorted(updates, key=lambda u: int(u.turn_index)):
        try:
            applied = state.apply_update(update.turn_index, update.base_point_count,
                                         update.regions)
        except TreeUpdateError as error:
            resync = [s for s in later if int(s.turn_index) >= int(update.turn_index)]
            if problems is not None:
                problems.append(str(error))
            if not resync:
                return
            state.apply_snapshot(resync[0].turn_index, resync[0].regions)
            applied = True
        if applied:
            yield state.turn_index, state.regions()


def _root_count(regions):
    if not len(regions):
        return 0
    root = regions[0]
    return int(root['point_count'] if isinstance(root, dict) else root.point_count)
