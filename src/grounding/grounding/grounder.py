# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The grounder's state: exemplars per category, the trained WAC, the words; no ROS here.

The `wac` node feeds it turns (the exemplar of a turn is its observed vector), interest-tree
snapshots (which turns belong to which category now: Region.point_turn_indices) and simulator
ground truth (what each frame shows), and asks it to classify, label and evaluate.

The classifiers are retrained lazily: on the next classify, label-by-observation or evaluate
after the training data changed (a category split, or new exemplars arrived). Every request is
checked before anything changes: a refused request leaves the state as it was.

**Vector length.** All exemplars of a run have one length (one embedder), but a stray turn must
not decide it. Until AGREEING_TURNS (3) accepted turns agree on a length, every well-formed turn
is kept and the length is provisional: the most common one so far (a tie goes to the length seen
first); only exemplars of that length are used. When a length reaches AGREEING_TURNS turns it
is fixed for the run: the kept turns of other lengths are dropped (add_turn reports them), and
any later turn of another length is refused with a ValueError naming both lengths.

**Turn indices.** A turn index is an exemplar's identity. A turn that arrives again with the
same vector and frame (a re-delivery) is ignored quietly; with anything else it is refused
(ValueError naming the index): the first one is kept.
"""

from collections import Counter, OrderedDict
from dataclasses import dataclass

from curiosity_common.ground_truth import object_in_view
import numpy as np

from .category_tree import CategoryTree
from .evaluation import evaluate
from .lexicon import Lexicon, validate_word
from .wac import (as_vectors, DEFAULT_C_GRID, DEFAULT_CV_FOLDS, NotTrainedError,
                  WordsAsClassifiers)

# Ground truth comes per camera frame (~15 Hz while streaming); keep the latest frames only.
MAX_GROUND_TRUTH_FRAMES = 200_000
# Accepted turns of one vector length that fix the run's length (see the module's docstring).
AGREEING_TURNS = 3


@dataclass
class GroundingParameters:
    """The WAC and evaluation parameters (the node's ROS parameters); see grounding.wac."""

    negative_ratio: float = 1.0
    min_exemplars: int = 2
    test_fraction: float = 0.2
    seed: int = 0
    C: float = 1.0
    scale_features: bool = False
    select_C: str = 'fixed'
    C_grid: tuple = DEFAULT_C_GRID
    cv_folds: int = DEFAULT_CV_FOLDS
    negatives: str = 'rings'
    confidence: str = 'max'
    calibration: str = 'sigmoid'

    def wac_options(self):
        """Return the options past the paper, as WordsAsClassifiers and evaluate take them."""
        return {'scale_features': bool(self.scale_features), 'select_C': self.select_C,
                'C_grid': tuple(float(c) for c in self.C_grid),
                'cv_folds': int(self.cv_folds), 'negatives': self.negatives,
                'confidence': self.confidence, 'calibration': self.calibration}


@dataclass
class Answer:
    """A classification: the most confident category, its word, and the whole ranking."""

    category_id: int
    word: str
    confidence: float
    ranked_category_ids: list
    ranked_confidences: list


class Grounder:
    """Exemplars, categories, the WAC model and the lexicon of one run."""

    def __init__(self, parameters=None, lexicon=None):
        """Start empty, with parameters (GroundingParameters) and a lexicon (or an empty one)."""
        self.parameters = parameters or GroundingParameters()
        self.lexicon = lexicon if lexicon is not None else Lexicon()
        self.tree = None
        self.bounds = {}                    # category id -> (lower, upper) motor bounds
        self.vector_length = None           # the run's length, once fixed
        self.turns_dropped = 0              # kept turns of another length dropped at fixing
        self.redeliveries = 0               # identical turns ignored
        self._vectors = {}                  # turn index -> observed vector (float64)
        self._lengths = Counter()           # length -> turns, while it is provisional
        self._frames = {}                   # turn index -> frame index
        self._truth = OrderedDict()         # frame index -> object in view
        self._model = None
        self._model_key = None
        self.retrain_count = 0

    # -- inputs -------------------------------------------------------------------------------

    def add_turn(self, turn_index, vector, frame_index=None):
        """
        Keep a turn's observed vector as an exemplar; return the warnings it gave ([] mostly).

        Raises ValueError (keeping everything as it was) for a malformed vector, a vector of
        another length than the run's fixed one, or a turn index already held with another
        vector or frame. An identical re-delivery is ignored. The turn that fixes the length
        returns a warning naming the turns of other lengths it dropped.
        """
        what = f'turn {turn_index}'
        vector = as_vectors(vector, None, what)[0]
        turn = int(turn_index)
        frame = None if frame_index is None else int(frame_index)
        if turn in self._vectors:
            kept = self._vectors[turn]
            if kept.tobytes() == vector.tobytes() and self._frames.get(turn) == frame:
                self.redeliveries += 1
                return []
            differs = 'frame' if kept.tobytes() == vector.tobytes() else 'vector'
            raise ValueError(f'{what} arrived twice with a different {differs}; the first one '
                             'is kept')
        if self.vector_length is not None and len(vector) != self.vector_length:
            raise ValueError(f"{what}: vectors of {len(vector)} values; the run's vectors "
                             f'have {self.vector_length} (fixed by the first {AGREEING_TURNS} '
                             'turns of one length)')
        self._vectors[turn] = vector
        if frame is not None:
            self._frames[turn] = frame
        if self.vector_length is not None:
            return []
        self._lengths[len(vector)] += 1
        if self._lengths[len(vector)] < AGREEING_TURNS:
            return []
        return self._fix_length(len(vector))

    def _fix_length(self, length):
        self.vector_length = length
        self._lengths.clear()
        stray = sorted(t for t, v in self._vectors.items() if len(v) != length)
        if not stray:
            return []
        lengths = sorted({len(self._vectors[t]) for t in stray})
        for t in stray:
            del self._vectors[t]
            self._frames.pop(t, None)
        self.turns_dropped += len(stray)
        shown = ', '.join(str(t) for t in stray[:10]) + (', ...' if len(stray) > 10 else '')
        return [f'vector length fixed at {length} by {AGREEING_TURNS} turns of that length; '
                f'dropped {len(stray)} earlier turn(s) of length {lengths}: turns {shown}']

    def current_vector_length(self):
        """Return the run's vector length: fixed, else provisional (None before any turn)."""
        if self.vector_length is not None:
            return self.vector_length
        if not self._lengths:
            return None
        # Counter keeps the order lengths were first seen in; max keeps the first of a tie.
        return max(self._lengths, key=self._lengths.__getitem__)

    def _exemplar(self, turn, length):
        vector = self._vectors.get(turn)
        return vector if vector is not None and len(vector) == length else None

    def add_ground_truth(self, frame_index, object_names, image_area_fractions):
        """Keep what a frame shows (its dominant object); raise ValueError when malformed."""
        self._truth[int(frame_index)] = object_in_view(object_names, image_area_fractions)
        self._truth.move_to_end(int(frame_index))
        while len(self._truth) > MAX_GROUND_TRUTH_FRAMES:
            self._truth.popitem(last=False)

    def set_tree(self, regions, turn_index=0):
        """
        Take a new interest-tree snapshot; return its categories.

        Raises CategoryTreeError (keeping the previous tree) when it is not a tree.
        """
        tree = CategoryTree(regions, turn_index)
        self.tree, self.bounds = tree, _leaf_bounds(regions)
        return tree.category_ids

    def truth_of_turn(self, turn_index):
        """Return the object in view at a turn's frame (None: no ground truth for it)."""
        return self._truth.get(self._frames.get(int(turn_index), -1))

    @property
    def categories(self):
        """Return the current category ids (leaves), [] before the first snapshot."""
        return [] if self.tree is None else self.tree.category_ids

    # -- data ---------------------------------------------------------------------------------

    def dataset(self):
        """
        Return (X, y, turn indices, objects) of the exemplars the current tree assigns.

        objects is None when no ground truth arrived at all; an exemplar whose frame has none
        gets None. Turns of the tree whose Turn never arrived are left out (missing_exemplars).
        """
        rows, labels, turns = [], [], []
        length = self.current_vector_length()
        if self.tree is not None:
            for category in self.tree.category_ids:
                for turn in self.tree.turns_of(category):
                    vector = self._exemplar(turn, length)
                    if vector is not None:
                        rows.append(vector)
                        labels.append(category)
                        turns.append(turn)
        objects = None
        if self._truth:
            objects = [self._truth.get(self._frames.get(t, -1)) for t in turns]
        X = np.array(rows) if rows else np.zeros((0, length or 0))
        return X, np.array(labels, dtype=int), np.array(turns, dtype=int), objects

    def missing_exemplars(self):
        """Return how many turns of the tree's categories have no exemplar here."""
        if self.tree is None:
            return 0
        length = self.current_vector_length()
        return sum(self._exemplar(t, length) is None for c in self.tree.category_ids
                   for t in self.tree.turns_of(c))

    def _training_key(self, y, turns):
        p = self.parameters
        return (tuple(y.tolist()), tuple(turns.tolist()),
                p.negative_ratio, p.min_exemplars, p.C, p.seed,
                tuple(sorted(p.wac_options().items())))

    def model(self):
        """Return the WAC trained on every exemplar, retraining when the data changed."""
        X, y, turns, _ = self.dataset()
        key = self._training_key(y, turns)
        if key != self._model_key:
            p = self.parameters
            model = WordsAsClassifiers(negative_ratio=p.negative_ratio,
                                       min_exemplars=p.min_exemplars, C=p.C, random_state=p.seed,
                                       **p.wac_options())
            if len(y):
                model.fit(X, y, self.tree.all_neighbour_rings())
            self._model, self._model_key = model, key
            self.retrain_count += 1
        return self._model

    # -- requests -----------------------------------------------------------------------------

    def _check_vector(self, vector):
        return as_vectors(vector, self.current_vector_length(), 'observation')

    def classify(self, vector):
        """Return the Answer for one vector; raise ValueError / NotTrainedError when refused."""
        x = self._check_vector(vector)
        model = self.model()
        if not getattr(model, 'classifiers_', None):
            raise NotTrainedError(
                f'no category classifier is trained yet: categories {self.categories}, '
                f'{len(self._vectors)} exemplars; each category needs '
                f'{self.parameters.min_exemplars} exemplars and another category to contrast')
        ids, probs = model.rank(x)
        best = int(ids[0])
        return Answer(best, self.lexicon.word_for(best, self.tree.ancestors(best)),
                      float(probs[0]), [int(c) for c in ids], [float(p) for p in probs])

    def label(self, word, category_id=-1, vector=None):
        """
        Attach word to category_id, or (category_id -1) to the category vector is classified in.

        Returns (category id, cleaned word); raises LexiconError / ValueError / NotTrainedError
        with nothing changed.
        """
        validate_word(word)
        if category_id == -1:
            if vector is None or len(vector) == 0:
                raise ValueError('category_id is -1 and the observation has no sensory_vector')
            category_id = self.classify(vector).category_id
        return int(category_id), self.lexicon.attach(word, int(category_id), self.categories)

    def evaluate(self):
        """Run the paper's evaluation on the current exemplars; raise ValueError with none."""
        X, y, turns, objects = self.dataset()
        if not len(y):
            raise ValueError(f'no exemplars to evaluate: categories {self.categories}, '
                             f'{len(self._vectors)} turns received, '
                             f'{self.missing_exemplars()} tree points without their turn')
        p = self.parameters
        result = evaluate(X, y, turns, objects, self.tree.all_neighbour_rings(),
                          test_fraction=p.test_fraction, seed=p.seed,
                          negative_ratio=p.negative_ratio, min_exemplars=p.min_exemplars, C=p.C,
                          **p.wac_options())
        result.turn_index = self.tree.turn_index
        result.missing_exemplars = self.missing_exemplars()
        return result


def _leaf_bounds(regions):
    """Return {category id: (lower bounds, upper bounds)} of the leaves that carry bounds."""
    out = {}
    for region in regions:
        get = region.get if isinstance(region, dict) else \
            (lambda name, default=None, r=region: getattr(r, name, default))
        lower, upper = get('lower_bounds', None), get('upper_bounds', None)
        if get('is_leaf', False) and lower is not None and upper is not None:
            out[int(get('category_id'))] = (tuple(float(v) for v in lower),
                                            tuple(float(v) for v in upper))
    return out
