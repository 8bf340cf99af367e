# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The cozmo back-end against a fake SDK robot that records the calls (no robot is reachable).

The fake follows the SDK's shapes: actions with is_completed / has_failed / failure_reason /
abort(), robot.pose.position.x|y and rotation.angle_z.degrees, world.latest_image with
raw_image, image_number and image_recv_time, camera.set_manual_exposure.
"""

import math
import os
import pathlib
import subprocess
import sys
import textwrap
import time
import types

import cozmo_bridge
from cozmo_bridge import motion
from cozmo_bridge.backend import BackendError, CubeNotFoundError
from cozmo_bridge.cozmo_sdk.backend import CozmoBackend
from cozmo_bridge.sim.layout import load_layout
import numpy as np
import pytest

PAPER = load_layout()


class FakeUtil:
    """cozmo.util's unit helpers, tagged so the calls are readable."""

    @staticmethod
    def degrees(value):
        return ('deg', value)

    @staticmethod
    def distance_mm(value):
        return ('mm', value)

    @staticmethod
    def speed_mmps(value):
        return ('mmps', value)


class FakeAction:
    def __init__(self, robot, effect, duration_s=0.0, fail=None):
        self.robot, self.effect, self.fail = robot, effect, fail
        self.done_at = time.monotonic() + duration_s
        self.aborted = False
        self.applied = False

    @property
    def is_completed(self):
        if self.aborted or time.monotonic() >= self.done_at:
            if not self.applied and not self.aborted:
                self.effect()
                self.applied = True
                self.robot.frames += 1
            return True
        return False

    @property
    def has_failed(self):
        return self.fail is not None

    @property
    def failure_reason(self):
        return self.fail

    def abort(self):
        self.aborted = True
        self.robot.calls.append(('abort',))


class FakeRobot:
    """Records every SDK call; moves its odometry pose when an action completes."""

    def __init__(self, drift_deg=1.5, duration_s=0.0, cube_seen=True):
        self.calls = []
        self.x, self.y, self.h = 500.0, -200.0, 30.0      # odometry origin is not the arena's
        self.drift_deg, self.duration_s, self.cube_seen = drift_deg, duration_s, cube_seen
        self.frames = 0
        self.camera = types.SimpleNamespace(
            image_stream_enabled=False, color_image_enabled=False,
            set_manual_exposure=lambda ms, gain: self.calls.append(('exposure', ms, gain)),
            enable_auto_exposure=lambda: self.calls.append(('auto_exposure',)))
        robot = self

        class World:
            @property
            def latest_image(self):
                rgb = np.full((240, 320, 3), (robot.frames * 7) % 256, np.uint8)
                return types.SimpleNamespace(raw_image=rgb, image_number=robot.frames,
                                             image_recv_time=time.time() + 1.0)

            def wait_for_observed_light_cube(self, timeout=None):
                robot.calls.append(('wait_for_cube', timeout))
                if not robot.cube_seen:
                    raise TimeoutError('no cube')
                return 'cube'

        self.world = World()

    @property
    def pose(self):
        return types.SimpleNamespace(
            position=types.SimpleNamespace(x=self.x, y=self.y),
            rotation=types.SimpleNamespace(angle_z=types.SimpleNamespace(degrees=self.h)))

    def _turn(self, angle):
        self.h = (self.h + angle + self.drift_deg + 180) % 360 - 180

    def _drive(self, distance):
        self.x += distance * math.cos(math.radians(self.h))
        self.y += distance * math.sin(math.radians(self.h))

    def set_lift_height(self, height):
        self.calls.append(('lift', height))
        return FakeAction(self, lambda: None)

    def set_head_angle(self, angle):
        self.calls.append(('head', angle))
        return FakeAction(self, lambda: None)

    def turn_in_place(self, angle, angle_tolerance=None):
        self.calls.append(('turn_in_place', angle, angle_tolerance))
        return FakeAction(self, lambda: self._turn(angle[1]), self.duration_s)

    def drive_straight(self, distance, speed, should_play_anim=True):
        self.calls.append(('drive_straight', distance, speed, should_play_anim))
        return FakeAction(self, lambda: self._drive(distance[1]), self.duration_s)

    def dock_with_cube(self, cube, alignment_type=None, distance_from_marker=None,
                       num_retries=0):
        self.calls.append(('dock_with_cube', cube, distance_from_marker, num_retries))

        def dock():
            # The SDK puts the robot facing the marker, distance_from_marker away from it.
            # The fake knows the arena: its odometry origin is where the backend started.
            self.x, self.y, self.h = self.dock_pose

        return FakeAction(self, dock)


def _backend(robot, **kw):
    return CozmoBackend(robot, PAPER, util=FakeUtil(), **kw)


def test_setup_sets_camera_head_and_lift():
    robot = FakeRobot()
    _backend(robot, exposure_ms=10.0, gain=2.0)
    assert robot.camera.image_stream_enabled and robot.camera.color_image_enabled
    assert ('exposure', 10.0, 2.0) in robot.calls
    assert ('head', ('deg', PAPER.camera.head_angle_deg)) in robot.calls
    assert ('lift', 0.0) in robot.calls
    robot = FakeRobot()
    _backend(robot)
    assert ('auto_exposure',) in robot.calls


def test_pose_is_odometry_in_the_arena_frame():
    robot = FakeRobot(drift_deg=0.0)
    backend = _backend(robot)
    assert backend.pose().x_mm == pytest.approx(0) and backend.pose().heading_deg == 0
    robot._drive(100.0)            # 100 mm along the start heading = +x of the arena
    assert backend.pose().x_mm == pytest.approx(100) and backend.pose().y_mm == pytest.approx(0)


def test_motion_uses_turn_in_place_with_2_deg_tolerance_and_drive_straight():
    robot = FakeRobot(drift_deg=1.5)
    backend = _backend(robot)
    outcome = motion.execute_motion(backend, 55.0, 40.0)
    assert outcome.error_code == motion.ERROR_NONE, outcome.error_msg
    moves = [call for call in robot.calls if call[0] in ('turn_in_place', 'drive_straight')]
    assert moves == [('turn_in_place', ('deg', 55.0), ('deg', 2.0)),
                     ('drive_straight', ('mm', 40.0), ('mmps', 50.0), False),
                     ('drive_straight', ('mm', -outcome.driven_mm), ('mmps', 50.0), False),
                     ('turn_in_place', ('deg', -55.0), ('deg', 2.0))]
    assert outcome.rotated_deg == pytest.approx(56.5)          # measured, drift included
    assert outcome.driven_mm == pytest.approx(40.0)
    assert outcome.capture.rgb.shape == (240, 320, 3) and outcome.capture.in_view is None
    assert outcome.final_pose.heading_deg == pytest.approx(3.0)   # the drift accumulates


def test_cancel_aborts_the_sdk_action():
    robot = FakeRobot(duration_s=5.0)
    backend = _backend(robot)
    started = time.monotonic()
    outcome = motion.execute_motion(backend, 90.0, 0.0, return_to_centre=False,
                                    cancelled=lambda: time.monotonic() - started > 0.2)
    assert outcome.error_code == motion.ERROR_CANCELED
    assert ('abort',) in robot.calls and time.monotonic() - started < 2.0


def test_failed_sdk_action_is_a_robot_error():
    robot = FakeRobot()
    backend = _backend(robot)
    robot.drive_straight = lambda *a, **k: FakeAction(robot, lambda: None,
                                                      fail=('FAILURE_ABORT', 'cliff'))
    outcome = motion.execute_motion(backend, 10.0, 10.0)
    assert outcome.error_code == motion.ERROR_ROBOT
    assert 'FAILURE_ABORT cliff' in outcome.error_msg


def test_stream_gives_each_frame_once():
    robot = FakeRobot()
    backend = _backend(robot)
    first = backend.stream_frame()
    assert first is not None and backend.stream_frame() is None
    robot.frames += 1
    assert backend.stream_frame().index == first.index + 1


def test_recentre_docks_on_the_cube_in_the_elephant():
    robot = FakeRobot(drift_deg=0.7)
    backend = _backend(robot)
    for _ in range(3):
        motion.execute_motion(backend, 40.0, 30.0)
    assert backend.pose().heading_deg != pytest.approx(0.0)
    # Where the SDK's docking leaves the robot: facing the elephant (180 deg in the arena),
    # 40 mm before its marker at (-300, 0) mm - in odometry coordinates.
    x0, y0, h0 = backend._origin
    c, s = math.cos(math.radians(h0)), math.sin(math.radians(h0))
    robot.dock_pose = (x0 + c * -260.0, y0 + s * -260.0, ((h0 + 180 + 180) % 360) - 180)
    robot.drift_deg = 0.0
    before, after = backend.recentre(use_cube=True)
    assert ('wait_for_cube', 5.0) in robot.calls
    assert ('dock_with_cube', 'cube', ('mm', 40.0), 2) in robot.calls
    assert ('drive_straight', ('mm', -260.0), ('mmps', 50.0), False) in robot.calls
    # The new origin: the arena's centre facing 0 deg.
    assert (after.x_mm, after.y_mm, after.heading_deg) == (0.0, 0.0, 0.0)
    assert math.hypot(*backend._origin[:2]) == pytest.approx(math.hypot(x0, y0), abs=1e-6)


def test_recentre_without_the_cube_is_cube_not_found():
    backend = _backend(FakeRobot(cube_seen=False))
    with pytest.raises(CubeNotFoundError, match="the cube on 'elephant' was not seen"):
        backend.recentre(use_cube=True)


def test_setup_failure_is_a_backend_error():
    robot = FakeRobot()
    robot.set_head_angle = lambda angle: (_ for _ in ()).throw(RuntimeError('not connected'))
    with pytest.raises(BackendError, match='setting up the robot failed: not connected'):
        _backend(robot)


def test_sdk_runs_on_this_python_with_the_loop_shim():
    # In a fresh interpreter: the SDK's own code that passes loop= fails, then works.
    script = textwrap.dedent("""
        import asyncio
        import cozmo.event
        from cozmo_bridge.cozmo_sdk import compat

        async def first(loop):
            future = loop.create_future()
            loop.call_soon(future.set_result, 'done')
            return await cozmo.event.wait_for_first(future, loop=loop)

        async def main():
            loop = asyncio.get_running_loop()
            try:
                await first(loop)
                print('unpatched works')
            except TypeError as error:
                print('unpatched:', error)
            compat.install()
            print('patched:', await first(loop))
            print('global asyncio untouched:', asyncio.wait is compat.asyncio.wait)

        asyncio.run(main())
    """)
    root = str(pathlib.Path(cozmo_bridge.__file__).resolve().parents[1])
    path = os.pathsep.join(filter(None, [root, os.environ.get('PYTHONPATH')]))
    out = subprocess.run([sys.executable, '-c', script], capture_output=True, text=True,
                         timeout=60, env={**os.environ, 'PYTHONPATH': path})
    assert out.returncode == 0, out.stderr
    assert "unpatched: wait() got an unexpected keyword argument 'loop'" in out.stdout
    assert 'patched: done' in out.stdout
    assert 'global asyncio untouched: True' in out.stdout
