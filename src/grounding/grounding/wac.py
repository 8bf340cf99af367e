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

Options past the paper (their defaults are the paper's protocol, bit for bit):

* ``scale_features``: standardise every feature (StandardScaler) before the classifiers. One
  scaler, fitted on all the rows :meth:`fit` is given, serves every classifier: the
  one-vs-rest scores are compared with each other at prediction, so they must read one
  representation; and ~40 rows a classifier would estimate 1280 standard deviations poorly.
  The scaler sees no label, and ``fit`` is only ever given the training split.
* ``select_C``: 'fixed' (``C``) or 'cv': per classifier, the C of ``C_grid`` with the best
  log-loss in a stratified ``cv_folds``-fold cross-validation over that classifier's own
  training rows (LogisticRegressionCV, refitted on them all). Log-loss, not accuracy, because
  the argmax compares probabilities across classifiers: each should be as calibrated as it can
  be. A classifier whose smaller class has fewer rows than 2 folds need keeps ``C``; the
  folds shrink to the smaller class's count when it is below ``cv_folds``. ``C_`` holds each
  classifier's C.
* ``negatives``: 'rings' (the paper's, above); 'all': ``n_neg`` drawn uniformly without
  replacement from every other category's exemplars (every classifier sees far categories
  too); 'mix': ``ceil(n_neg / 2)`` by the rings' order, the rest drawn uniformly from the
  other categories' exemplars not taken yet.
* ``confidence``: what :meth:`predict_with_confidence` and :meth:`rank` report.
  'max': the best one-vs-rest probability (the paper's). 'normalised': each probability
  divided by the row's sum over classifiers (low when several classifiers claim the vector).
  'calibrated': an estimate of the probability that the category is right: the normalised
  score mapped through a calibrator learnt from cross-validated predictions within the rows
  ``fit`` is given (``cv_folds`` stratified folds; per fold a WAC with the same options is
  trained on the other folds and predicts the fold; each prediction gives (normalised score of
  its argmax, whether the argmax was the true category)). ``calibration`` 'sigmoid' (default:
  Platt's logistic regression on the logit of the score; two parameters, sound with the ~250
  rows of a run) or 'isotonic' (non-parametric, it needs more rows and gives tied steps).
  The normalised score is the calibrator's input because it uses every classifier: a vector
  two categories both claim at 0.99 is less likely to be right than one only one claims.
  Every mapping is non-decreasing, so the ranking is the one-vs-rest probabilities' in
  every mode; :meth:`predict_proba` stays the raw one-vs-rest probabilities.

Their random choices (the folds) come from streams of their own derived from
``random_state``, so the negatives drawn are the same whatever the C and confidence options.
"""

import math
import warnings

import numpy as np
from sklearn.exceptions import ConvergenceWarning
from sklearn.isotonic import IsotonicRegression
from sklearn.linear_model import LogisticRegression, LogisticRegressionCV
from sklearn.model_selection import StratifiedKFold
from sklearn.preprocessing import StandardScaler
from threadpoolctl import threadpool_limits

NEGATIVES = ('rings', 'all', 'mix')
SELECT_C = ('fixed', 'cv')
CONFIDENCES = ('max', 'normalised', 'calibrated')
CALIBRATIONS = ('sigmoid', 'isotonic')
DEFAULT_C_GRID = (0.001, 0.01, 0.1, 1.0, 10.0, 100.0)
DEFAULT_CV_FOLDS = 5
# The options past the paper, by name: evaluations report them, the node declares them.
OPTION_NAMES = ('scale_features', 'select_C', 'C_grid', 'cv_folds', 'negatives', 'confidence',
                'calibration')
# Stream keys of the option-only random choices, apart from the negatives' stream.
_CV_STREAM, _CALIBRATION_STREAM = 1001, 1002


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


def check_choice(name, value, choices):
    """Return value when it is one of choices; else raise ValueError naming name and them."""
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(repr(c) for c in choices)}; "
                         f'got {value!r}')
    return value


def check_C_grid(grid):
    """Return the C grid as a tuple of floats; raise ValueError unless non-empty, finite, > 0."""
    try:
        values = tuple(float(c) for c in grid)
    except (TypeError, ValueError):
        raise ValueError(f'C_grid must be a list of numbers, got {grid!r}') from None
    if not values or not all(math.isfinite(c) and c > 0 for c in values):
        raise ValueError(f'C_grid must hold at least one finite C > 0, got {list(values)}')
    return values


def _substream(random_state, key):
    """Return a seed for an option's own random stream, derived from random_state."""
    if isinstance(random_state, np.random.SeedSequence):
        return np.random.SeedSequence(random_state.entropy,
                                      spawn_key=tuple(random_state.spawn_key) + (key,))
    if isinstance(random_state, np.random.Generator):
        return np.random.SeedSequence([int(random_state.integers(2**63)), key])
    if random_state is None:
        return None
    return np.random.SeedSequence(int(random_state), spawn_key=(key,))


class WordsAsClassifiers:
    """One logistic regression per category; predict = the most confident category."""

    def __init__(self, negative_ratio=1.0, min_exemplars=2, C=1.0, class_weight='balanced',
                 max_iter=1000, random_state=0, scale_features=False, select_C='fixed',
                 C_grid=DEFAULT_C_GRID, cv_folds=DEFAULT_CV_FOLDS, negatives='rings',
                 confidence='max', calibration='sigmoid'):
        """
        Hold the parameters only (scikit-learn style); :meth:`fit` does the work.

        class_weight 'balanced' keeps a category's probability comparable with the others'
        when it found fewer negatives than it wanted. The options past the paper are in the
        module's docstring.
        """
        self.negative_ratio = negative_ratio
        self.min_exemplars = min_exemplars
        self.C = C
        self.class_weight = class_weight
        self.max_iter = max_iter
        self.random_state = random_state
        self.scale_features = scale_features
        self.select_C = select_C
        self.C_grid = C_grid
        self.cv_folds = cv_folds
        self.negatives = negatives
        self.confidence = confidence
        self.calibration = calibration

    def options(self):
        """Return the options past the paper as a JSON-ready dict (with C and the ratio)."""
        return {'negative_ratio': float(self.negative_ratio),
                'min_exemplars': int(self.min_exemplars), 'C': float(self.C),
                'scale_features': bool(self.scale_features), 'select_C': self.select_C,
                'C_grid': list(check_C_grid(self.C_grid)), 'cv_folds': int(self.cv_folds),
                'negatives': self.negatives, 'confidence': self.confidence,
                'calibration': self.calibration}

    def _check_parameters(self):
        if not self.negative_ratio > 0:
            raise ValueError(f'negative_ratio must be > 0, got {self.negative_ratio}')
        if int(self.min_exemplars) < 1:
            raise ValueError(f'min_exemplars must be >= 1, got {self.min_exemplars}')
        if not self.C > 0:
            raise ValueError(f'C must be > 0, got {self.C}')
        if not isinstance(self.scale_features, (bool, np.bool_)):
            raise ValueError(f'scale_features must be true or false, got {self.scale_features!r}')
        check_choice('select_C', self.select_C, SELECT_C)
        check_choice('negatives', self.negatives, NEGATIVES)
        check_choice('confidence', self.confidence, CONFIDENCES)
        check_choice('calibration', self.calibration, CALIBRATIONS)
        check_C_grid(self.C_grid)
        if int(self.cv_folds) < 2:
            raise ValueError(f'cv_folds must be >= 2, got {self.cv_folds}')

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
        # Only the options draw from their streams: the paper's path draws as it always did.
        cv_rng = (np.random.default_rng(_substream(self.random_state, _CV_STREAM))
                  if self.select_C == 'cv' else None)
        self.n_features_in_ = X.shape[1]
        self.classifiers_ = {}
        self.negatives_ = {}
        self.skipped_ = {}
        self.C_ = {}
        self.scaler_ = StandardScaler().fit(X) if self.scale_features else None
        Z = X if self.scaler_ is None else self.scaler_.transform(X)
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
            negatives = self._draw_negatives(by_category, rings, wanted, rng)
            if len(negatives) == 0:
                self.skipped_[int(category)] = 'no exemplar of another category to learn from'
                continue
            rows = np.concatenate([positives, negatives])
            target = np.concatenate([np.ones(len(positives), int), np.zeros(len(negatives), int)])
            classifier, chosen_C = self._train(Z[rows], target, cv_rng)
            self.classifiers_[int(category)] = classifier
            self.negatives_[int(category)] = negatives
            self.C_[int(category)] = chosen_C
        self.classes_ = np.array(sorted(self.classifiers_), dtype=int)
        self.calibrator_ = None
        if self.confidence == 'calibrated' and self.classifiers_:
            with threadpool_limits(limits=1, user_api='blas'):
                self._fit_calibrator(X, y, neighbour_rings)
        return self

    def _train(self, Z, target, cv_rng):
        """Return (a fitted classifier, its C): C fixed, or chosen by CV over these rows."""
        smaller = int(np.bincount(target, minlength=2).min())
        folds = min(int(self.cv_folds), smaller)
        if self.select_C == 'cv' and folds >= 2:
            cv = StratifiedKFold(folds, shuffle=True, random_state=int(cv_rng.integers(2**31)))
            classifier = LogisticRegressionCV(
                Cs=list(check_C_grid(self.C_grid)), l1_ratios=(0.0,), cv=cv,
                scoring='neg_log_loss', class_weight=self.class_weight, max_iter=self.max_iter,
                use_legacy_attributes=False)
            # One BLAS thread: on ~40 rows threads only add contention (10x slower measured).
            with warnings.catch_warnings(), threadpool_limits(limits=1, user_api='blas'):
                # A strong C on separable rows may stop short of max_iter's optimum; its fold
                # score says how good it is, which is all the choice needs.
                warnings.simplefilter('ignore', ConvergenceWarning)
                classifier.fit(Z, target)
            return classifier, float(np.ravel(classifier.C_)[0])
        classifier = LogisticRegression(C=self.C, class_weight=self.class_weight,
                                        max_iter=self.max_iter)
        classifier.fit(Z, target)
        return classifier, float(self.C)

    def _draw_negatives(self, by_category, rings, wanted, rng):
        """Return sorted exemplar indices of the negatives, as the negatives option says."""
        if self.negatives == 'rings':
            return self._sample_negatives(by_category, rings, wanted, rng)
        others = [c for ring in rings for c in ring]
        if self.negatives == 'all':
            return self._sample_negatives(by_category, [others], wanted, rng)
        near = self._sample_negatives(by_category, rings, math.ceil(wanted / 2), rng)
        parts = [by_category[c] for c in others if c in by_category]
        pool = np.setdiff1d(np.concatenate(parts) if parts else np.zeros(0, int), near)
        far = rng.choice(pool, size=min(wanted - len(near), len(pool)), replace=False)
        return np.sort(np.concatenate([near, far])).astype(int)

    def _fit_calibrator(self, X, y, neighbour_rings):
        """Learn P(argmax right | normalised score) from cross-validated predictions of X."""
        scores, right = [], []
        folds = min(int(self.cv_folds), int(np.bincount(np.unique(y, return_inverse=True)[1])
                                            .max()))
        seed = _substream(self.random_state, _CALIBRATION_STREAM)
        if folds >= 2:
            fold_seeds = seed.spawn(folds) if seed is not None else [None] * folds
            splitter = StratifiedKFold(folds, shuffle=True,
                                       random_state=int(np.random.default_rng(seed)
                                                        .integers(2**31)))
            with warnings.catch_warnings():
                # A category with fewer exemplars than folds is simply absent from some folds.
                warnings.simplefilter('ignore', UserWarning)
                parts = list(splitter.split(X, y))
            for (train, held), fold_seed in zip(parts, fold_seeds):
                model = WordsAsClassifiers(**{**self._constructor_args(),
                                              'confidence': 'normalised',
                                              'random_state': fold_seed})
                model.fit(X[train], y[train], neighbour_rings)
                if not model.classifiers_:
                    continue
                # Only a held row whose category has a classifier in the fold can be right.
                held = held[np.isin(y[held], model.classes_)]
                if len(held):
                    predicted, score = model.predict_with_confidence(X[held])
                    scores.append(score)
                    right.append(predicted == y[held])
        self.calibration_scores_ = np.concatenate(scores) if scores else np.zeros(0)
        self.calibration_right_ = (np.concatenate(right).astype(int) if right else
                                   np.zeros(0, int))
        n, k = len(self.calibration_right_), int(self.calibration_right_.sum())
        if 0 < k < n:
            if self.calibration == 'isotonic':
                self.calibrator_ = IsotonicRegression(y_min=0.0, y_max=1.0,
                                                      out_of_bounds='clip')
                self.calibrator_.fit(self.calibration_scores_, self.calibration_right_)
            else:
                self.calibrator_ = LogisticRegression(C=1e6, max_iter=self.max_iter)
                self.calibrator_.fit(_logit(self.calibration_scores_), self.calibration_right_)
        else:
            # All right or all wrong (or no fold): one rate, Laplace-smoothed away from 0 and 1.
            self.calibrator_ = (k + 1) / (n + 2)

    def _constructor_args(self):
        return {name: getattr(self, name) for name in (
            'negative_ratio', 'min_exemplars', 'C', 'class_weight', 'max_iter', 'random_state',
            'scale_features', 'select_C', 'C_grid', 'cv_folds', 'negatives', 'confidence',
            'calibration')}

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
        if self.scaler_ is not None:
            X = self.scaler_.transform(X)
        return np.column_stack([self.classifiers_[c].predict_proba(X)[:, 1]
                                for c in self.classes_])

    def confidences(self, proba):
        """Map predict_proba's probabilities to the confidence option's (same shape)."""
        if self.confidence == 'max':
            return proba
        total = proba.sum(axis=1, keepdims=True)
        normalised = np.divide(proba, total, out=np.full_like(proba, 1.0 / proba.shape[1]),
                               where=total > 0)
        if self.confidence == 'normalised':
            return normalised
        if isinstance(self.calibrator_, float):
            return np.full_like(proba, self.calibrator_)
        flat = normalised.ravel()
        if self.calibration == 'isotonic':
            mapped = self.calibrator_.predict(flat)
        else:
            mapped = self.calibrator_.predict_proba(_logit(flat))[:, 1]
        return mapped.reshape(proba.shape)

    def predict_with_confidence(self, X):
        """Return (categories, confidences): the most probable classifier per row."""
        proba = self.predict_proba(X)
        best = np.argmax(proba, axis=1)     # the first maximum: the lower category id
        rows = np.arange(len(best))
        if self.confidence == 'max':
            return self.classes_[best], proba[rows, best]
        return self.classes_[best], self.confidences(proba)[rows, best]

    def predict(self, X):
        """Return the most confident category per row of X."""
        return self.predict_with_confidence(X)[0]

    def rank(self, x):
        """Return (category ids, confidences) for one vector, most probable first."""
        proba = self.predict_proba(x)
        order = np.lexsort((self.classes_, -proba[0]))
        return self.classes_[order], self.confidences(proba)[0][order]


def _logit(p):
    """Return the (n, 1) logit of probabilities p, clipped away from 0 and 1."""
    p = np.clip(np.asarray(p, dtype=float), 1e-9, 1 - 1e-9)
    return np.log(p / (1 - p)).reshape(-1, 1)
