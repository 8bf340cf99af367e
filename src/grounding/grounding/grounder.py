# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The grounder's state: exemplars per category, the trained WAC, the words; no ROS here.

The `wac` node feeds it turns (the exemplar of a turn is its observed vector), interest-tree
snapshots (which turns belong to which category now: Region.point_turn_indices) and simulator
ground truth (what each frame shows), and asks it to classify, label and evaluate.

The classifiers are retrained lazily: on the next classify, label-by-observation or evaluate
after the training data changed (a category split, or new exemplars arrived). Every request is
checked before anything changes: a refused request leaves the state as it was.
"""

from collections import OrderedDict
from dataclasses import dataclass

from curiosity_common.ground_truth import object_in_view
import numpy as np

from .category_tree import CategoryTree
from .evaluation import evaluate
from .lexicon import Lexicon, validate_word
from .wac import as_vectors, NotTrainedError, WordsAsClassifiers

# Ground truth comes per camera frame (~15 Hz while streaming); keep the latest frames only.
MAX_GROUND_TRUTH_FRAMES = 200_000


@dataclass
class GroundingParameters:
    """The WAC and evaluation parameters (the node's ROS parameters)."""

    negative_ratio: float = 1.0
    min_exemplars: int = 2
    test_fraction: float = 0.2
    seed: int = 0
    C: float = 1.0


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
        self.vector_length = None
        self._vectors = {}                  # turn index -> observed vector (float64)
        self._frames = {}                   # turn index -> frame index
        self._truth = OrderedDict()         # frame index -> object in view
        self._model = None
        self._model_key = None
        self.retrain_count = 0

    # -- inputs -------------------------------------------------------------------------------

    def add_turn(self, turn_index, vector, frame_index=None):
        """
        Keep a turn's observed vector as an exemplar; raise ValueError when it is malformed.

        All exemplars must have one length (one embedder per run): the first fixes it.
        """
        vector = as_vectors(vector, self.vector_length, f'turn {turn_index}')[0]
        if self.vector_length is None:
            self.vector_length = len(vector)
        self._vectors[int(turn_index)] = vector
        if frame_index is not None:
            self._frames[int(turn_index)] = int(frame_index)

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
        self.tree = CategoryTree(regions, turn_index)
        return self.tree.category_ids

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
        if self.tree is not None:
            for category in self.tree.category_ids:
                for turn in self.tree.turns_of(category):
                    if turn in self._vectors:
                        rows.append(self._vectors[turn])
                        labels.append(category)
                        turns.append(turn)
        objects = None
        if self._truth:
            objects = [self._truth.get(self._frames.get(t, -1)) for t in turns]
        X = np.array(rows) if rows else np.zeros((0, self.vector_length or 0))
        return X, np.array(labels, dtype=int), np.array(turns, dtype=int), objects

    def missing_exemplars(self):
        """Return how many turns of the tree's categories have no exemplar here."""
        if self.tree is None:
            return 0
        return sum(t not in self._vectors for c in self.tree.category_ids
                   for t in self.tree.turns_of(c))

    def _training_key(self, y, turns):
        p = self.parameters
        return (tuple(y.tolist()), tuple(turns.tolist()),
                p.negative_ratio, p.min_exemplars, p.C, p.seed)

    def model(self):
        """Return the WAC trained on every exemplar, retraining when the data changed."""
        X, y, turns, _ = self.dataset()
        key = self._training_key(y, turns)
        if key != self._model_key:
            p = self.parameters
            model = WordsAsClassifiers(negative_ratio=p.negative_ratio,
                                       min_exemplars=p.min_exemplars, C=p.C, random_state=p.seed)
            if len(y):
                model.fit(X, y, self.tree.all_neighbour_rings())
            self._model, self._model_key = model, key
            self.retrain_count += 1
        return self._model

    # -- requests -----------------------------------------------------------------------------

    def _check_vector(self, vector):
        return as_vectors(vector, self.vector_length, 'observation')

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
                          negative_ratio=p.negative_ratio, min_exemplars=p.min_exemplars, C=p.C)
        result.turn_index = self.tree.turn_index
        result.missing_exemplars = self.missing_exemplars()
        return result
