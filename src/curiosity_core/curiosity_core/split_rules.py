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
  the learning progress of a side (progress.learning_progress; sides_progress computes it for
  every candidate at once). Explauto draws random candidates instead when a region holds more
  than max_points_per_region points; its tree never reaches that branch (a leaf splits when it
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

import numpy as np

from curiosity_core.competence import cosine_similarity_matrix

# Variance given to a side with fewer than 2 vectors (the authors' constant).
SMALL_SIDE_VARIANCE = 100.0


def midpoint_candidates(values):
    """Return the midpoints of consecutive sorted values."""
    ordered = np.sort(np.asarray(values, np.float64))
    return (ordered[:-1] + ordered[1:]) / 2.0


def best_interest(values, competences, vectors, low, high, window):
    """Return Explauto's best_interest_diff split value."""
    values = np.asarray(values, np.float64)
    competences = np.asarray(competences, np.float64)
    candidates = midpoint_candidates(values)
    lower = values[None, :] < candidates[:, None]          # (candidate, point in time order)
    n_lower = lower.sum(axis=1)
    fitness = n_lower * (len(values) - n_lower) * np.abs(
        sides_progress(lower, competences, window) - sides_progress(~lower, competences, window))
    return float(candidates[np.argmax(fitness)])


def sides_progress(members, competences, window):
    """
    Return progress.learning_progress of each row's side, for all rows at once.

    members: boolean (rows, n), True where a point (time order, oldest first) is on the side.
    Equal to learning_progress(competences[row], window) for every row up to summation
    rounding; one pass of array operations instead of two Python calls per candidate.
    """
    from_newest = np.cumsum(members[:, ::-1], axis=1)[:, ::-1]     # 1 = the side's newest
    count = np.minimum(members.sum(axis=1), window)[:, None]        # the window actually used
    half = count // 2
    newer = members & (from_newest <= count - half)
    older = members & (from_newest > count - half) & (from_newest <= count)
    with np.errstate(divide='ignore', invalid='ignore'):
        progress = np.abs((newer * competences).sum(axis=1) / (count - half)[:, 0]
                          - (older * competences).sum(axis=1) / half[:, 0])
    return np.where(count[:, 0] <= 1, 0.0, progress)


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
