# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""WAC's options past the paper: scaling, C by cross-validation, negatives, confidence."""

from grounding.category_tree import CategoryTree
from grounding.evaluation import evaluate
from grounding.synthetic import synthetic_run
from grounding.wac import DEFAULT_C_GRID, WordsAsClassifiers
import numpy as np
import pytest
from sklearn.isotonic import IsotonicRegression
from sklearn.linear_model import LogisticRegression, LogisticRegressionCV
from sklearn.preprocessing import StandardScaler


@pytest.fixture(scope='module')
def run():
    return synthetic_run(n_categories=8, per_category=20, dim=12, separation=4.0, seed=1)


@pytest.fixture(scope='module')
def rings(run):
    return CategoryTree(run['regions']).all_neighbour_rings()


def test_the_defaults_are_the_papers_protocol(run, rings):
    paper = WordsAsClassifiers(random_state=3).fit(run['X'], run['y'], rings)
    explicit = WordsAsClassifiers(random_state=3, scale_features=False, select_C='fixed',
                                  negatives='rings', confidence='max').fit(
        run['X'], run['y'], rings)
    for c in paper.classes_:
        assert np.array_equal(paper.negatives_[c], explicit.negatives_[c])
    assert np.array_equal(paper.predict_proba(run['X']), explicit.predict_proba(run['X']))
    assert paper.scaler_ is None and set(paper.C_.values()) == {1.0}
    _, confidence = paper.predict_with_confidence(run['X'])
    assert np.array_equal(confidence, paper.predict_proba(run['X']).max(axis=1))


def test_all_draws_uniformly_from_every_other_category(run, rings):
    model = WordsAsClassifiers(negatives='all', random_state=0).fit(run['X'], run['y'], rings)
    far = 0
    for c in model.classes_:
        drawn = run['y'][model.negatives_[c]]
        assert len(drawn) == 20 and c not in drawn
        assert len(set(model.negatives_[c].tolist())) == 20
        far += np.sum(~np.isin(drawn, rings[c][0]))
    # The sibling ring holds 20 of the 140 others: a uniform draw takes ~6/7 from further.
    assert far / (20 * len(model.classes_)) > 0.7


def test_mix_takes_half_by_the_rings_and_half_from_the_rest(run, rings):
    model = WordsAsClassifiers(negatives='mix', negative_ratio=1.0, random_state=0).fit(
        run['X'], run['y'], rings)
    for c in model.classes_:
        negatives = model.negatives_[c]
        drawn = run['y'][negatives]
        assert len(negatives) == 20 and len(set(negatives.tolist())) == 20
        assert c not in drawn
        # ceil(20 / 2) = 10 from the sibling ring, 10 uniformly from the 130 others left.
        assert 10 <= np.sum(np.isin(drawn, rings[c][0])) < 20
        assert np.any(~np.isin(drawn, rings[c][0]))


@pytest.mark.parametrize('negatives', ['all', 'mix'])
def test_negative_draws_are_seeded(run, rings, negatives):
    fits = [WordsAsClassifiers(negatives=negatives, random_state=s).fit(
        run['X'], run['y'], rings) for s in (5, 5, 6)]
    assert all(np.array_equal(fits[0].negatives_[c], fits[1].negatives_[c])
               for c in fits[0].classes_)
    assert any(not np.array_equal(fits[0].negatives_[c], fits[2].negatives_[c])
               for c in fits[0].classes_)


def test_the_c_and_confidence_options_keep_the_negatives(run, rings):
    # The folds have streams of their own: the same negatives whatever C or confidence does.
    plain = WordsAsClassifiers(negatives='mix', random_state=2).fit(run['X'], run['y'], rings)
    tuned = WordsAsClassifiers(negatives='mix', random_state=2, select_C='cv', C_grid=(0.1, 1),
                               confidence='calibrated', cv_folds=3).fit(
        run['X'], run['y'], rings)
    assert all(np.array_equal(plain.negatives_[c], tuned.negatives_[c]) for c in plain.classes_)


def test_scaling_makes_the_classifiers_blind_to_a_features_unit(run, rings):
    X = run['X'].copy()
    X[:, 0] *= 1000.0           # one feature in other units, as raw embeddings' scales differ
    scaled = WordsAsClassifiers(scale_features=True, random_state=0).fit(X, run['y'], rings)
    assert np.allclose(scaled.scaler_.mean_, X.mean(axis=0))
    reference = WordsAsClassifiers(scale_features=True, random_state=0).fit(
        run['X'], run['y'], rings)
    assert np.allclose(scaled.predict_proba(X), reference.predict_proba(run['X']), atol=1e-6)
    raw = WordsAsClassifiers(random_state=0).fit(X, run['y'], rings)
    assert not np.allclose(raw.predict_proba(X), reference.predict_proba(run['X']), atol=1e-3)


def test_cv_chooses_c_from_the_grid_and_strong_regularisation_for_noise():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(60, 40))
    y = np.repeat([0, 1, 2], 20)        # labels that mean nothing: a weak C fits best
    model = WordsAsClassifiers(select_C='cv', negative_ratio=2.0, random_state=0).fit(X, y)
    assert set(model.C_.values()) <= set(DEFAULT_C_GRID)
    assert max(model.C_.values()) <= 0.1
    assert all(isinstance(model.classifiers_[c], LogisticRegressionCV) for c in model.classes_)


def test_cv_handles_classes_smaller_than_the_folds():
    rng = np.random.default_rng(1)
    X = np.vstack([rng.normal(0, 1, (3, 4)), rng.normal(5, 1, (1, 4)), rng.normal(-5, 1, (12, 4))])
    y = [0] * 3 + [1] + [2] * 12
    model = WordsAsClassifiers(select_C='cv', min_exemplars=1, C=0.5, random_state=0).fit(X, y)
    assert list(model.classes_) == [0, 1, 2]
    assert model.C_[1] == 0.5                          # one positive: no fold to score, C kept
    assert isinstance(model.classifiers_[0], LogisticRegressionCV)     # 3 rows: 3 folds
    assert model.classifiers_[0].cv.get_n_splits() == 3


def test_normalised_confidence_shares_one_across_the_classifiers(run, rings):
    model = WordsAsClassifiers(confidence='normalised', random_state=0).fit(
        run['X'], run['y'], rings)
    proba = model.predict_proba(run['X'])
    assert np.allclose(model.confidences(proba).sum(axis=1), 1.0)
    predicted, confidence = model.predict_with_confidence(run['X'])
    assert np.array_equal(predicted, model.classes_[proba.argmax(axis=1)])
    assert np.allclose(confidence, proba.max(axis=1) / proba.sum(axis=1))
    ids, values = model.rank(run['X'][0])
    assert ids[0] == predicted[0] and list(values) == sorted(values, reverse=True)


@pytest.mark.parametrize('calibration', ['sigmoid', 'isotonic'])
def test_calibrated_confidence_matches_how_often_the_argmax_is_right(calibration):
    # Overlapping categories: WAC is often wrong, yet its one-vs-rest probability is high.
    run = synthetic_run(n_categories=6, per_category=30, dim=20, separation=0.5, seed=7)
    rings = CategoryTree(run['regions']).all_neighbour_rings()
    figures = {}
    for confidence in ('max', 'calibrated'):
        result = evaluate(run['X'], run['y'], run['turns'], run['objects'], rings, seed=0,
                          negatives='all', confidence=confidence, calibration=calibration)
        figures[confidence] = result
    assert (figures['calibrated'].exact_accuracy == figures['max'].exact_accuracy)
    assert (figures['calibrated'].expected_calibration_error
            < figures['max'].expected_calibration_error - 0.2)
    assert figures['calibrated'].expected_calibration_error < 0.15


def test_the_calibrator_learns_from_cross_validated_predictions_of_every_training_row(run, rings):
    model = WordsAsClassifiers(confidence='calibrated', cv_folds=4, random_state=0).fit(
        run['X'], run['y'], rings)
    assert len(model.calibration_scores_) == len(run['y'])     # each row predicted once
    assert isinstance(model.calibrator_, LogisticRegression) or isinstance(
        model.calibrator_, float)
    _, confidence = model.predict_with_confidence(run['X'])
    assert np.all((confidence >= 0) & (confidence <= 1))
    iso = WordsAsClassifiers(confidence='calibrated', calibration='isotonic',
                             random_state=0).fit(run['X'], run['y'], rings)
    assert isinstance(iso.calibrator_, (IsotonicRegression, float))


def test_all_right_calibration_gives_one_smoothed_rate():
    X = np.vstack([np.zeros((10, 2)), np.full((10, 2), 50.0)])
    y = [0] * 10 + [1] * 10
    model = WordsAsClassifiers(confidence='calibrated', random_state=0).fit(X, y)
    assert model.calibrator_ == pytest.approx(21 / 22)         # (20 + 1) / (20 + 2)
    assert model.predict_with_confidence(X)[1] == pytest.approx(np.full(20, 21 / 22))


@pytest.mark.parametrize('options,reason', [
    ({'negatives': 'near'}, "negatives must be one of 'rings', 'all', 'mix'; got 'near'"),
    ({'select_C': 'grid'}, "select_C must be one of 'fixed', 'cv'"),
    ({'confidence': 'softmax'}, "confidence must be one of 'max', 'normalised'"),
    ({'calibration': 'beta'}, "calibration must be one of 'sigmoid', 'isotonic'"),
    ({'C_grid': []}, 'C_grid must hold at least one finite C > 0'),
    ({'C_grid': [1.0, -2.0]}, r'C_grid must hold at least one finite C > 0, got \[1.0, -2.0\]'),
    ({'C_grid': 'abc'}, 'C_grid must be a list of numbers'),
    ({'cv_folds': 1}, 'cv_folds must be >= 2'),
    ({'scale_features': 'yes'}, 'scale_features must be true or false'),
])
def test_bad_options_are_refused_naming_them(options, reason):
    with pytest.raises(ValueError, match=reason):
        WordsAsClassifiers(**options).fit(np.eye(4), [0, 0, 1, 1])


@pytest.mark.parametrize('scale', [False, True])
def test_no_held_out_row_ever_reaches_an_estimators_fit(monkeypatch, scale):
    run = synthetic_run(n_categories=6, per_category=15, dim=6, separation=1.0, seed=9)
    rings = CategoryTree(run['regions']).all_neighbour_rings()
    options = {'seed': 4, 'negatives': 'mix', 'select_C': 'cv', 'C_grid': (0.1, 1.0),
               'cv_folds': 3, 'confidence': 'calibrated', 'scale_features': scale}
    held = sorted(p.turn_index for p in evaluate(run['X'], run['y'], run['turns'], None,
                                                 rings, **options).predictions)
    rows = [int(np.flatnonzero(run['turns'] == t)[0]) for t in held]
    assert len(rows) == 18                                     # 3 of each category's 15
    # The split depends on the labels and the seed only: mark the held-out rows with an
    # outlying first feature, which no scaling fitted on training rows brings back in range.
    X = run['X'].copy()
    X[:, 0] = np.clip(X[:, 0], -10, 10)
    X[rows, 0] = 1e6 + np.arange(len(rows))
    seen = []

    def spy(cls):
        fit = cls.fit

        def recording(self, data, *args, **kwargs):
            seen.append((cls.__name__, np.asarray(data, dtype=float)))
            return fit(self, data, *args, **kwargs)
        monkeypatch.setattr(cls, 'fit', recording)
    for cls in (LogisticRegression, LogisticRegressionCV, StandardScaler, IsotonicRegression):
        spy(cls)
    result = evaluate(X, run['y'], run['turns'], None, rings, **options)
    assert sorted(p.turn_index for p in result.predictions) == held
    names = {name for name, _ in seen}
    assert {'LogisticRegressionCV', 'LogisticRegression'} <= names
    assert ('StandardScaler' in names) == scale
    for name, data in seen:
        if name in ('LogisticRegression', 'LogisticRegressionCV', 'StandardScaler') and (
                data.ndim == 2 and data.shape[1] == X.shape[1]):
            assert np.abs(data[:, 0]).max() < 1e3, f'a held-out row reached {name}.fit'
    # The calibrator's input: one cross-validated score per training row (90 - 18), no more.
    assert [len(d) for n, d in seen if n == 'LogisticRegression' and d.shape[1] == 1] == [72]
