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
    """The region list does not describe a tree (unknown parent, cycle, duplicate id)."""


@dataclass(frozen=True)
class Node:
    """One region of the tree: its id, parent, whether it is a leaf, category and turns."""

    id: int
    parent_id: int
    is_leaf: bool
    category_id: int
    point_turn_indices: tuple


def _field(region, name):
    return region[name] if isinstance(region, dict) else getattr(region, name)


class CategoryTree:
    """The categories (leaves) of an interest tree and the rings of their neighbours."""

    def __init__(self, regions, turn_index=0):
        """
        Build the tree from regions (dicts or Region messages), the root first.

        Raises CategoryTreeError when a parent is unknown, an id repeats, there is not exactly
        one root, or two leaves share a category id.
        """
        self.turn_index = int(turn_index)
        self.nodes = {}
        for region in regions:
            node = Node(int(_field(region, 'id')), int(_field(region, 'parent_id')),
                        bool(_field(region, 'is_leaf')), int(_field(region, 'category_id')),
                        tuple(int(t) for t in _field(region, 'point_turn_indices')))
            if node.id in self.nodes:
                raise CategoryTreeError(f'region id {node.id} appears twice')
            self.nodes[node.id] = node
        roots = [n.id for n in self.nodes.values() if n.parent_id < 0]
        if len(roots) != 1:
            raise CategoryTreeError(f'expected one root region, found {len(roots)}: {roots}')
        self.root_id = roots[0]
        self.children = {node_id: [] for node_id in self.nodes}
        for node in self.nodes.values():
            if node.parent_id >= 0:
                if node.parent_id not in self.nodes:
                    raise CategoryTreeError(
                        f'region {node.id} names parent {node.parent_id}, '
                        'which is not in the tree')
                self.children[node.parent_id].append(node.id)
        if self._reachable() != len(self.nodes):
            raise CategoryTreeError('some regions are not reachable from the root (a cycle)')
        self._leaf_by_category = {}
        for node in self.nodes.values():
            if node.is_leaf:
                if node.category_id < 0:
                    raise CategoryTreeError(f'leaf {node.id} has category id {node.category_id}')
                if node.category_id in self._leaf_by_category:
                    raise CategoryTreeError(f'category id {node.category_id} on two leaves')
                self._leaf_by_category[node.category_id] = node.id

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
            stack.extend(self.children[node.id])
        return sorted(out)

    def neighbour_rings(self, category_id):
        """
        Return the other categories in rings of growing tree distance, nearest first.

        Ring k holds the leaves under the k-th ancestor that no nearer ring holds; empty rings
        (none occur in a binary tree, but a tree may be pruned) are left out.
        """
        seen = {int(category_id)}
        rings = []
        for ancestor in self.ancestors(category_id):
            ring = [c for c in self.leaves_under(ancestor) if c not in seen]
            seen.update(ring)
            if ring:
                rings.append(ring)
        return rings

    def all_neighbour_rings(self):
        """Return {category id: its neighbour rings} for every category."""
        return {c: self.neighbour_rings(c) for c in self.category_ids}

    def exemplar_labels(self):
        """Return {turn index: category id} over every leaf's points."""
        return {t: c for c in self.category_ids for t in self.turns_of(c)}
