# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
One action/perception turn of the IAC loop, with the world injected: no ROS here.

    loop = TurnLoop(agent, seed, execute=..., perceive=..., retries=1, place=..., pose=...)
    record = loop.turn()          # a TurnRecord, failed or not; None when stopped mid-turn

`execute(goal, turn_index)` moves the robot and returns its motion result (anything with
`frame`, `frame_index` and `final_pose`; the node passes the ExecuteMotion result through). It
raises NotAccepted when the bridge did not accept the goal in time, Rejected when it rejected it,
NoResult when the result did not come in time (after cancelling the goal), or TurnFailed for an
error (with the motion's result, when one came). A rejected goal is tried again too (after
placing the robot, which waits while the bridge is busy). `perceive(frame)` returns the
observation (anything with `sensory_vector`, `object_present`, `encoder_name`), raises NoAnswer
on a time-out or TurnFailed on an error. A time-out is tried again `retries` times; then the
turn is marked failed with the status of what ran out and the loop goes on. A malformed
observation is STATUS_INVALID_OBSERVATION and never reaches the models.

The loop keeps the robot's pose between turns (`pose`: where the run's robot stands, as the last
motion result said). Before a motion is tried again, `place(pose)` puts the robot back there:
the first try may have moved it, or the bridge may have restarted meanwhile, and the turn must
start where it would have. place returns True (placed), None (this robot cannot be placed: the
goal goes anyway) or False (not now: no bridge to place it, or a busy one), and then the goal is
not sent: that try counts as a goal not accepted, and the next try places again. Each record's
`final_pose` is the pose after its motion (the pose it started from when no result came).
"""

from dataclasses import dataclass
import time

from curiosity_common.status import (STATUS_INVALID_OBSERVATION, STATUS_MOTION_FAILED,
                                     STATUS_MOTION_TIMEOUT, STATUS_OK,
                                     STATUS_PERCEPTION_TIMEOUT)
from curiosity_core.agent import InvalidObservation


class TurnFailed(Exception):
    """A turn could not be completed; carries the Turn status and a message."""

    def __init__(self, status, message, motion=None, unaccepted=False):
        super().__init__(message)
        self.status, self.motion = status, motion     # motion: the failed motion's result
        self.unaccepted = unaccepted                  # no try's goal was accepted


class NotAccepted(Exception):
    """The motion goal was not accepted within the time allowed for an answer."""


class Rejected(NotAccepted):
    """The bridge rejected the goal: busy with another (a try it still runs), or refused it."""


class NoResult(Exception):
    """The motion's result did not come within the action's time-out."""


class NoAnswer(Exception):
    """Perception did not answer within its time-out."""


@dataclass
class TurnRecord:
    """Everything a Turn message carries, in plain values, plus the world's raw answers."""

    index: int
    seed: int
    goal: tuple
    goal_was_random: bool
    region_id: int
    category_id: int
    status: int = STATUS_OK
    status_message: str = ''
    predicted_vector: list = None      # None until the sensory dimension is known
    observed_vector: list = None
    object_present: bool = False
    encoder_name: str = ''
    competence: float = 0.0
    learning_progress: float = 0.0
    region_count: int = 0
    motion_time_s: float = 0.0
    perception_time_s: float = 0.0
    model_time_s: float = 0.0
    final_pose: object = None          # the robot's pose after the turn (see the module)
    motion: object = None              # execute()'s result, when the motion succeeded
    observation: object = None         # perceive()'s result, when perception answered


class TurnLoop:
    """Runs turns of an agent against injected execute and perceive callables."""

    def __init__(self, agent, seed, execute, perceive, retries=1, action_timeout_s=60.0,
                 service_timeout_s=10.0, stopping=lambda: False, clock=time.monotonic,
                 place=None, pose=None):
        self.agent, self.seed = agent, seed
        self._execute, self._perceive, self._place = execute, perceive, place
        self.pose = pose
        self.retries = retries
        self.action_timeout_s, self.service_timeout_s = action_timeout_s, service_timeout_s
        self.stopping, self.clock = stopping, clock
        self.failed = 0
        # Turns in a row that failed with no goal accepted: a bridge that is discovered but
        # never answers (a broken link) shows as a streak; one slow turn does not.
        self.unaccepted_in_a_row = 0

    def turn(self):
        """Run one turn; return its TurnRecord, or None when the loop was stopped inside it."""
        started = self.clock()
        proposal = self.agent.propose()
        propose_time = self.clock() - started
        record = TurnRecord(index=proposal.turn_index, seed=self.seed,
                            goal=(float(proposal.goal[0]), float(proposal.goal[1])),
                            goal_was_random=proposal.was_random, region_id=proposal.region_id,
                            category_id=proposal.category_id)
        if proposal.prediction is not None:
            record.predicted_vector = proposal.prediction.tolist()
        started = self.clock()
        record.final_pose = self.pose
        unaccepted = False
        try:
            record.motion = self.execute(proposal.goal, record.index)
            record.final_pose = record.motion.final_pose
            record.motion_time_s = self.clock() - started
            started = self.clock()
            observation = record.observation = self.perceive(record.motion.frame)
            record.perception_time_s = self.clock() - started
            started = self.clock()
            record.object_present = observation.object_present
            record.encoder_name = observation.encoder_name
            record.observed_vector = list(observation.sensory_vector)
            try:
                outcome = self.agent.observe(proposal, observation.sensory_vector)
            except InvalidObservation as error:
                raise TurnFailed(STATUS_INVALID_OBSERVATION, str(error)) from None
            record.predicted_vector = outcome.prediction.tolist()
            record.competence = outcome.competence
            record.learning_progress = outcome.learning_progress
            record.model_time_s = propose_time + self.clock() - started
        except TurnFailed as failure:
            if self.stopping():
                return None
            self.failed += 1
            unaccepted = failure.unaccepted
            record.status, record.status_message = failure.status, str(failure)
            if failure.motion is not None:
                record.final_pose = failure.motion.final_pose
        record.region_count = len(self.agent.tree.leaves)
        self.pose = record.final_pose
        self.unaccepted_in_a_row = self.unaccepted_in_a_row + 1 if unaccepted else 0
        return record

    def execute(self, goal, turn_index=None):
        """Run the motion of goal, again after a time-out; TurnFailed when every try fails."""
        tries, unaccepted, rejected = self.retries + 1, 0, 0
        for attempt in range(tries):
            if attempt and self._place is not None and self.pose is not None:
                if self._place(self.pose) is False:
                    unaccepted += 1     # a goal now would start from the wrong pose
                    continue
            try:
                return self._execute(goal, turn_index)
            except Rejected:
                # Tried again: a bridge still busy with this turn's first try (timed out on
                # a slow machine) rejects, and every turn after it would fail at once.
                rejected += 1
            except NotAccepted:
                unaccepted += 1
            except NoResult:
                pass
        if rejected == tries:
            raise TurnFailed(STATUS_MOTION_FAILED, f'the bridge rejected the goal ({tries} '
                             "tries; the bridge's log says why)")
        unaccepted += rejected
        # Say which wait ran out: the goal's acceptance (service time-out) or its result.
        if unaccepted == tries:
            raise TurnFailed(STATUS_MOTION_TIMEOUT, 'the bridge did not accept the goal within '
                             f'{self.service_timeout_s:g} s ({tries} tries)', unaccepted=True)
        if unaccepted:
            reason = (f'no motion result within {self.action_timeout_s:g} s ({unaccepted} '
                      f'goals not accepted within {self.service_timeout_s:g} s)')
        else:
            reason = f'no motion result within {self.action_timeout_s:g} s'
        raise TurnFailed(STATUS_MOTION_TIMEOUT, f'{reason} ({tries} tries)')

    def perceive(self, frame):
        """Ask perception for frame's observation, again after a time-out."""
        for _ in range(self.retries + 1):
            try:
                return self._perceive(frame)
            except NoAnswer:
                pass
        raise TurnFailed(STATUS_PERCEPTION_TIMEOUT,
                         f'no observation within {self.service_timeout_s:g} s '
                         f'({self.retries + 1} tries)')
