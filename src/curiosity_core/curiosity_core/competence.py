# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Competence: how well a predicted sensory vector matched the observed one.

Euclidean forms as Explauto 1.4.0 defines them (explauto/interest_model/competences.py):

    competence_dist(t, r) = -clip(||t - r||, dist_min, dist_max)       in [-dist_max, -dist_min]
    competence_exp(t, r)  = exp(power * competence_dist(t, r))          in (0, 1]

Explauto's interest-tree default is competence_exp with dist_min 0, dist_max 10, power 1, i.e.
exp(-min(d, 10)).

The paper's cosine form (experiments 1-3):

    cos_dist(t, e) = 1 - cos(t, e)                                      in [0, 2]
    competence_cosine(t, e) = exp(-2 * cos_dist(t, e))                  in [e^-4, 1]

"Nothing seen" is the vector of -1s that perception returns when no object was kept. Its raw
cosine with an embedding depends on the embedding's mean sign, which says nothing about the
scene, so it is handled explicitly (the same rule serves the variance-of-cosine split):

- both vectors "nothing seen": cosine 1 (the prediction that nothing would be seen was right);
- exactly one "nothing seen": cosine 0 (presence and absence are unrelated outcomes), so
  cos_dist 1 and competence exp(-2) ~ 0.135;
- a zero vector (no direction): cosine 0 with anything.

A vector counts as "nothing seen" when every value is within 1e-6 of -1: an LWLR prediction
from neighbours that all saw nothing reproduces -1 only up to rounding.
"""

import math

from curiosity_common.nothing_seen import is_nothing_seen, NOTHING_SEEN_ATOL, \
    NOTHING_SEEN_VALUE
import numpy as np


def competence_dist(target, reached, dist_min=0.0, dist_max=1.0):
    """Return Explauto's competence_dist: -clip(||target - reached||, dist_min, dist_max)."""
    difference = np.subtract(target, reached, dtype=np.float64)
    distance = math.sqrt(difference @ difference)
    return -min(max(distance, dist_min), dist_max)


def competence_exp(target, reached, dist_min=0.0, dist_max=1.0, power=1.0):
    """Return Explauto's competence_exp: exp(power * competence_dist)."""
    return math.exp(power * competence_dist(target, reached, dist_min, dist_max))


def cosine_similarity(a, b):
    """Return cos(a, b) with the 'nothing seen' and zero-vector rules of the module doc."""
    a_none, b_none = is_nothing_seen(a), is_nothing_seen(b)
    if a_none or b_none:
        return 1.0 if a_none and b_none else 0.0
    a = np.asarray(a, np.float64)
    b = np.asarray(b, np.float64)
    norms = np.linalg.norm(a) * np.linalg.norm(b)
    if norms == 0.0:
        return 0.0
    # Rounding can push |cos| a hair past 1.
    return float(np.clip(np.dot(a, b) / norms, -1.0, 1.0))


def cosine_distance(a, b):
    """Return 1 - cos(a, b), in [0, 2]."""
    return 1.0 - cosine_similarity(a, b)


def competence_cosine(target, reached):
    """Return the paper's competence exp(-2 * (1 - cos(target, reached)))."""
    return float(np.exp(-2.0 * cosine_distance(target, reached)))


def cosine_similarity_matrix(vectors):
    """
    Return the matrix of pairwise cosine similarities of the rows of vectors.

    The same 'nothing seen' and zero-vector rules as cosine_similarity hold for every pair.
    """
    vectors = np.asarray(vectors, np.float64)
    norms = np.linalg.norm(vectors, axis=1)
    none = np.all(np.abs(vectors - NOTHING_SEEN_VALUE) <= NOTHING_SEEN_ATOL, axis=1)
    unit = np.zeros_like(vectors)
    usable = (norms > 0) & ~none
    unit[usable] = vectors[usable] / norms[usable, None]
    similarity = np.clip(unit @ unit.T, -1.0, 1.0)
    similarity[np.ix_(none, none)] = 1.0
    return similarity


COMPETENCES = ('euclidean_exp', 'euclidean_dist', 'cosine')


def make_competence(name, dist_min=0.0, dist_max=10.0, power=1.0):
    """Return the competence function called name, f(predicted, observed) -> float."""
    if name == 'euclidean_exp':
        return lambda t, r: competence_exp(t, r, dist_min, dist_max, power)
    if name == 'euclidean_dist':
        return lambda t, r: competence_dist(t, r, dist_min, dist_max)
    if name == 'cosine':
        return competence_cosine
    raise ValueError(f"competence '{name}' is unknown; expected one of {COMPETENCES}")
