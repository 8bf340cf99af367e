# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Resume a run from its recorded turns: the agent's state, its random generator included.

The RNG state is re-derived, not stored: a fresh agent with the run's seed proposes every
recorded turn again, in index order, and learns the OK ones from their recorded observation,
exactly as the live loop did (propose draws the sampler's numbers and, once the sensory
dimension is known, the bootstrap prediction's; observe draws the first bootstrap prediction;
failed turns only proposed). So after turn K the generator, the interest tree and the LWLR data
are those of an uninterrupted run after turn K, and the next turns are the ones it would have
made. Each re-proposed goal and re-computed competence is checked against the record, so a bag
made with another seed or other parameters is refused (ResumeError) instead of silently
continuing from a different state. The cost is one propose+learn per recorded turn (about as
fast as a replay); storing the generator's state instead would not survive a crash of the
recorder, whose last metadata may be turns old.
"""

from curiosity_common.status import STATUS_OK
from curiosity_core.agent import CuriosityAgent, InvalidObservation
import numpy as np


class ResumeError(ValueError):
    """The recorded turns cannot be continued from; the message says which turn and why."""


def _goal(turn):
    return np.array([turn.goal.rotation_deg, turn.goal.distance_mm], dtype=np.float64)


def rederive(config, seed, turns, where='the record'):
    """
    Return the agent of a run after its recorded turns (deserialized Turn messages).

    turns: every turn from index 0 on, in any order, failed ones included.
    """
    agent = CuriosityAgent(config, seed)
    for turn in sorted(turns, key=lambda t: int(t.index)):
        index = int(turn.index)
        if index != agent.turns:
            raise ResumeError(f'{where}: turn {agent.turns} is missing (the next recorded turn '
                              f'is {index}); a run can only be resumed from an unbroken record')
        if int(turn.seed) != seed:
            raise ResumeError(f'{where}: turn {index} was made with seed {turn.seed}, not '
                              f'{seed}')
        proposal = agent.propose()
        recorded = _goal(turn)
        if not np.allclose(proposal.goal, recorded, rtol=0.0, atol=1e-9):
            raise ResumeError(
                f'{where}: turn {index} goal {recorded.tolist()} was recorded, these '
                f'parameters and seed {seed} give {proposal.goal.tolist()} (another preset '
                'or parameters?)')
        if int(turn.status) != STATUS_OK:
            continue
        try:
            outcome = agent.observe(proposal, np.asarray(turn.observed_vector, np.float32))
        except InvalidObservation as error:
            raise ResumeError(f'{where}: turn {index} is marked OK but {error}') from None
        if abs(outcome.competence - float(turn.competence)) > 1e-9:
            raise ResumeError(f'{where}: turn {index} competence {turn.competence} was '
                              f'recorded, {outcome.competence} re-computed')
    return agent
