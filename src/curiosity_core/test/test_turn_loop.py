# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The turn loop with the world injected: retries, time-outs, failures, turn assembly."""

from types import SimpleNamespace

from curiosity_common.status import (STATUS_INVALID_OBSERVATION, STATUS_MOTION_FAILED,
                                     STATUS_MOTION_TIMEOUT, STATUS_OK,
                                     STATUS_PERCEPTION_FAILED, STATUS_PERCEPTION_TIMEOUT)
from curiosity_core.agent import CuriosityAgent
from curiosity_core.presets import preset_config
from curiosity_core.turn_loop import (NoAnswer, NoResult, NotAccepted, Rejected, TurnFailed,
                                      TurnLoop)
import numpy as np
import pytest

DIM = 4
CONFIG = preset_config('experiment2', sensory_dim=DIM)


class World:
    """A robot and perception that answer from scripts: a value, or an exception to raise."""

    def __init__(self, motions=(), observations=()):
        self.motions, self.observations = list(motions), list(observations)
        self.goals, self.frames, self.indices, self.placed = [], [], [], []
        self.placing = []           # what place() answers, in turn (then True)

    def execute(self, goal, turn_index):
        self.goals.append(tuple(goal))
        self.indices.append(turn_index)
        answer = self.motions.pop(0) if self.motions else 'ok'
        if isinstance(answer, Exception):
            raise answer
        index = len(self.goals)
        return SimpleNamespace(frame=f'frame {index}', frame_index=index,
                               executed=tuple(goal), capture_pose=(0.0, 0.0, goal[0]),
                               final_pose=('after', turn_index))

    def place(self, pose):
        self.placed.append((len(self.goals), pose))
        return self.placing.pop(0) if self.placing else True

    def perceive(self, frame):
        self.frames.append(frame)
        answer = self.observations.pop(0) if self.observations else 'ok'
        if isinstance(answer, Exception):
            raise answer
        vector = answer if not isinstance(answer, str) else np.full(DIM, 0.5, np.float32)
        return SimpleNamespace(sensory_vector=vector, object_present=True,
                               encoder_name='fake')


def _loop(world, retries=1, seed=3):
    return TurnLoop(CuriosityAgent(CONFIG, seed), seed, world.execute, world.perceive,
                    retries=retries, action_timeout_s=4.0, service_timeout_s=1.5)


def test_a_turn_assembles_what_the_agent_chose_and_learned():
    world = World()
    loop = _loop(world)
    record = loop.turn()
    assert record.status == STATUS_OK and record.status_message == ''
    assert (record.index, record.seed) == (0, 3)
    assert world.goals == [record.goal] and world.frames == ['frame 1']
    assert record.motion.frame_index == 1 and record.observation.encoder_name == 'fake'
    assert record.observed_vector == [0.5] * DIM and len(record.predicted_vector) == DIM
    assert 0.0 < record.competence <= 1.0 and record.region_count == 1
    assert record.motion_time_s >= 0 and record.perception_time_s >= 0
    assert loop.agent.learned == 1 and loop.failed == 0


def test_the_loop_learns_as_the_agent_alone_does():
    world, agent = World(), CuriosityAgent(CONFIG, 5)
    loop = _loop(World(), seed=5)
    for _ in range(40):
        record = loop.turn()
        proposal = agent.propose()
        outcome = agent.observe(proposal, world.perceive('f').sensory_vector)
        assert record.goal == tuple(float(v) for v in proposal.goal)
        assert record.competence == outcome.competence
    assert loop.agent.regions() == agent.regions()


def test_a_goal_not_accepted_is_sent_again_then_the_turn_times_out():
    world = World(motions=[NotAccepted(), NotAccepted()])
    loop = _loop(world, retries=1)
    record = loop.turn()
    assert len(world.goals) == 2 and world.frames == []
    assert record.status == STATUS_MOTION_TIMEOUT
    assert record.status_message == ('the bridge did not accept the goal within 1.5 s '
                                     '(2 tries)')
    assert record.motion is None and loop.failed == 1 and loop.agent.learned == 0
    assert loop.turn().status == STATUS_OK                   # the loop goes on


def test_turns_in_a_row_with_no_goal_accepted_are_counted_and_any_other_turn_resets():
    # The node says so after a few: a bridge discovered but never reached is a broken link.
    world = World(motions=[NotAccepted()] * 4 + ['ok', NoResult(), NoResult(),
                                                 NotAccepted(), NoResult()])
    loop = _loop(world, retries=1)
    streaks = [(loop.turn(), loop.unaccepted_in_a_row)[1] for _ in range(5)]
    # Two unaccepted turns, an ok one; a turn with no result; one not accepted then no result.
    assert streaks == [1, 2, 0, 0, 0]


def test_the_time_out_message_says_which_wait_ran_out():
    record = _loop(World(motions=[NoResult(), NoResult()])).turn()
    assert record.status_message == 'no motion result within 4 s (2 tries)'
    record = _loop(World(motions=[NotAccepted(), NoResult()])).turn()
    assert record.status_message == ('no motion result within 4 s (1 goals not accepted '
                                     'within 1.5 s) (2 tries)')


def test_a_retry_that_succeeds_gives_a_normal_turn():
    world = World(motions=[NoResult()])
    record = _loop(world).turn()
    assert record.status == STATUS_OK and len(world.goals) == 2


def test_failures_carry_their_status_and_are_not_learned():
    rejected = _loop(World(motions=[TurnFailed(STATUS_MOTION_FAILED, 'rejected')])).turn()
    assert (rejected.status, rejected.status_message) == (STATUS_MOTION_FAILED, 'rejected')
    silent = _loop(World(observations=[NoAnswer(), NoAnswer()])).turn()
    assert silent.status == STATUS_PERCEPTION_TIMEOUT
    assert silent.status_message == 'no observation within 1.5 s (2 tries)'
    assert silent.motion is not None and silent.observation is None
    failed = _loop(World(observations=[TurnFailed(STATUS_PERCEPTION_FAILED, 'bad')])).turn()
    assert failed.status == STATUS_PERCEPTION_FAILED


def test_a_malformed_observation_is_recorded_but_never_learned():
    loop = _loop(World(observations=[np.float32([0.1, np.nan, 0.2, 0.3])]))
    record = loop.turn()
    assert record.status == STATUS_INVALID_OBSERVATION
    assert 'observed_vector' in record.status_message and np.isnan(record.observed_vector[1])
    assert loop.agent.learned == 0 and loop.failed == 1


def test_a_turn_stopped_mid_way_gives_no_record():
    world = World(motions=[NotAccepted(), NotAccepted()])
    loop = TurnLoop(CuriosityAgent(CONFIG, 0), 0, world.execute, world.perceive, retries=1,
                    stopping=lambda: True)
    assert loop.turn() is None and loop.failed == 0


@pytest.mark.parametrize('retries', [0, 2])
def test_retries_count_the_tries(retries):
    world = World(motions=[NoResult()] * (retries + 1))
    record = _loop(world, retries=retries).turn()
    assert len(world.goals) == retries + 1 and f'({retries + 1} tries)' in record.status_message


def test_the_pose_goes_from_turn_to_turn_and_a_retry_starts_where_the_turn_did():
    world = World(motions=['ok', NoResult(), 'ok',
                           TurnFailed(STATUS_MOTION_FAILED, 'aborted',
                                      motion=SimpleNamespace(final_pose='aborted there')),
                           NotAccepted(), NotAccepted()])
    loop = TurnLoop(CuriosityAgent(CONFIG, 2), 2, world.execute, world.perceive, retries=1,
                    place=world.place, pose='centre')
    records = [loop.turn() for _ in range(4)]
    assert world.indices == [0, 1, 1, 2, 3, 3]
    # Placed before each second try, at the pose the turn started from.
    assert world.placed == [(2, ('after', 0)), (5, 'aborted there')]
    assert [r.final_pose for r in records] == [('after', 0), ('after', 1), 'aborted there',
                                               'aborted there']
    assert records[3].status == STATUS_MOTION_TIMEOUT and loop.pose == 'aborted there'


def test_without_a_place_callable_a_retry_only_sends_again():
    world = World(motions=[NoResult()])
    loop = TurnLoop(CuriosityAgent(CONFIG, 2), 2, world.execute, world.perceive, pose='centre')
    assert loop.turn().status == STATUS_OK and world.placed == [] and len(world.goals) == 2


def test_no_goal_goes_to_a_robot_that_could_not_be_placed():
    # The bridge is gone after the first try: placing fails, so no goal is sent until it works.
    world = World(motions=[NoResult()])
    world.placing = [False, False, True]
    loop = TurnLoop(CuriosityAgent(CONFIG, 2), 2, world.execute, world.perceive, retries=3,
                    place=world.place, pose='centre')
    record = loop.turn()
    assert record.status == STATUS_OK and len(world.goals) == 2
    assert world.placed == [(1, 'centre')] * 3
    # A robot that cannot be placed at all (None) gets the goal anyway.
    world = World(motions=[NoResult()])
    world.placing = [None]
    loop = TurnLoop(CuriosityAgent(CONFIG, 2), 2, world.execute, world.perceive,
                    place=world.place, pose='centre')
    assert loop.turn().status == STATUS_OK and len(world.goals) == 2
    # Never placed: the turn times out as goals not accepted.
    world = World(motions=[NoResult()])
    world.placing = [False] * 3
    loop = TurnLoop(CuriosityAgent(CONFIG, 2), 2, world.execute, world.perceive, retries=1,
                    place=world.place, pose='centre')
    record = loop.turn()
    assert record.status == STATUS_MOTION_TIMEOUT and len(world.goals) == 1
    assert '1 goals not accepted' in record.status_message


def test_a_rejected_goal_is_tried_again_after_placing_and_fails_the_turn_if_always_rejected():
    world = World(motions=[Rejected(), 'ok'])
    loop = TurnLoop(CuriosityAgent(CONFIG, 2), 2, world.execute, world.perceive,
                    place=world.place, pose='centre')
    assert loop.turn().status == STATUS_OK and world.placed == [(1, 'centre')]
    record = _loop(World(motions=[Rejected(), Rejected()])).turn()
    assert record.status == STATUS_MOTION_FAILED
    assert record.status_message == ("the bridge rejected the goal (2 tries; the bridge's log "
                                     'says why)')
