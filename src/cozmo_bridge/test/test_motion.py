# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""One motion on the simulator: phases, drift, return, bounds, cancel, time-out, recentring."""

import dataclasses
import threading
from types import SimpleNamespace

from cozmo_bridge import motion
from cozmo_bridge.backend import BackendError
from cozmo_bridge.sim.backend import SimBackend
from cozmo_bridge.sim.layout import load_layout
import numpy as np
import pytest

PAPER = load_layout()


def _run(backend, rotation, distance, **kw):
    phases = []
    outcome = motion.execute_motion(
        backend, rotation, distance,
        feedback=lambda *args: phases.append(args), **kw)
    return outcome, phases


def test_turn_drive_capture_return():
    backend = SimBackend(PAPER, seed=1)
    outcome, phases = _run(backend, 55.0, 60.0)
    assert outcome.error_code == motion.ERROR_NONE and outcome.error_msg == ''
    assert abs(outcome.rotated_deg - 55.0) <= 2.0 and abs(outcome.driven_mm - 60.0) <= 1.0
    assert outcome.capture.rgb.shape == (240, 320, 3)
    assert outcome.capture.pose == outcome.capture_pose
    assert 'toy_cat' in [item.name for item in outcome.capture.in_view]
    assert abs(outcome.capture_pose.heading_deg - outcome.rotated_deg) < 1e-9
    # Back at the centre within the drive noise; heading off by the two turns' drift.
    final = outcome.final_pose
    assert abs(final.x_mm) < 2.5 and abs(final.y_mm) < 2.5 and abs(final.heading_deg) <= 4.0
    assert [p[0] for p in phases] == [motion.PHASE_TURNING, motion.PHASE_TURNING,
                                      motion.PHASE_DRIVING, motion.PHASE_DRIVING,
                                      motion.PHASE_CAPTURING, motion.PHASE_CAPTURING,
                                      motion.PHASE_RETURNING, motion.PHASE_RETURNING]


def test_without_return_the_robot_stays():
    backend = SimBackend(PAPER, seed=1)
    outcome, _ = _run(backend, -90.0, 40.0, return_to_centre=False)
    assert outcome.final_pose == outcome.capture_pose
    assert abs(outcome.final_pose.heading_deg + 90) <= 2.0


def test_drift_stays_within_2_deg_per_turn_and_accumulates_until_a_recentre():
    backend = SimBackend(PAPER, seed=4)
    headings = []
    for _ in range(40):
        outcome, _ = _run(backend, 30.0, 0.0)
        assert abs(outcome.rotated_deg - 30.0) <= 2.0
        headings.append(outcome.final_pose.heading_deg)
    steps = np.diff([0.0] + headings)
    assert np.all(np.abs(steps) <= 4.0)             # two turns per motion, each within 2 deg
    assert np.max(np.abs(headings)) > 4.0            # a random walk: it wanders off
    before, after = backend.recentre(use_cube=True)
    assert before.heading_deg == headings[-1] and after.heading_deg == 0.0


def test_same_seed_same_motions_same_frames():
    frames = []
    for _ in range(2):
        backend = SimBackend(PAPER, seed=9)
        run = []
        for rotation, distance in ((55, 30), (-120, -50), (180, 80), (20, 0)):
            outcome, _ = _run(backend, rotation, distance)
            run.append((outcome.capture.rgb, outcome.final_pose, outcome.capture.in_view))
            backend.stream_frame()      # live frames in between change nothing captured
        frames.append(run)
    for (a_rgb, a_pose, a_view), (b_rgb, b_pose, b_view) in zip(*frames):
        assert np.array_equal(a_rgb, b_rgb) and a_pose == b_pose and a_view == b_view


@pytest.mark.parametrize('rotation,distance,reason', [
    (180.5, 0.0, 'rotation_deg 180.5 deg is outside [-180, 180] deg'),
    (0.0, 81.0, 'distance_mm 81 mm is outside [-80, 80] mm'),
    (float('inf'), 0.0, 'rotation_deg is inf, not a finite number'),
    # The value shown is the value refused, not one rounded onto the bound.
    (180.0001, 0.0, 'rotation_deg 180.0001 deg is outside [-180, 180] deg'),
    (-180.00000000000003, 0.0,
     'rotation_deg -180.00000000000003 deg is outside [-180, 180] deg'),
    (0.0, 80.0000001, 'distance_mm 80.0000001 mm is outside [-80, 80] mm'),
    (1e300, 0.0, 'rotation_deg 1e+300 deg is outside [-180, 180] deg'),
])
def test_out_of_bounds_goal_does_not_move(rotation, distance, reason):
    backend = SimBackend(PAPER, seed=1)
    outcome, phases = _run(backend, rotation, distance)
    assert outcome.error_code == motion.ERROR_OUT_OF_BOUNDS and outcome.error_msg == reason
    assert phases == [] and outcome.final_pose == backend.pose() and outcome.capture is None


def test_drive_that_would_leave_the_arena_is_refused_after_the_turn():
    small = dataclasses.replace(PAPER, arena=dataclasses.replace(PAPER.arena,
                                                                 size_mm=(200.0, 200.0)))
    backend = SimBackend(small, seed=1)
    outcome, _ = _run(backend, 0.0, 80.0)
    assert outcome.error_code == motion.ERROR_OUT_OF_BOUNDS
    assert 'would leave the arena' in outcome.error_msg
    assert abs(backend.pose().x_mm) < 1e-9          # it never drove


def test_refused_value_shown_against_bounds_that_are_not_whole():
    bounds = motion.MotorBounds(rotation_deg=(-90.25, 179.9999))
    assert bounds.check(180.0, 0.0) == 'rotation_deg 180 deg is outside [-90.25, 179.9999] deg'


def test_bounds_are_inclusive():
    assert motion.MotorBounds().check(-180.0, 80.0) is None
    assert motion.MotorBounds().check(180.0, -80.0) is None


def test_cancel_mid_turn_stops_and_undoes():
    backend = SimBackend(PAPER, seed=2, time_scale=1.0)
    timer = threading.Timer(0.3, lambda: cancel.set())
    cancel = threading.Event()
    timer.start()
    outcome, phases = _run(backend, 180.0, 50.0, cancelled=cancel.is_set)
    timer.join()
    assert outcome.error_code == motion.ERROR_CANCELED
    assert outcome.elapsed_s < 1.5                  # a 180 deg turn at 90 deg/s takes 2 s
    assert 10 < outcome.rotated_deg < 120 and outcome.driven_mm == 0.0
    assert abs(backend.pose().heading_deg) <= 4.0
    assert phases[-1][0] == motion.PHASE_RETURNING


def test_time_allowance():
    backend = SimBackend(PAPER, seed=2, time_scale=1.0)
    outcome, _ = _run(backend, 90.0, 80.0, time_allowance_s=0.2)
    assert outcome.error_code == motion.ERROR_TIMEOUT
    assert 'time allowance of 0.2 s exceeded' == outcome.error_msg


def test_recentre_every_n_turns():
    backend = SimBackend(PAPER, seed=5)
    schedule = motion.RecentreSchedule(5)
    recentred = []
    for _ in range(10):
        outcome, _ = _run(backend, 45.0, 10.0, schedule=schedule)
        recentred.append(outcome.recentred)
        if outcome.recentred:
            assert outcome.final_pose.heading_deg == 0.0 and outcome.final_pose.x_mm == 0.0
    assert recentred == [False] * 4 + [True] + [False] * 4 + [True]
    assert not motion.RecentreSchedule(0).turn_done()


def test_robot_failure_is_a_result_not_an_exception():
    class Broken(SimBackend):
        def drive(self, distance_mm, progress=None, stop=None):
            raise BackendError('connection lost')

    outcome, _ = _run(Broken(PAPER), 10.0, 10.0)
    assert outcome.error_code == motion.ERROR_ROBOT
    assert outcome.error_msg == 'sim back-end: connection lost'


def _turn(backend, index, rotation=40.0, distance=30.0, schedule=None):
    outcome, _ = _run(backend, rotation, distance, turn_index=index, schedule=schedule)
    return outcome


def test_a_turns_randomness_comes_from_its_index_not_from_the_motions_before_it():
    # Turn 7 after turns 0-6, and turn 7 alone from the pose turn 6 left: the same errors,
    # the same frame. A lost or repeated turn before it changes neither (resume after a crash).
    backend = SimBackend(PAPER, seed=9)
    for index in range(7):
        _turn(backend, index)
    start = backend.pose()
    first = _turn(backend, 7)
    again = SimBackend(PAPER, seed=9)
    _turn(again, 3, rotation=-100.0)             # some other history
    again.place(start)
    second = _turn(again, 7)
    assert (first.rotated_deg, first.driven_mm) == (second.rotated_deg, second.driven_mm)
    assert first.final_pose == second.final_pose and first.capture_pose == second.capture_pose
    assert np.array_equal(first.capture.rgb, second.capture.rgb)
    assert first.capture.index == 7
    # Another index, or another seed, draws other errors.
    assert _turn(SimBackend(PAPER, seed=9), 8).rotated_deg != \
        _turn(SimBackend(PAPER, seed=9), 7).rotated_deg
    assert _turn(SimBackend(PAPER, seed=10), 7).rotated_deg != \
        _turn(SimBackend(PAPER, seed=9), 7).rotated_deg


def test_turns_of_a_run_recentre_after_every_nth_index():
    backend, schedule = SimBackend(PAPER, seed=5), motion.RecentreSchedule(5)
    recentred = [_turn(backend, index, schedule=schedule).recentred for index in (3, 4, 5, 9)]
    assert recentred == [False, True, False, True]
    # A turn made again (after a crash) recentres as it did the first time.
    assert _turn(backend, 4, schedule=schedule).recentred


def test_the_simulator_can_be_placed_on_its_floor_only():
    backend = SimBackend(PAPER, seed=1)
    placed = backend.place(SimpleNamespace(x_mm=12.5, y_mm=-3.0, heading_deg=190.0))
    assert (placed.x_mm, placed.y_mm, placed.heading_deg) == (12.5, -3.0, -170.0)
    assert backend.pose() == placed
    with pytest.raises(BackendError, match='outside the arena floor'):
        backend.place(SimpleNamespace(x_mm=1e6, y_mm=0.0, heading_deg=0.0))
    with pytest.raises(BackendError, match='not finite'):
        backend.place(SimpleNamespace(x_mm=float('nan'), y_mm=0.0, heading_deg=0.0))
    assert backend.pose() == placed
