# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import math

from curiosity_core import neighbours
from curiosity_core.neighbours import IncrementalNeighbours
from curiosity_core.sensorimotor import LWLRModel, solve_normal
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest


def test_weights_hand_case():
    # d = 0 and d = sigma: exp(0) and exp(-1/2), normalised
    w = LWLRModel.weights(np.array([0.0, 2.0]), sigma=2.0, motor_dims=2)
    e = math.exp(-0.5)
    assert w.tolist() == pytest.approx([1 / (1 + e), e / (1 + e)])
    # All underflow: uniform (Explauto's fallback)
    assert LWLRModel.weights(np.array([1e3, 2e3]), 0.1, 2).tolist() == [0.5, 0.5]
    # A weight below 1e-10 of the total / dims is dropped
    assert LWLRModel.weights(np.array([0.0, 1.0]), 0.1, 2)[1] == 0.0


def test_lwlr_reproduces_an_affine_map_exactly():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(2, 5))
    b = rng.normal(size=5)
    model = LWLRModel(2, k=10, sigma=30.0, sensory_dim=5)
    for m in rng.uniform([-180, -80], [180, 80], size=(50, 2)):
        model.update(m, m @ a + b)
    query = np.array([12.5, -33.0])
    assert model.predict(query, rng) == pytest.approx(query @ a + b, rel=1e-4, abs=1e-3)


def test_lwlr_hand_case_against_the_weighted_normal_equations():
    # Explauto's formulation: beta = pinv(X' W² X) X' W² Y, applied to the query directly.
    rng = np.random.default_rng(5)
    model = LWLRModel(2, k=4, sigma=5.0, sensory_dim=3)
    ms = rng.uniform(-10, 10, size=(12, 2))
    ys = rng.normal(size=(12, 3))
    for m, y in zip(ms, ys):
        model.update(m, y)
    query = np.array([0.5, -1.0])
    d = np.linalg.norm(ms - query, axis=1)
    near = np.argsort(d)[:4]
    w = np.exp(-d[near] ** 2 / 50.0)
    w /= w.sum()
    x = np.hstack([np.ones((4, 1)), ms[near]])
    wx = np.diag(w) @ x
    beta = np.linalg.pinv(wx.T @ wx) @ wx.T @ np.diag(w) @ ys[near].astype(np.float32)
    expected = np.concatenate(([1.0], query)) @ beta
    assert model.predict(query, rng) == pytest.approx(expected, rel=1e-4, abs=1e-5)


def test_bootstrap_is_uniform_in_the_sensory_bounds_until_k_points():
    model = LWLRModel(2, k=3, sensory_bounds=(-2.0, 4.0), sensory_dim=4)
    rng, twin = np.random.default_rng(9), np.random.default_rng(9)
    for i in range(3):
        assert model.bootstrapping
        p = model.predict((0, 0), rng)
        assert p.dtype == np.float32
        assert p.tolist() == pytest.approx((-2 + 6 * twin.random(4)).tolist())
        model.update((i, i), np.full(4, float(i)))
    assert not model.bootstrapping
    assert model.predict((1, 1), rng) == pytest.approx(np.ones(4), abs=1e-4)


def test_model_refuses_a_second_sensory_dimension():
    model = LWLRModel(2, sensory_dim=3)
    with pytest.raises(ValueError, match='sensory dimension is 3, not 4'):
        model.update((0, 0), np.zeros(4))


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 1500), st.integers(1, 12), st.integers(0, 2**32 - 1),
       st.sampled_from([neighbours.BRUTE_FORCE_MAX, 64]), st.booleans())
def test_incremental_neighbours_equal_brute_force(n, k, seed, brute_force_max, on_a_grid):
    # A small BRUTE_FORCE_MAX puts most points in the cKDTree (tree + scanned buffer merged);
    # points on an integer grid make equal distances.
    rng = np.random.default_rng(seed)
    points = rng.uniform(-100, 100, size=(n, 2))
    if on_a_grid:
        points = np.round(points / 20.0)
    saved, neighbours.BRUTE_FORCE_MAX = neighbours.BRUTE_FORCE_MAX, brute_force_max
    try:
        index = IncrementalNeighbours(2)
        for p in points:
            index.add(p)
    finally:
        neighbours.BRUTE_FORCE_MAX = saved
    queries = rng.uniform(-120, 120, size=(5, 2))
    for query in np.round(queries / 20.0) if on_a_grid else queries:
        d, i = index.query(query, k)
        brute = np.linalg.norm(points - query, axis=1)
        expected = np.lexsort((np.arange(n), brute))[:min(k, n)]
        assert d == pytest.approx(brute[expected]) and d == pytest.approx(brute[i])
        assert len(set(i.tolist())) == len(i)
        if not (on_a_grid and index.rebuilds):
            # Exact ties among the points in the cKDTree are broken by the tree.
            assert i.tolist() == expected.tolist()


def test_index_is_rebuilt_on_a_doubling_schedule_not_every_turn():
    index = IncrementalNeighbours(2)
    rng = np.random.default_rng(0)
    n = 6000
    for p in rng.random((n, 2)):
        index.add(p)
        assert len(index.points) - index._indexed < index.buffer_limit()
    # No tree up to BRUTE_FORCE_MAX points, then a rebuild every BUFFER_PER_ROOT * sqrt(N)
    # points: about (sqrt(6000) - sqrt(BRUTE_FORCE_MAX)) / (BUFFER_PER_ROOT / 2) rebuilds, not N.
    expected = (math.sqrt(n) - math.sqrt(neighbours.BRUTE_FORCE_MAX)) \
        / (neighbours.BUFFER_PER_ROOT / 2)
    assert index.rebuilds <= 2 + 1.2 * expected
    assert index.buffer_limit() <= neighbours.BUFFER_PER_ROOT * math.sqrt(n)


@pytest.mark.parametrize('seed', range(5))
def test_the_normal_equations_solve_equals_pinv(seed):
    rng = np.random.default_rng(seed)
    x = np.hstack([np.ones((10, 1)), rng.uniform([-180, -80], [180, 80], size=(10, 2))])
    w2 = rng.random(10) ** 2
    query = np.array([1.0, *rng.uniform([-180, -80], [180, 80])])
    full = (x * w2[:, None]).T @ x
    assert solve_normal(full, query) == pytest.approx(np.linalg.pinv(full) @ query, rel=1e-9)
    # Every neighbour at one rotation: rank 2, so pinv's minimum-norm answer, not a blow-up.
    x[:, 1] = 30.0
    deficient = (x * w2[:, None]).T @ x
    assert solve_normal(deficient, query) == pytest.approx(np.linalg.pinv(deficient) @ query,
                                                           rel=1e-6, abs=1e-12)
