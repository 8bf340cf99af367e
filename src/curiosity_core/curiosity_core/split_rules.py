# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Where a full region splits, on its split axis.

Every rule gets the region's points in time order (oldest first): their values on the split
axis, their competences, their sensory vectors (only rules in NEEDS_VECTORS get them), the
region's bounds on the axis and the progress window, and returns the split value. Points below
it go to the lower child, points at or above it to the upper child (Region.msg's convention;
Explauto sends a point equal to the split value lower at split time but upper when added
later — with midpoint candidates and continuous goals this never happens).

- best_interest: Explauto's 'best_interest_diff' (Baranes & Oudeyer 2013). Candidates are the
  midpoints of consecutive sorted values; the winner maximises |L| * |G| * |P(L) - P(G)|, with P
  the learning progress of a side (progress.learning_progress; side_progress, compiled, here).
  Explauto draws random candidates instead when a region holds more than
  max_points_per_region points; its tree never reaches that branch (a leaf splits when it
  holds exactly the limit), so it is left out.
- variance_cosine: the paper's rule (experiments 2 and 3). Same candidates; for each side the
  population variance of the pairwise cosine similarities of its sensory vectors (100 when the
  side has fewer than 2 vectors); the winner maximises |L| * |G| / (var_L + var_G) (+inf when
  both variances are 0: two perfectly uniform sides). One Gram matrix per split and 2-D prefix
  sums give every candidate's sums in O(n²) in all.
- median: np.median of the values (Explauto's 'median').
- middle: the middle of the region's bounds (Explauto's 'middle'; may leave a child empty).

Ties go to the first (lowest) candidate, as np.argmax does in Explauto.
"""

from curiosity_core.competence import cosine_similarity_matrix
import numba
import numpy as np

# Variance given to a side with fewer than 2 vectors (the authors' constant).
SMALL_SIDE_VARIANCE = 100.0


def best_interest(values, competences, vectors, low, high, window):
    """Return Explauto's best_interest_diff split value."""
    values = np.asarray(values, np.float64)
    if len(values) < 2:
        raise ValueError(f'best_interest needs at least 2 points to split, got {len(values)}')
    return best_interest_value(values, np.asarray(competences, np.float64), window)


@numba.njit(cache=True, nogil=True)
def best_interest_value(values, competences, window):
    """Return the candidate maximising |L| * |G| * |P(L) - P(G)| (the first on a tie)."""
    # Compiled: a split tries every candidate on every point, O(n²), ~80 µs in numpy for
    # a region of 30 points at the paper's settings, ~3 µs here.
    n = len(values)
    ordered = np.sort(values)
    lower = np.empty(n, np.bool_)
    best, best_fitness = 0.0, -1.0
    for c in range(n - 1):
        candidate = (ordered[c] + ordered[c + 1]) / 2.0
        n_lower = 0
        for j in range(n):
            lower[j] = values[j] < candidate
            n_lower += lower[j]
        fitness = n_lower * (n - n_lower) * abs(side_progress(lower, True, competences, window)
                                                - side_progress(lower, False, competences,
                                                                window))
        if fitness > best_fitness:
            best, best_fitness = candidate, fitness
    return best


@numba.njit(cache=True, nogil=True)
def side_progress(members, side, competences, window):
    """
    Return progress.learning_progress of the points j with members[j] == side.

    Points in time order, oldest first; the newer half of the side's last `window` points
    against the older half, summed newest first (equal to learning_progress up to rounding).
    """
    count = 0
    for j in range(len(members)):
        count += members[j] == side
    used = min(count, window)
    if used <= 1:
        return 0.0
    half = used // 2
    newer, older, seen = 0.0, 0.0, 0
    for j in range(len(members) - 1, -1, -1):
        if members[j] == side:
            if seen < used - half:
                newer += competences[j]
            else:
                older += competences[j]
            seen += 1
            if seen == used:
                break
    return abs(newer / (used - half) - older / half)


def pairwise_variance_by_prefix(similarity):
    """
    Return var_lower[m] and var_upper[m] for m = 0..n: the variance of the pairwise similarities.

    var_lower[m] is over the pairs among the first m rows, var_upper[m] over the pairs among the
    rows from m on; SMALL_SIDE_VARIANCE where a side has fewer than 2 rows.
    """
    n = len(similarity)
    pairs = np.triu(similarity, 1)
    squares = pairs * pairs
    variances = []
    for matrix in (pairs, squares):
        both = matrix.cumsum(0).cumsum(1)        # both[i, j] = sum of matrix[:i+1, :j+1]
        rows = matrix.sum(1).cumsum()            # rows[i] = sum of matrix[:i+1, :]
        total = matrix.sum()
        lower = np.zeros(n + 1)
        upper = np.full(n + 1, total)
        lower[1:] = np.diagonal(both)
        upper[1:] = total - rows
        variances.append((lower, upper))
    (sum_l, sum_u), (sq_l, sq_u) = variances
    m = np.arange(n + 1)
    count_l = m * (m - 1) / 2.0
    count_u = (n - m) * (n - m - 1) / 2.0
    with np.errstate(invalid='ignore', divide='ignore'):
        var_l = np.maximum(sq_l / count_l - (sum_l / count_l) ** 2, 0.0)
        var_u = np.maximum(sq_u / count_u - (sum_u / count_u) ** 2, 0.0)
    var_l[m < 2] = SMALL_SIDE_VARIANCE
    var_u[(n - m) < 2] = SMALL_SIDE_VARIANCE
    return var_l, var_u


def variance_cosine(values, competences, vectors, low, high, window):
    """Return the paper's variance-of-cosine-similarity split value."""
    values = np.asarray(values, np.float64)
    order = np.argsort(values, kind='stable')
    ordered = values[order]
    candidates = (ordered[:-1] + ordered[1:]) / 2.0
    similarity = cosine_similarity_matrix(np.asarray(vectors)[order])
    var_l, var_u = pairwise_variance_by_prefix(similarity)
    # Lower side of a candidate = values below it = a prefix of the sorted order.
    n_lower = np.searchsorted(ordered, candidates, side='left')
    n_upper = len(values) - n_lower
    with np.errstate(divide='ignore', invalid='ignore'):
        score = n_lower * n_upper / (var_l[n_lower] + var_u[n_lower])
    score = np.where(np.isnan(score), 0.0, score)
    return float(candidates[np.argmax(score)])


def median(values, competences, vectors, low, high, window):
    """Return the median of the values on the split axis."""
    return float(np.median(values))


def middle(values, competences, vectors, low, high, window):
    """Return the middle of the region on the split axis."""
    return (float(low) + float(high)) / 2.0


SPLIT_RULES = {
    'best_interest': best_interest,
    'variance_cosine': variance_cosine,
    'median': median,
    'middle': middle,
}
NEEDS_VECTORS = frozenset({'variance_cosine'})
