# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The paper's WAC evaluation of the discovered categories, and the automatic metrics past it.

Protocol (the paper's): per category a random 80/20 split of its exemplars; WAC trains on the
80 % of every category and predicts the category of each held-out exemplar. The paper's table
has one row per category (actual, predicted); here that row is the category's first held-out
exemplar in the seeded draw, and every held-out exemplar is also scored.

Past the paper, with the simulator's ground truth (per exemplar the object in view, or 'none'):
each category is labelled by the majority of what its exemplars show (ties: the name that sorts
first); a prediction is *same-object* correct when the predicted category is the actual one or
shows the same object (the paper's "similar categories", which it judged by hand); a category's
*purity* is the share of its exemplars that show its majority object. Baselines: 1 / number of
evaluated categories, and empirical ones: the accuracies of the predictions shuffled among the
held-out exemplars, averaged over ``n_shuffles`` seeded shuffles.

A category whose training part has fewer than ``min_exemplars`` exemplars gets no classifier;
it is listed as skipped, its held-out exemplars are not scored, its training ones still serve as
negatives. Everything random flows from one seed (split, negatives, shuffles: three streams).

Past the paper's figures, over every scored held-out exemplar (a prediction is *right* when
its category is the actual one, exactly):

* 95 % Wilson intervals of exact and same-object accuracy (scipy's binomtest);
* ``expected_calibration_error``: 10 equal-width confidence bins ([0, 0.1), ..., [0.9, 1.0],
  the last closed), sum over bins of count / n * |accuracy - mean confidence|; ``reliability``
  lists the bins (low, high, count, mean_confidence, accuracy; the last two None when empty);
* ``ece_if_calibrated``: the ECE a perfectly calibrated confidence would show, on average,
  with these confidences and this many predictions (curiosity_common.calibration): the floor
  that the measured ECE is read against (about 0.1 for a run's ~60 held-out exemplars);
* ``auroc_right_vs_wrong``: how well confidence ranks right above wrong predictions
  (roc_auc_score; ties count one half; None when all are right or all wrong);
* ``accuracy_at_80_coverage``: the accuracy of the ceil(0.8 n) most confident predictions.
  Predictions tied at the cut-off confidence are taken pro rata: the tied group adds its mean
  accuracy times the places left, i.e. the expectation over every order among them, so the
  figure does not depend on the order the split drew them in (a constant confidence gives the
  overall accuracy);
* ``nothing_seen_to_object``: of the held-out exemplars whose own ground truth is 'none', the
  share predicted into a category whose majority object is an object, with the counts;
* ``confusion`` (category ids) and ``object_confusion`` (majority objects): actual vs
  predicted counts (sklearn's confusion_matrix; rows actual, columns predicted);
* ``options``: the WAC options the evaluation ran with.
"""

from collections import Counter
from dataclasses import asdict, dataclass, field
import math
import warnings

from curiosity_common.calibration import bin_index, CALIBRATION_BINS, ece_if_calibrated
from curiosity_common.ground_truth import NONE
import numpy as np
from scipy.stats import binomtest
from sklearn.metrics import confusion_matrix, roc_auc_score

from .wac import as_vectors, DEFAULT_C_GRID, DEFAULT_CV_FOLDS, WordsAsClassifiers

COVERAGE = 0.8


@dataclass
class Prediction:
    """One held-out exemplar: its turn, actual and predicted category, their objects."""

    turn_index: int
    actual: int
    predicted: int
    confidence: float
    actual_object: object = None        # str, or None without ground truth
    predicted_object: object = None
    exemplar_object: object = None      # what this exemplar's own frame shows, or None


@dataclass
class CategorySummary:
    """One category: its exemplars, the split, its majority object and purity, its hits."""

    category_id: int
    exemplars: int
    train: int
    test: int
    object: object = None               # noqa: A003 (a JSON key readers use, via asdict)
    purity: object = None               # float in [0, 1], or None without ground truth
    hits: int = 0
    trained: bool = False


@dataclass
class Evaluation:
    """What :func:`evaluate` measured; :mod:`grounding.report` renders it."""

    seed: int
    test_fraction: float
    categories: list = field(default_factory=list)      # CategorySummary, by category id
    predictions: list = field(default_factory=list)     # every held-out exemplar scored
    paper_table: list = field(default_factory=list)     # one Prediction per evaluated category
    skipped: dict = field(default_factory=dict)         # category id -> why it has no classifier
    exact_accuracy: object = None
    same_object_accuracy: object = None
    paper_exact_hits: int = 0
    paper_same_object_hits: object = None
    purity: object = None
    random_baseline: object = None
    shuffled_exact_accuracy: object = None
    shuffled_same_object_accuracy: object = None
    exemplars_without_ground_truth: int = 0
    missing_exemplars: int = 0           # tree points whose turn never arrived
    turn_index: object = None
    exact_accuracy_ci: object = None                    # [low, high], 95 % Wilson
    same_object_accuracy_ci: object = None
    expected_calibration_error: object = None
    ece_if_calibrated: object = None                    # the ECE's floor at these confidences
    reliability: list = field(default_factory=list)     # per bin: low, high, count, ...
    auroc_right_vs_wrong: object = None
    accuracy_at_80_coverage: object = None
    nothing_seen_to_object: object = None               # share, or None without such exemplars
    nothing_seen_to_object_count: object = None         # [to an object category, of]
    confusion: object = None                            # {labels, matrix}
    object_confusion: object = None
    options: dict = field(default_factory=dict)         # the WAC options used

    @property
    def evaluated_categories(self):
        """Return the ids of the categories that got a classifier."""
        return [c.category_id for c in self.categories if c.trained]

    def exemplar_counts(self):
        """Return (min, mean, max) exemplars per category, or None when there is none."""
        counts = [c.exemplars for c in self.categories]
        if not counts:
            return None
        return min(counts), float(np.mean(counts)), max(counts)

    def to_dict(self):
        """Return a JSON-ready dict of every field and the derived counts."""
        out = asdict(self)
        out['skipped'] = {str(k): v for k, v in self.skipped.items()}
        out['evaluated_categories'] = self.evaluated_categories
        counts = self.exemplar_counts()
        out['exemplars_per_category'] = (None if counts is None else
                                         dict(zip(('min', 'mean', 'max'), counts)))
        return out


def held_out_count(n, test_fraction):
    """Return how many of n exemplars are held out: round(f * n), at least 1 and n - 1."""
    if n < 2:
        return 0
    return min(n - 1, max(1, math.floor(test_fraction * n + 0.5)))


def split(y, test_fraction, rng):
    """Return (train, test) index arrays: per category a seeded draw of its held-out part."""
    train, test = [], []
    for category in np.unique(y):
        members = rng.permutation(np.flatnonzero(y == category))
        n_test = held_out_count(len(members), test_fraction)
        test.append(members[:n_test])
        train.append(members[n_test:])
    return (np.concatenate(train).astype(int) if train else np.zeros(0, int),
            np.concatenate(test).astype(int) if test else np.zeros(0, int))


def majority_objects(y, objects):
    """Return ({category: majority object}, {category: purity}) over exemplars with truth."""
    majority, purity = {}, {}
    for category in np.unique(y):
        seen = Counter(objects[i] for i in np.flatnonzero(y == category)
                       if objects[i] is not None)
        if not seen:
            continue
        name, count = min(seen.items(), key=lambda item: (-item[1], item[0]))
        majority[int(category)] = name
        purity[int(category)] = count / sum(seen.values())
    return majority, purity


def wilson_interval(k, n):
    """Return the 95 % Wilson interval [low, high] of k successes in n, or None when n is 0."""
    if n == 0:
        return None
    ci = binomtest(int(k), int(n)).proportion_ci(confidence_level=0.95, method='wilson')
    return [float(ci.low), float(ci.high)]


def reliability_bins(confidence, right, bins=CALIBRATION_BINS):
    """Return the equal-width bins of confidence in [0, 1] with their counts and accuracies."""
    confidence = np.asarray(confidence, dtype=float)
    right = np.asarray(right, dtype=float)
    index = bin_index(confidence, bins)
    rows = []
    for k in range(bins):
        member = index == k
        count = int(member.sum())
        rows.append({'low': k / bins, 'high': (k + 1) / bins, 'count': count,
                     'mean_confidence': float(confidence[member].mean()) if count else None,
                     'accuracy': float(right[member].mean()) if count else None})
    return rows


def expected_calibration_error(confidence, right, bins=CALIBRATION_BINS):
    """Return the ECE: sum over bins of count / n * |accuracy - mean confidence|; None if n 0."""
    n = len(confidence)
    if n == 0:
        return None
    return float(sum(b['count'] / n * abs(b['accuracy'] - b['mean_confidence'])
                     for b in reliability_bins(confidence, right, bins) if b['count']))


def auroc(confidence, right):
    """Return the AUROC of confidence for right vs wrong, None when only one kind occurs."""
    right = np.asarray(right, dtype=int)
    if len(right) == 0 or right.min() == right.max():
        return None
    return float(roc_auc_score(right, np.asarray(confidence, dtype=float)))


def accuracy_at_coverage(confidence, right, coverage=COVERAGE):
    """
    Return the accuracy of the ceil(coverage * n) most confident predictions (None if n 0).

    The predictions tied at the cut-off are taken pro rata (their mean accuracy for the
    places left): the expectation over every order among them.
    """
    confidence = np.asarray(confidence, dtype=float)
    right = np.asarray(right, dtype=float)
    n = len(confidence)
    if n == 0:
        return None
    m = math.ceil(coverage * n - 1e-9)      # 1e-9: 0.8 * 10 must be 8 places, not 9
    cut = np.sort(confidence)[::-1][m - 1]
    above = confidence > cut
    tied = confidence == cut
    hits = right[above].sum() + (m - above.sum()) * right[tied].mean()
    return float(hits / m)


def confusion(actual, predicted, labels):
    """Return {labels, matrix}: counts of actual (rows) vs predicted (columns) over labels."""
    with warnings.catch_warnings():
        # One label in both lists is no fault here: labels gives the matrix its shape.
        warnings.simplefilter('ignore', UserWarning)
        matrix = (confusion_matrix(actual, predicted, labels=labels) if len(actual) else
                  np.zeros((len(labels), len(labels)), int))
    return {'labels': list(labels), 'matrix': matrix.astype(int).tolist()}


def _same_object(actual, predicted, majority):
    if actual == predicted:
        return True
    a, p = majority.get(actual), majority.get(predicted)
    return a is not None and a == p


def evaluate(X, y, turn_indices=None, objects=None, neighbour_rings=None, test_fraction=0.2,
             seed=0, negative_ratio=1.0, min_exemplars=2, C=1.0, n_shuffles=100,
             scale_features=False, select_C='fixed', C_grid=DEFAULT_C_GRID,
             cv_folds=DEFAULT_CV_FOLDS, negatives='rings', confidence='max',
             calibration='sigmoid'):
    """
    Run the evaluation over exemplars X with categories y; return an :class:`Evaluation`.

    turn_indices: per exemplar, the turn it came from (for the table; default its row).
    objects: per exemplar, the object in view (str) or None where unknown; None = no truth.
    neighbour_rings: as :meth:`WordsAsClassifiers.fit`. The options from scale_features on
    are WordsAsClassifiers' (grounding.wac); WAC only ever fits on the training split, so its
    cross-validations (C, calibration) run inside it, never on a held-out exemplar.
    """
    if not 0 < test_fraction < 1:
        raise ValueError(f'test_fraction must be in (0, 1), got {test_fraction}')
    X = as_vectors(X)
    y = np.asarray(y, dtype=int).ravel()
    if len(y) != len(X):
        raise ValueError(f'{len(X)} exemplars but {len(y)} labels')
    turns = np.arange(len(y)) if turn_indices is None else np.asarray(turn_indices, int)
    truth = objects is not None
    objects = list(objects) if truth else [None] * len(y)
    if len(objects) != len(y) or len(turns) != len(y):
        raise ValueError('turn_indices and objects must have one entry per exemplar')

    split_seq, wac_seq, shuffle_seq = np.random.SeedSequence(seed).spawn(3)
    train, test = split(y, test_fraction, np.random.default_rng(split_seq))
    result = Evaluation(seed=seed, test_fraction=test_fraction)
    result.exemplars_without_ground_truth = sum(o is None for o in objects) if truth else 0
    majority, purity = majority_objects(y, objects)

    model = WordsAsClassifiers(negative_ratio=negative_ratio, min_exemplars=min_exemplars,
                               C=C, random_state=wac_seq, scale_features=scale_features,
                               select_C=select_C, C_grid=C_grid, cv_folds=cv_folds,
                               negatives=negatives, confidence=confidence,
                               calibration=calibration)
    model._check_parameters()       # a bad option is refused even when nothing trains
    result.options = model.options()
    trained = set()
    if len(train):
        model.fit(X[train], y[train], neighbour_rings)
        trained = {int(c) for c in getattr(model, 'classes_', [])}
        result.skipped = dict(model.skipped_)
    for category in np.unique(y):
        if int(category) not in trained and int(category) not in result.skipped:
            result.skipped[int(category)] = 'no exemplar to train on'
    scored = np.array([i for i in test if int(y[i]) in trained], dtype=int)
    if len(scored):
        predicted, confidence = model.predict_with_confidence(X[scored])
    else:
        predicted, confidence = np.zeros(0, int), np.zeros(0)
    for i, p, conf in zip(scored, predicted, confidence):
        result.predictions.append(Prediction(
            int(turns[i]), int(y[i]), int(p), float(conf),
            majority.get(int(y[i])), majority.get(int(p)), objects[i]))

    first = {}
    for row in result.predictions:      # test is in split order: the first is a random draw
        first.setdefault(row.actual, row)
    result.paper_table = [first[c] for c in sorted(first)]
    for category in np.unique(y):
        c = int(category)
        result.categories.append(CategorySummary(
            c, int(np.sum(y == c)), int(np.sum(y[train] == c)), int(np.sum(y[test] == c)),
            majority.get(c), purity.get(c),
            sum(r.actual == r.predicted for r in result.predictions if r.actual == c),
            c in trained))

    result.paper_exact_hits = sum(r.actual == r.predicted for r in result.paper_table)
    if trained:
        result.random_baseline = 1.0 / len(trained)
    if result.predictions:
        actual = np.array([r.actual for r in result.predictions])
        guess = np.array([r.predicted for r in result.predictions])
        result.exact_accuracy = float(np.mean(actual == guess))
        rng = np.random.default_rng(shuffle_seq)
        shuffles = [rng.permutation(guess) for _ in range(n_shuffles)]
        result.shuffled_exact_accuracy = float(np.mean([np.mean(actual == s) for s in shuffles]))
        if truth:
            def same(a, p):
                return float(np.mean([_same_object(int(i), int(j), majority)
                                      for i, j in zip(a, p)]))
            result.same_object_accuracy = same(actual, guess)
            result.shuffled_same_object_accuracy = float(np.mean(
                [same(actual, s) for s in shuffles]))
            result.paper_same_object_hits = sum(
                _same_object(r.actual, r.predicted, majority) for r in result.paper_table)
    _confidence_metrics(result, trained, truth)
    if truth and purity:
        known = {c: sum(1 for i in np.flatnonzero(y == c) if objects[i] is not None)
                 for c in purity}
        result.purity = float(sum(purity[c] * known[c] for c in purity) / sum(known.values()))
    return result


def _confidence_metrics(result, trained, truth):
    """Fill the intervals, calibration, coverage, nothing-seen and confusion figures."""
    rows = result.predictions
    n = len(rows)
    right = np.array([r.actual == r.predicted for r in rows], dtype=int)
    confidence = np.array([r.confidence for r in rows], dtype=float)
    result.exact_accuracy_ci = wilson_interval(right.sum(), n)
    if truth and n:
        same = sum(r.actual == r.predicted or (r.actual_object is not None and
                                               r.actual_object == r.predicted_object)
                   for r in rows)
        result.same_object_accuracy_ci = wilson_interval(same, n)
    result.expected_calibration_error = expected_calibration_error(confidence, right)
    result.reliability = reliability_bins(confidence, right)
    result.ece_if_calibrated = ece_if_calibrated(confidence)
    result.auroc_right_vs_wrong = auroc(confidence, right)
    result.accuracy_at_80_coverage = accuracy_at_coverage(confidence, right)
    labels = sorted(trained)
    result.confusion = confusion([r.actual for r in rows], [r.predicted for r in rows], labels)
    if not truth:
        return
    nothing = [r for r in rows if r.exemplar_object == NONE]
    to_object = sum(r.predicted_object not in (None, NONE) for r in nothing)
    result.nothing_seen_to_object_count = [to_object, len(nothing)]
    result.nothing_seen_to_object = to_object / len(nothing) if nothing else None
    known = [r for r in rows if r.actual_object is not None and r.predicted_object is not None]
    names = sorted({r.actual_object for r in known} | {r.predicted_object for r in known})
    result.object_confusion = confusion([r.actual_object for r in known],
                                        [r.predicted_object for r in known], names)
