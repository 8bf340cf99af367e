# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The category tree: leaves, ancestry, neighbour rings, and refusals of what is not a tree."""

import time
from types import SimpleNamespace

from grounding.category_tree import CategoryTree, CategoryTreeError
from grounding.synthetic import chain_regions, synthetic_run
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


def binary(node_id, parent, leaf, lower=-1, upper=-1, turns=()):
    return dict(region(node_id, parent, leaf, turns), lower_child_id=lower,
                upper_child_id=upper)


@pytest.mark.parametrize('regions,reason', [
    ([region(0, -1, False), region(1, 0, True), region(2, 1, True)],
     r'leaf region 1 has child regions \[2\]'),
    ([region(0, -1, False), region(1, 0, True), region(2, 0, False)],
     'inner region 2 has no child regions'),
    ([binary(0, -1, False), binary(1, 0, True), binary(2, 0, True)],
     r'inner region 0 names child ids -1 and -1, but the regions naming it as their parent '
     r'are \[1, 2\]'),
    ([binary(0, -1, False, 1, 9), binary(1, 0, True), binary(2, 0, True)],
     'region 0 names child 9, which is not in the tree'),
    ([binary(0, -1, False, 1, 2), binary(1, 0, True, 2, -1), binary(2, 0, True)],
     'leaf region 1 names child ids 2 and -1'),
    ([region(0, -1, False), region(1, -5, True)], 'names parent -5, which is not'),
    ([region(0, -1, False), region(1, 0, True, [4, 5]), region(2, 0, True, [6, 4])],
     'turn 4 is a point of two leaves: regions 1 and 2'),
    ([region(0, -1, False), region(1, 0, True, [4, 4]), region(2, 0, True)],
     'turn 4 is twice a point of leaf 1'),
    ([region(-3, -1, True)], 'region id -3 is negative'),
])
def test_malformed_trees_are_refused_naming_the_fault(regions, reason):
    with pytest.raises(CategoryTreeError, match=reason):
        CategoryTree(regions)


def test_the_synthetic_trees_are_well_formed():
    run = synthetic_run(n_categories=5, per_category=3, dim=2, seed=1)
    assert CategoryTree(run['regions']).category_ids == [4, 5, 6, 7, 8]
    assert len(CategoryTree(chain_regions(30)).category_ids) == 30


class CountingDict(dict):
    """A dict that counts its look-ups."""

    lookups = 0

    def __getitem__(self, key):
        CountingDict.lookups += 1
        return super().__getitem__(key)


def test_rings_of_an_800_leaf_chain_visit_each_region_once():
    # A chain is the worst case: depth 800. The rings used to walk the subtree of every
    # ancestor of every leaf (cubic: ~52 s here); now one numbering visits each region once.
    tree = CategoryTree(chain_regions(800), turn_index=1)
    tree.children = CountingDict(tree.children)
    CountingDict.lookups = 0
    started = time.perf_counter()
    rings = tree.all_neighbour_rings()
    elapsed = time.perf_counter() - started
    print(f'all_neighbour_rings of an 800-leaf chain: {elapsed:.2f} s')
    assert CountingDict.lookups == len(tree.nodes)
    assert tree.all_neighbour_rings() is rings and CountingDict.lookups == len(tree.nodes)
    assert rings[1] == [[c for c in tree.category_ids if c != 1]]
    deepest = tree.category_ids[-1]
    assert rings[deepest][0] == [deepest - 1] and len(rings[deepest]) == 799
    for category in (1, 401, deepest):
        flat = [c for ring in rings[category] for c in ring]
        assert sorted(flat) == [c for c in tree.category_ids if c != category]
