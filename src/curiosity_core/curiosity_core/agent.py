# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The IAC agent: one turn is propose (goal + prediction) -> the world -> learn.

    proposal = agent.propose()              # goal from the interest tree, LWLR prediction
    ...execute proposal.goal, perceive...   # the node's business (ROS actions and services)
    outcome = agent.observe(proposal, s)    # competence, then both models learn

As Explauto's Agent: the sensorimotor model learns (goal, s) and the interest model learns
(goal, competence(prediction, s)). The goal, not the executed command (turns drift by a few
degrees), is the motor point of both, as in Explauto and the paper. Observations are not clipped
to the sensory bounds (Explauto clips; embeddings have no natural bounds).

Determinism: every random draw comes from one numpy Generator seeded once; per turn the draws
are the sampler's, then the bootstrap prediction's (while LWLR has fewer than k points). The
models depend only on the sequence of learned (turn index, goal, prediction, observation), so
`rebuild` recreates the same tree with the same ids from a record of those.

A malformed observation (wrong length, NaN/Inf) raises InvalidObservation naming the field, and
neither model changes.
"""

from dataclasses import dataclass
import math
import time

from curiosity_core.competence import make_competence
from curiosity_core.config import AgentConfig
from curiosity_core.interest_tree import InterestTree
from curiosity_core.sampling import sample_goal
from curiosity_core.sensorimotor import LWLRModel
from curiosity_core.split_rules import NEEDS_VECTORS
import numpy as np


class InvalidObservation(ValueError):
    """A turn's data cannot be learned from; the message names the field."""

    def __init__(self, field, message):
        super().__init__(f'{field}: {message}')
        self.field = field


@dataclass
class Proposal:
    """What the agent wants to try this turn."""

    turn_index: int
    goal: np.ndarray              # motor command, float64, one value per axis
    was_random: bool              # epsilon-greedy drew a random leaf
    region_id: int                # the leaf the goal was sampled in
    category_id: int              # its category id
    prediction: np.ndarray        # float32 LWLR prediction; None until the dimension is known


@dataclass
class Outcome:
    """What the agent learned from a turn."""

    competence: float
    prediction: np.ndarray        # the prediction that was scored (drawn now if it was None)
    learning_progress: float      # of the sampled region, after the update
    region_count: int             # number of leaves (categories) after the update
    leaf_id: int                  # the leaf the point went to (differs after a split)


def check_vector(field, vector, length):
    """Return vector as a 1-d float array; raise InvalidObservation if it is malformed."""
    try:
        array = np.asarray(vector, np.float64)
        if array.ndim == 1 and array.size and array.size == (length or array.size) \
                and np.isfinite(array).all():
            return array                 # the common case, checked in one pass
    except (TypeError, ValueError):
        raise InvalidObservation(field, 'is not a vector of numbers') from None
    if array.ndim != 1 or array.size == 0:
        raise InvalidObservation(field, f'has shape {array.shape}; expected a non-empty vector')
    if length and array.size != length:
        raise InvalidObservation(field, f'has {array.size} values; expected {length}')
    bad = np.flatnonzero(~np.isfinite(array))
    if bad.size:
        raise InvalidObservation(field, f'[{bad[0]}] is {array[bad[0]]} '
                                 f'({bad.size} non-finite values)')
    return array


class CuriosityAgent:
    """Interest tree + LWLR, driven one turn at a time."""

    def __init__(self, config, seed):
        self.config = config
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.sensorimotor = LWLRModel(len(config.motor_low), k=config.k, sigma=config.sigma,
                                      sensory_bounds=config.sensory_bounds,
                                      sensory_dim=config.sensory_dim or None)
        needs_vectors = config.split_rule in NEEDS_VECTORS
        self.tree = InterestTree(config.motor_low, config.motor_high,
                                 max_points_per_region=config.max_points_per_region,
                                 max_depth=config.max_depth,
                                 progress_window=config.progress_window,
                                 split_rule=config.split_rule,
                                 vectors_of=self.sensorimotor.vectors if needs_vectors else None)
        self._competence = make_competence(config.competence, config.dist_min, config.dist_max,
                                           config.power)
        self.turns = 0                # turns proposed, failed ones included
        self.learned = 0              # turns learned from

    @property
    def sensory_dim(self):
        """Return the sensory dimension (None until known)."""
        return self.sensorimotor.sensory_dim

    def propose(self):
        """Sample the next goal and predict its sensory effect."""
        goal, leaf, was_random = sample_goal(self.tree, self.rng, self.config.sampling,
                                             self.config.epsilon)
        prediction = None
        if self.sensory_dim is not None:
            prediction = self.sensorimotor.predict(goal, self.rng)
        proposal = Proposal(self.turns, goal, was_random, leaf.id, leaf.category_id, prediction)
        self.turns += 1
        return proposal

    def observe(self, proposal, observed):
        """Learn from the observation of a proposal; return the Outcome."""
        observed = check_vector('observed_vector', observed, self.sensory_dim)
        prediction = proposal.prediction
        if prediction is None:
            # The dimension comes from this first observation: draw the bootstrap prediction
            # now (it does not depend on the observation's values, only on its length).
            self.sensorimotor.set_sensory_dim(observed.size)
            prediction = self.sensorimotor.predict(proposal.goal, self.rng)
        # Goal and prediction are the agent's own: only the observation needs checking.
        return self._update(proposal.turn_index, proposal.goal, prediction,
                            observed.astype(np.float32), proposal.region_id)

    def learn(self, turn_index, goal, prediction, observed, region_id=None):
        """Update both models with one recorded turn's (goal, prediction, observation)."""
        goal = check_vector('goal', goal, len(self.config.motor_low))
        for axis, (name, low, high) in enumerate(zip(self.config.axis_names,
                                                     self.config.motor_low,
                                                     self.config.motor_high)):
            if not low <= goal[axis] <= high:
                raise InvalidObservation(f'goal.{name}', f'{goal[axis]} is outside '
                                         f'[{low}, {high}]')
        observed = check_vector('observed_vector', observed, self.sensory_dim)
        prediction = check_vector('predicted_vector', prediction, observed.size)
        return self._update(turn_index, goal, prediction.astype(np.float32),
                            observed.astype(np.float32), region_id)

    def _update(self, turn_index, goal, prediction, observed, region_id):
        competence = self._competence(prediction, observed)
        if not math.isfinite(competence):
            raise InvalidObservation('competence', f'is {competence}')
        self.sensorimotor.update(goal, observed)
        leaf = self.tree.add(goal, competence, turn_index)
        self.learned += 1
        self.turns = max(self.turns, turn_index + 1)
        sampled = self.tree.nodes[region_id] if region_id is not None else leaf
        return Outcome(competence, prediction, float(sampled.progress), len(self.tree.leaves),
                       leaf.id)

    @classmethod
    def rebuild(cls, config, seed, records):
        """
        Return an agent rebuilt from records of learned turns.

        records: iterable of (turn_index, goal, prediction, observed), in the order they were
        learned. The rebuilt tree and LWLR data equal the live ones (the RNG state is not
        restored: failed turns and bootstrap draws consumed draws that records do not show).
        """
        agent = cls(config, seed)
        for turn_index, goal, prediction, observed in records:
            agent.learn(turn_index, goal, prediction, observed)
        return agent

    def regions(self):
        """Return the interest tree as Region.msg-shaped dicts."""
        return self.tree.regions()

    def tree_mark(self):
        """Return (node count, point count): where the next regions_since starts."""
        return len(self.tree.nodes), len(self.tree)

    def regions_since(self, mark):
        """Return the regions changed since tree_mark() gave mark (InterestTreeUpdate's)."""
        return self.tree.regions_since(*mark)


def warm_up():
    """
    Run a throw-away agent through splits, so every compiled kernel is loaded; return seconds.

    numba loads a kernel on its first call: ~0.2 s from its cache, a few seconds when it must
    compile (the first run after an install or a change). Call this before timing or before a
    run's first turn, so that turn is not the one that waits.
    """
    started = time.perf_counter()
    config = AgentConfig(competence='euclidean_exp', split_rule='best_interest',
                         max_points_per_region=4, progress_window=2, k=3, sensory_dim=2)
    agent = CuriosityAgent(config, 0)
    for _ in range(16):
        proposal = agent.propose()
        agent.observe(proposal, proposal.goal / 100.0)
    return time.perf_counter() - started
