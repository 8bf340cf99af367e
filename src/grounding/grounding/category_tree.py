# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The interest tree as WAC sees it: categories (its leaves), their ancestry and their turns.

Built from InterestTree-like data (a list of regions with ``id``, ``parent_id``, ``is_leaf``,
``category_id`` and ``point_turn_indices``), as dicts or as message objects, so that the library
is used and tested without ROS.

**Neighbouring categories.** The neighbours of a category are the other leaves, in *rings* of
growing tree distance: ring 1 is the leaves of its sibling subtree (the other leaves under its
parent), ring 2 the leaves under its grandparent that ring 1 does not hold, and so on up to the
root. Leaves in a near ring are regions of the motor space that were one region until a split,
so they are the categories the robot most easily confuses; WAC draws its negatives from them
first (see :mod:`grounding.wac`).
"""

from dataclasses import dataclass


class CategoryTreeError(ValueError):
    """The region list does not describe a tree (unknown parent, cycle, duplicate id, ...)."""


@dataclass(frozen=True)
class Node:
    """One region of the tree: its id, parent, whether it is a leaf, category and turns."""

    region_id: int
    parent_id: int
    is_leaf: bool
    category_id: int
    point_turn_indices: tuple


_ABSENT = object()


def _field(region, name, default=_ABSENT):
    if isinstance(region, dict):
        value = region.get(name, default)
    else:
        value = getattr(region, name, default)
    if value is _ABSENT:
        raise CategoryTreeError(f'a region has no {name!r}')
    return value


class CategoryTree:
    """The categories (leaves) of an interest tree and the rings of their neighbours."""

    def __init__(self, regions, turn_index=0):
        """
        Build the tree from regions (dicts or Region messages), the root first.

        Raises CategoryTreeError naming the fault when the regions are not one tree: an id
        repeats or is negative, a parent is unknown, there is not exactly one root, a region
        is unreachable (a cycle), a leaf has children, an inner region has none, the child ids
        a region names (``lower_child_id`` / ``upper_child_id``, checked when given) disagree
        with the parents its children name, a leaf has no category id, two leaves share a
        category id, or one turn is a point of two leaves (or twice of one).
        All the work is linear in the number of regions and points.
        """
        self.turn_index = int(turn_index)
        self.nodes = {}
        named_children = {}
        for region in regions:
            node = Node(int(_field(region, 'id')), int(_field(region, 'parent_id')),
                        bool(_field(region, 'is_leaf')), int(_field(region, 'category_id')),
                        tuple(int(t) for t in _field(region, 'point_turn_indices')))
            if node.region_id < 0:
                raise CategoryTreeError(f'region id {node.region_id} is negative')
            if node.region_id in self.nodes:
                raise CategoryTreeError(f'region id {node.region_id} appears twice')
            self.nodes[node.region_id] = node
            lower = _field(region, 'lower_child_id', None)
            upper = _field(region, 'upper_child_id', None)
            if lower is not None or upper is not None:
                named_children[node.region_id] = tuple(
                    -1 if c is None else int(c) for c in (lower, upper))
        for node in self.nodes.values():
            if node.parent_id != -1 and node.parent_id not in self.nodes:
                raise CategoryTreeError(f'region {node.region_id} names parent {node.parent_id}, '
                                        'which is not in the tree')
        roots = [n.region_id for n in self.nodes.values() if n.parent_id == -1]
        if len(roots) != 1:
            raise CategoryTreeError(f'expected one root region, found {len(roots)}: {roots}')
        self.root_id = roots[0]
        self.children = {node_id: [] for node_id in self.nodes}
        for node in self.nodes.values():
            if node.parent_id >= 0:
                self.children[node.parent_id].append(node.region_id)
        if self._reachable() != len(self.nodes):
            raise CategoryTreeError('some regions are not reachable from the root (a cycle)')
        for node in self.nodes.values():
            self._check_children(node, named_children.get(node.region_id))
        self._leaf_by_category = {}
        leaf_of_turn = {}
        for node in self.nodes.values():
            if not node.is_leaf:
                continue
            if node.category_id < 0:
                raise CategoryTreeError(
                    f'leaf {node.region_id} has category id {node.category_id}')
            if node.category_id in self._leaf_by_category:
                raise CategoryTreeError(f'category id {node.category_id} on two leaves')
            self._leaf_by_category[node.category_id] = node.region_id
            for turn in node.point_turn_indices:
                other = leaf_of_turn.setdefault(turn, node.region_id)
                if other != node.region_id:
                    raise CategoryTreeError(
                        f'turn {turn} is a point of two leaves: '
                        f'regions {other} and {node.region_id}')
            if len(set(node.point_turn_indices)) != len(node.point_turn_indices):
                seen = set()
                twice = next(t for t in node.point_turn_indices if t in seen or seen.add(t))
                raise CategoryTreeError(f'turn {twice} is twice a point of leaf {node.region_id}')
        self._leaf_order = None         # built on the first ring request (see _index)
        self._span = None
        self._rings = None

    def _check_children(self, node, named):
        children = self.children[node.region_id]
        if node.is_leaf and children:
            raise CategoryTreeError(f'leaf region {node.region_id} has child regions {children}')
        if not node.is_leaf and not children:
            raise CategoryTreeError(f'inner region {node.region_id} has no child regions')
        if named is None:
            return
        if node.is_leaf:
            if named != (-1, -1):
                raise CategoryTreeError(
                    f'leaf region {node.region_id} names child ids {named[0]} and {named[1]}; '
                    'a leaf has none (-1)')
            return
        for child in named:
            if child != -1 and child not in self.nodes:
                raise CategoryTreeError(f'region {node.region_id} names child {child}, '
                                        'which is not in the tree')
        if -1 in named or sorted(named) != sorted(children):
            raise CategoryTreeError(
                f'inner region {node.region_id} names child ids {named[0]} and {named[1]}, '
                'but the '
                f'regions naming it as their parent are {sorted(children)}')

    @classmethod
    def from_message(cls, tree):
        """Build from a curiosity_msgs/InterestTree (or anything with turn_index and regions)."""
        return cls(tree.regions, tree.turn_index)

    def _reachable(self):
        seen, stack = 0, [self.root_id]
        visited = set()
        while stack:
            node_id = stack.pop()
            if node_id in visited:
                continue
            visited.add(node_id)
            seen += 1
            stack.extend(self.children[node_id])
        return seen

    @property
    def category_ids(self):
        """Return the category ids of the leaves, sorted."""
        return sorted(self._leaf_by_category)

    def has_category(self, category_id):
        """Return True when category_id is the category of a current leaf."""
        return int(category_id) in self._leaf_by_category

    def turns_of(self, category_id):
        """Return the turn indices of a category's exemplars, oldest first."""
        return self.nodes[self._leaf_by_category[category_id]].point_turn_indices

    def ancestors(self, category_id):
        """Return the node ids above a category's leaf, its parent first, the root last."""
        out = []
        node = self.nodes[self._leaf_by_category[category_id]]
        while node.parent_id >= 0:
            out.append(node.parent_id)
            node = self.nodes[node.parent_id]
        return out

    def leaves_under(self, node_id):
        """Return the category ids of the leaves in the subtree of node_id, sorted."""
        out, stack = [], [node_id]
        while stack:
            node = self.nodes[stack.pop()]
            if node.is_leaf:
                out.append(node.category_id)
            stack.extend(self.children[node.region_id])
        return sorted(out)

    def _index(self):
        """
        Index the leaves depth first, once per tree: the leaves of a subtree are one span.

        One visit per region; afterwards the leaves under any region are a slice of
        ``_leaf_order`` (``_span[node id]`` = (start, end)), so a ring costs its own size.
        """
        if self._span is not None:
            return
        order, span = [], {}
        stack = [(self.root_id, False)]
        while stack:
            node_id, done = stack.pop()
            if done:
                span[node_id] = (span[node_id], len(order))
                continue
            span[node_id] = len(order)
            node = self.nodes[node_id]
            if node.is_leaf:
                order.append(node.category_id)
            stack.append((node_id, True))
            stack.extend((child, False) for child in reversed(self.children[node_id]))
        self._leaf_order, self._span = order, span

    def neighbour_rings(self, category_id):
        """
        Return the other categories in rings of growing tree distance, nearest first.

        Ring k holds the leaves under the k-th ancestor that no nearer ring holds (those under
        the (k-1)-th ancestor), each ring sorted; empty rings are left out. Costs the depth of
        the leaf plus the size of the rings (after one linear numbering of the tree).
        """
        self._index()
        order, span = self._leaf_order, self._span
        rings = []
        inner = self._leaf_by_category[int(category_id)]
        for ancestor in self.ancestors(category_id):
            start, end = span[ancestor]
            skip_start, skip_end = span[inner]
            ring = order[start:skip_start] + order[skip_end:end]
            if ring:
                rings.append(sorted(ring))
            inner = ancestor
        return rings

    def all_neighbour_rings(self):
        """
        Return {category id: its neighbour rings} for every category (computed once per tree).

        The result is shared: do not change it.
        """
        if self._rings is None:
            self._rings = {c: self.neighbour_rings(c) for c in self.category_ids}
        return self._rings

    def exemplar_labels(self):
        """Return {turn index: category id} over every leaf's points."""
        return {t: c for c in self.category_ids for t in self.turns_of(c)}
