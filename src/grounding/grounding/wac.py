# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Words-as-Classifiers (Kennington & Schlangen 2015) over the discovered categories.

One binary logistic regression per category: positives are the category's exemplars (sensory
vectors of the turns that fell in its region); negatives are exemplars drawn from neighbouring
categories, nearest ring first (:meth:`grounding.category_tree.CategoryTree.neighbour_rings`):

* ``n_neg = ceil(negative_ratio * n_pos)`` negatives are wanted;
* ring by ring, a ring whose exemplars do not exceed what is still wanted is taken whole, else
  what is still wanted is drawn from it uniformly without replacement, and sampling stops;
* when the rings run out (a small tree) the category trains with the negatives there are;
  exemplars whose category is in no ring (not in the tree) form a last ring.

Without rings every other category is one ring: the paper's "randomly sampled from other
regions". A category with fewer than ``min_exemplars`` exemplars, or without any negative,
gets no classifier (it is listed in ``skipped_``); it still lends its exemplars as negatives.

Prediction: the category whose classifier gives the highest probability, with that probability.
Each classifier scores independently (one-vs-rest), so a row of :meth:`predict_proba` does not
sum to 1. Ties go to the lower category id. Every random choice flows from ``random_state``.
"""

import math

import numpy as np
from sklearn.linear_model import LogisticRegression


class NotTrainedError(RuntimeError):
    """Prediction was asked before any category classifier was trained."""


def as_vectors(X, n_features=None, what='exemplars'):
    """Return X as a finite 2-d float array, checking its width against n_features."""
    X = np.asarray(X, dtype=float)
    if X.ndim == 1:
        X = X[np.newaxis, :]
    if X.ndim != 2 or X.shape[1] == 0:
        raise ValueError(f'{what}: expected vectors of at least one value, got shape {X.shape}')
    if n_features is not None and X.shape[1] != n_features:
        raise ValueError(f'{what}: vectors of {X.shape[1]} values; the classifiers were '
                         f'trained on {n_features}')
    if not np.all(np.isfinite(X)):
        raise ValueError(f'{what}: vectors hold NaN or infinite values')
    return X


class WordsAsClassifiers:
    """One logistic regression per category; predict = the most confident category."""

    def __init__(self, negative_ratio=1.0, min_exemplars=2, C=1.0, class_weight='balanced',
                 max_iter=1000, random_state=0):
        """
        Hold the parameters only (scikit-learn style); :meth:`fit` does the work.

        class_weight 'balanced' keeps a category's probability comparable with the others'
        when it found fewer negatives than it wanted.
        """
        self.negative_ratio = negative_ratio
        self.min_exemplars = min_exemplars
        self.C = C
        self.class_weight = class_weight
        self.max_iter = max_iter
        self.random_state = random_state

    def _check_parameters(self):
        if not self.negative_ratio > 0:
            raise ValueError(f'negative_ratio must be > 0, got {self.negative_ratio}')
        if int(self.min_exemplars) < 1:
            raise ValueError(f'min_exemplars must be >= 1, got {self.min_exemplars}')
        if not self.C > 0:
            raise ValueError(f'C must be > 0, got {self.C}')

    def fit(self, X, y, neighbour_rings=None):
        """
        Train a classifier per category of y on the exemplars X (one row per exemplar).

        neighbour_rings: {category id: [ring, ...]} (each ring a list of category ids, nearest
        first), e.g. CategoryTree.all_neighbour_rings(); None = all other categories, one ring.
        Returns self.
        """
        self._check_parameters()
        X = as_vectors(X)
        y = np.asarray(y, dtype=int).ravel()
        if len(y) != len(X):
            raise ValueError(f'{len(X)} exemplars but {len(y)} labels')
        rng = np.random.default_rng(self.random_state)
        self.n_features_in_ = X.shape[1]
        self.classifiers_ = {}
        self.negatives_ = {}
        self.skipped_ = {}
        labels, grouped = np.unique(y, return_inverse=True)
        by_category = dict(zip((int(c) for c in labels),
                               np.split(np.argsort(grouped, kind='stable'),
                                        np.cumsum(np.bincount(grouped))[:-1])))
        for category in labels:
            positives = by_category[int(category)]
            if len(positives) < int(self.min_exemplars):
                self.skipped_[int(category)] = (f'{len(positives)} exemplars, fewer than '
                                                f'min_exemplars {int(self.min_exemplars)}')
                continue
            rings = self._rings_of(int(category), labels, neighbour_rings)
            wanted = max(1, math.ceil(self.negative_ratio * len(positives)))
            negatives = self._sample_negatives(by_category, rings, wanted, rng)
            if len(negatives) == 0:
                self.skipped_[int(category)] = 'no exemplar of another category to learn from'
                continue
            rows = np.concatenate([positives, negatives])
            target = np.concatenate([np.ones(len(positives), int), np.zeros(len(negatives), int)])
            classifier = LogisticRegression(C=self.C, class_weight=self.class_weight,
                                            max_iter=self.max_iter)
            classifier.fit(X[rows], target)
            self.classifiers_[int(category)] = classifier
            self.negatives_[int(category)] = negatives
        self.classes_ = np.array(sorted(self.classifiers_), dtype=int)
        return self

    @staticmethod
    def _rings_of(category, labels, neighbour_rings):
        others = [int(c) for c in labels if int(c) != category]
        if neighbour_rings is None or category not in neighbour_rings:
            return [others]
        rings = [[int(c) for c in ring if int(c) != category] for ring in
                 neighbour_rings[category]]
        listed = {c for ring in rings for c in ring}
        rest = [c for c in others if c not in listed]
        return rings + ([rest] if rest else [])

    @staticmethod
    def _sample_negatives(by_category, rings, wanted, rng):
        """
        Return sorted exemplar indices: whole near rings, then a uniform draw from the next.

        by_category: {category: its exemplar indices, ascending}. Each ring costs its own
        exemplars, so the rings past the one that completes the draw cost nothing.
        """
        chosen, count = [], 0
        empty = np.zeros(0, dtype=int)
        for ring in rings:
            parts = [by_category[c] for c in ring if c in by_category]
            pool = np.sort(np.concatenate(parts)) if parts else empty
            still = wanted - count
            if len(pool) <= still:
                chosen.append(pool)
            else:
                chosen.append(rng.choice(pool, size=still, replace=False))
            count += len(chosen[-1])
            if count >= wanted:
                break
        if not chosen:
            return empty
        return np.sort(np.concatenate(chosen)).astype(int)

    def _check_fitted(self):
        if not getattr(self, 'classifiers_', None):
            raise NotTrainedError('no category classifier is trained yet (each needs '
                                  f'{self.min_exemplars} exemplars and one of another category)')

    def predict_proba(self, X):
        """Return (n, len(classes_)) probabilities: column j is classifier classes_[j]'s."""
        self._check_fitted()
        X = as_vectors(X, self.n_features_in_, 'observation')
        return np.column_stack([self.classifiers_[c].predict_proba(X)[:, 1]
                                for c in self.classes_])

    def predict_with_confidence(self, X):
        """Return (categories, probabilities): the most confident classifier per row."""
        proba = self.predict_proba(X)
        best = np.argmax(proba, axis=1)     # the first maximum: the lower category id
        return self.classes_[best], proba[np.arange(len(best)), best]

    def predict(self, X):
        """Return the most confident category per row of X."""
        return self.predict_with_confidence(X)[0]

    def rank(self, x):
        """Return (category ids, probabilities) for one vector, most confident first."""
        proba = self.predict_proba(x)[0]
        order = np.lexsort((self.classes_, -proba))
        return self.classes_[order], proba[order]
