# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The category tree: leaves, ancestry, neighbour rings, and refusals of what is not a tree."""

from types import SimpleNamespace

from grounding.category_tree import CategoryTree, CategoryTreeError
import pytest


def region(node_id, parent, leaf, turns=()):
    return {'id': node_id, 'parent_id': parent, 'is_leaf': leaf,
            'category_id': node_id if leaf else -1, 'point_turn_indices': list(turns)}


# 0 -> (1, 2); 1 -> (3, 4); 2 -> (5, 6); 3 -> (7, 8). Leaves: 4, 5, 6, 7, 8.
REGIONS = [region(0, -1, False), region(1, 0, False), region(2, 0, False),
           region(3, 1, False), region(4, 1, True, [2, 9]), region(5, 2, True, [3]),
           region(6, 2, True, [4]), region(7, 3, True, [0, 5]), region(8, 3, True, [1])]


def test_leaves_are_the_categories_with_their_turns():
    tree = CategoryTree(REGIONS, turn_index=9)
    assert tree.category_ids == [4, 5, 6, 7, 8]
    assert tree.turns_of(7) == (0, 5)
    assert tree.exemplar_labels() == {2: 4, 9: 4, 3: 5, 4: 6, 0: 7, 5: 7, 1: 8}
    assert tree.ancestors(7) == [3, 1, 0]
    assert tree.has_category(4) and not tree.has_category(3)


def test_neighbour_rings_widen_from_the_sibling_subtree_to_the_root():
    tree = CategoryTree(REGIONS)
    assert tree.neighbour_rings(7) == [[8], [4], [5, 6]]
    assert tree.neighbour_rings(4) == [[7, 8], [5, 6]]
    assert tree.neighbour_rings(5) == [[6], [4, 7, 8]]
    for category, rings in tree.all_neighbour_rings().items():
        flat = [c for ring in rings for c in ring]
        assert sorted(flat) == [c for c in tree.category_ids if c != category]


def test_a_single_root_leaf_has_no_neighbours():
    tree = CategoryTree([region(0, -1, True, [0, 1])])
    assert tree.category_ids == [0]
    assert tree.neighbour_rings(0) == []


def test_message_like_regions_are_read_by_attribute():
    msg = SimpleNamespace(turn_index=3, regions=[SimpleNamespace(**r) for r in REGIONS])
    tree = CategoryTree.from_message(msg)
    assert tree.turn_index == 3 and tree.category_ids == [4, 5, 6, 7, 8]


@pytest.mark.parametrize('regions,reason', [
    ([region(0, -1, True), region(0, -1, True)], 'appears twice'),
    ([region(0, -1, False), region(1, 5, True)], 'names parent 5'),
    ([region(0, -1, True), region(1, -1, True)], 'one root'),
    ([], 'one root'),
    ([dict(region(0, -1, True), category_id=-1)], 'category id -1'),
    ([region(0, -1, False), region(1, 2, True), region(2, 1, False)], 'not reachable'),
    ([region(0, -1, False), dict(region(1, 0, True), category_id=7),
      dict(region(2, 0, True), category_id=7)], 'on two leaves'),
])
def test_what_is_not_a_tree_is_refused(regions, reason):
    with pytest.raises(CategoryTreeError, match=reason):
        CategoryTree(regions)
