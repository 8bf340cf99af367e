# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The real Cozmo as a bridge back-end, on the Anki SDK's synchronous API.

Turns use turn_in_place with its 2 deg tolerance (the SDK's minimum; the paper's drift), drives
use drive_straight; both are polled so that a cancel aborts them. Poses are the SDK's odometry
re-expressed in the arena frame, whose origin is where the robot stood when the bridge connected
or last recentred. Recentring docks on the cube hidden in the layout's marker object (the
paper's elephant): face its bearing, wait to see the cube, dock at a fixed distance from its
marker, back off to the centre by the layout's distance, turn to 0 deg, and take that pose as the
new origin. The SDK object is passed in, so the tests drive this class with a fake that records
the calls; connect_cozmo makes the real one.
"""

import math
import threading
import time

import numpy as np

from ..backend import Backend, BackendError, Capture, CubeNotFoundError
from ..sim.pose import Pose, wrap_deg

TURN_TOLERANCE_DEG = 2.0        # turn_in_place clamps its tolerance to at least 2 deg
POLL_S = 0.02
SETTLE_S = 0.15                 # after a motion, the first frame that starts later is sharp
FRAME_TIMEOUT_S = 2.0


class CozmoBackend(Backend):
    """Cozmo on the SDK; `robot` is a cozmo.robot.Robot (sync proxy) or a stand-in."""

    name = 'cozmo'

    def __init__(self, robot, layout, *, exposure_ms=0.0, gain=1.0, drive_speed_mmps=50.0,
                 dock_distance_mm=40.0, cube_timeout_s=5.0, util=None, sdk=None, connection=None):
        self.robot, self.layout = robot, layout
        self.drive_speed_mmps = drive_speed_mmps
        self.dock_distance_mm, self.cube_timeout_s = dock_distance_mm, cube_timeout_s
        if util is None:
            from cozmo import util
        self.util = util
        self.sdk = sdk
        self._connection = connection
        self._last_streamed = -1
        self._motion_end = 0.0
        self._lock = threading.Lock()
        try:
            robot.camera.image_stream_enabled = True
            robot.camera.color_image_enabled = True
            if exposure_ms > 0:
                robot.camera.set_manual_exposure(exposure_ms, gain)
            else:
                robot.camera.enable_auto_exposure()
            self._wait(robot.set_lift_height(0.0))       # the lift out of the camera's view
            self._wait(robot.set_head_angle(util.degrees(layout.camera.head_angle_deg)))
        except BackendError:
            raise
        except Exception as error:                      # the SDK raises its own types
            raise BackendError(f'setting up the robot failed: {error}') from None
        self._origin = self._sdk_pose()

    # -- poses --------------------------------------------------------------------------------

    def _sdk_pose(self):
        pose = self.robot.pose
        return (pose.position.x, pose.position.y, pose.rotation.angle_z.degrees)

    def pose(self):
        """Return the odometry pose in the arena frame (origin: the last recentre)."""
        x, y, heading = self._sdk_pose()
        x0, y0, h0 = self._origin
        c, s = math.cos(math.radians(-h0)), math.sin(math.radians(-h0))
        dx, dy = x - x0, y - y0
        return Pose(c * dx - s * dy, s * dx + c * dy, wrap_deg(heading - h0))

    # -- motions ------------------------------------------------------------------------------

    def _wait(self, action, stop=None, progress=None, estimate_s=1.0):
        """Poll an SDK action to its end; abort it when stop() says so; raise if it failed."""
        start = time.monotonic()
        while not action.is_completed:
            if stop is not None and stop():
                action.abort()
                return False
            if progress is not None:
                progress(min(0.99, (time.monotonic() - start) / max(estimate_s, 1e-3)))
            time.sleep(POLL_S)
        if action.has_failed:
            code, reason = action.failure_reason[:2] if action.failure_reason else ('', '')
            raise BackendError(f'{type(action).__name__} failed: {code} {reason}'.strip())
        if progress is not None:
            progress(1.0)
        return True

    def turn(self, angle_deg, progress=None, stop=None):
        """turn_in_place by angle_deg (2 deg tolerance); return the rotation measured."""
        if not angle_deg:
            return 0.0
        before = self.pose().heading_deg
        action = self.robot.turn_in_place(self.util.degrees(angle_deg),
                                          angle_tolerance=self.util.degrees(TURN_TOLERANCE_DEG))
        self._wait(action, stop, progress, abs(angle_deg) / 90.0)
        self._motion_end = time.time()
        # The heading change, unwrapped towards the commanded turn (a 180 deg turn may read
        # -179 deg).
        change = wrap_deg(self.pose().heading_deg - before)
        return change + 360.0 * round((angle_deg - change) / 360.0)

    def drive(self, distance_mm, progress=None, stop=None):
        """drive_straight by distance_mm; return the distance measured along the heading."""
        if not distance_mm:
            return 0.0
        before = self.pose()
        action = self.robot.drive_straight(self.util.distance_mm(distance_mm),
                                           self.util.speed_mmps(self.drive_speed_mmps),
                                           should_play_anim=False)
        self._wait(action, stop, progress, abs(distance_mm) / self.drive_speed_mmps)
        self._motion_end = time.time()
        after = self.pose()
        heading = math.radians(before.heading_deg)
        return ((after.x_mm - before.x_mm) * math.cos(heading)
                + (after.y_mm - before.y_mm) * math.sin(heading))

    # -- camera -------------------------------------------------------------------------------

    @staticmethod
    def _rgb(camera_image):
        raw = camera_image.raw_image
        if hasattr(raw, 'convert'):         # the SDK gives PIL images
            raw = raw.convert('RGB')
        return np.ascontiguousarray(np.asarray(raw, dtype=np.uint8))

    def capture(self):
        """Wait for the first frame that started after the motion ended (a sharp one)."""
        wanted = self._motion_end + SETTLE_S
        deadline = time.monotonic() + FRAME_TIMEOUT_S
        while True:
            image = self.robot.world.latest_image
            if image is not None and image.image_recv_time >= wanted:
                return Capture(self._rgb(image), self.pose(), None, image.image_number)
            if time.monotonic() > deadline:
                raise BackendError(f'no camera frame within {FRAME_TIMEOUT_S:g} s')
            time.sleep(POLL_S)

    def stream_frame(self):
        """Return the newest frame once (None when no new one arrived)."""
        image = self.robot.world.latest_image
        if image is None or image.image_number == self._last_streamed:
            return None
        self._last_streamed = image.image_number
        return Capture(self._rgb(image), self.pose(), None, image.image_number)

    # -- recentring ---------------------------------------------------------------------------

    def recentre(self, use_cube, progress=None, stop=None):
        """Dock on the marker's cube (use_cube) or go back by odometry; reset the origin."""
        before = self.pose()
        marker = self.layout.marker_object()
        if use_cube and marker is None:
            raise CubeNotFoundError('the layout has no object with marker: true to dock on')
        if not use_cube:
            # Odometry only: undo the position, then the heading.
            back = math.hypot(before.x_mm, before.y_mm)
            if back > 1.0:
                bearing = math.degrees(math.atan2(-before.y_mm, -before.x_mm))
                self.turn(wrap_deg(bearing - before.heading_deg), stop=stop)
                self.drive(back, stop=stop)
            self.turn(-self.pose().heading_deg, stop=stop)
        else:
            mx, my = marker.position_mm
            bearing = math.degrees(math.atan2(my - before.y_mm, mx - before.x_mm))
            self.turn(wrap_deg(bearing - before.heading_deg), stop=stop)
            try:
                cube = self.robot.world.wait_for_observed_light_cube(timeout=self.cube_timeout_s)
            except Exception as error:      # asyncio.TimeoutError from the SDK
                raise CubeNotFoundError(
                    f'the cube on {marker.name!r} was not seen within '
                    f'{self.cube_timeout_s:g} s ({type(error).__name__})') from None
            from cozmo import robot_alignment
            self._wait(self.robot.dock_with_cube(
                cube, alignment_type=robot_alignment.RobotAlignmentTypes.Custom,
                distance_from_marker=self.util.distance_mm(self.dock_distance_mm),
                num_retries=2), stop)
            # Docked: facing the marker, dock_distance_mm from it; the centre is behind.
            self.drive(-(math.hypot(mx, my) - self.dock_distance_mm), stop=stop)
            self.turn(wrap_deg(-math.degrees(math.atan2(my, mx))), stop=stop)
        self._origin = self._sdk_pose()
        if progress is not None:
            progress(1.0)
        return before, self.pose()

    def close(self):
        """Stop the SDK connection (the thread that holds it ends)."""
        if self._connection is not None:
            self._connection.close()


class _Connection:
    """Runs cozmo.connect in a thread; the session keeps the robot until close()."""

    def __init__(self, cozmo, timeout_s):
        self._stop = threading.Event()
        self._ready = threading.Event()
        self.robot, self.error = None, None

        def session(sdk_conn):
            try:
                self.robot = sdk_conn.wait_for_robot(timeout=timeout_s)
            finally:
                self._ready.set()
            self._stop.wait()

        def run():
            try:
                cozmo.connect(session)
            except BaseException as error:  # noqa: B902 - reported to the caller
                self.error = error
            finally:
                self._ready.set()

        self._thread = threading.Thread(target=run, name='cozmo-sdk', daemon=True)
        self._thread.start()
        if not self._ready.wait(timeout_s + 5.0) or self.robot is None:
            self._stop.set()
            reason = self.error or 'no robot within the time-out'
            raise BackendError(f'cannot connect to Cozmo: {type(reason).__name__}: {reason}. '
                               'Is the phone on USB, with the Cozmo app in SDK mode?')

    def close(self):
        self._stop.set()
        self._thread.join(timeout=5.0)


def connect_cozmo(layout, exposure_ms=0.0, gain=1.0, timeout_s=15.0, logger=None):
    """Connect to the robot through the phone app (SDK mode, USB) and return a CozmoBackend."""
    from . import compat
    cozmo = compat.install()
    connection = _Connection(cozmo, timeout_s)
    if logger is not None:
        logger.info('connected to Cozmo through the SDK')
    return CozmoBackend(connection.robot, layout, exposure_ms=exposure_ms, gain=gain,
                        connection=connection)
