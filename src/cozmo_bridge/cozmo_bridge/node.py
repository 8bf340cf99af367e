# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `bridge` node: the robot (simulated arena or real Cozmo) behind topics and actions.

Publishes the camera on /cozmo/camera/image_raw (sensor_msgs/Image rgb8, reliable; paused while
the robot moves), the pose on /cozmo/pose, the arena once (latched: the layout file, its
content and, in the simulator, its chance level) on /cozmo/arena and, in the simulator, each
frame's ground truth on /cozmo/ground_truth. Serves /cozmo/execute_motion (rotate, drive,
capture, return), /cozmo/recentre and, for the simulator, /cozmo/set_pose. The motion itself is
cozmo_bridge.motion; this file only adapts it to ROS.
"""

import math
import sys
import threading
import time

from builtin_interfaces.msg import Duration
from curiosity_common.motor import DISTANCE_BOUNDS_MM, ROTATION_BOUNDS_DEG
from curiosity_common.ros.node_main import default_executor, executor_choice, run_node
from curiosity_common.ros.parameters import float_range, int_range
from curiosity_common.ros.qos import ARENA_QOS
from curiosity_common.topics import (ARENA_TOPIC, CAMERA_FRAME_ID, CAMERA_TOPIC,
                                     EXECUTE_MOTION_ACTION, GROUND_TRUTH_TOPIC, POSE_TOPIC,
                                     RECENTRE_ACTION, SET_POSE_SERVICE)
from curiosity_msgs.action import ExecuteMotion, Recentre
from curiosity_msgs.msg import Arena, GroundTruth, MotorCommand, RobotPose
from curiosity_msgs.srv import SetPose
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image

from . import motion
from .arena_info import arena_fields
from .backend import BackendError, CubeNotFoundError
from .sim.chance import chance_level
from .sim.layout import default_layout_path, read_layout

# frame_index: a turn's capture has its turn index (below 2^32, Turn.index is uint32), a capture
# of a goal without one counts from UNINDEXED_INDEX_BASE, live stream frames from
# STREAM_INDEX_BASE: the three never collide.
UNINDEXED_INDEX_BASE = 1 << 32
STREAM_INDEX_BASE = 1 << 40

BACKENDS = ('sim', 'cozmo')
# Images: the publisher is reliable, subscribers pick (perception uses sensor-data QoS).
IMAGE_QOS = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE,
                       history=HistoryPolicy.KEEP_LAST)
GROUND_TRUTH_QOS = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE,
                              history=HistoryPolicy.KEEP_LAST)


def _seconds(duration):
    return duration.sec + duration.nanosec * 1e-9


def _duration(seconds):
    whole = int(seconds)
    return Duration(sec=whole, nanosec=int((seconds - whole) * 1e9))


def pose_msg(pose):
    """Convert a sim.pose.Pose to curiosity_msgs/RobotPose."""
    return RobotPose(x_mm=float(pose.x_mm), y_mm=float(pose.y_mm),
                     heading_deg=float(pose.heading_deg))


def image_msg(rgb, stamp, frame_id=CAMERA_FRAME_ID):
    """Convert an H x W x 3 uint8 array to sensor_msgs/Image rgb8."""
    msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding='rgb8', is_bigendian=0,
                step=rgb.shape[1] * 3)
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.data = rgb.tobytes()
    return msg


def ground_truth_msg(capture, header, frame_index):
    """Build curiosity_msgs/GroundTruth for a simulator capture."""
    msg = GroundTruth(header=header, frame_index=frame_index, pose=pose_msg(capture.pose))
    msg.object_names = [item.name for item in capture.in_view]
    msg.visible_fractions = [float(item.visible_fraction) for item in capture.in_view]
    msg.image_area_fractions = [float(item.image_area_fraction) for item in capture.in_view]
    return msg


class BridgeNode(Node):
    """The robot bridge: camera, pose and ground-truth topics; motion and recentre actions."""

    def __init__(self):
        super().__init__('bridge')
        self._declare_parameters()
        backend_name = self.get_parameter('backend').value
        if backend_name not in BACKENDS:
            raise ValueError(f"parameter 'backend' is '{backend_name}'; "
                             f'expected one of {BACKENDS}')
        self._bounds = self._read_bounds()
        # Everything that can fail is read before any publisher or server exists: a bad layout
        # stops the node at start, never half-configured.
        layout_file = self.get_parameter('layout_file').value or str(default_layout_path())
        self._layout, layout_yaml = read_layout(layout_file)
        self._backend = self._make_backend(backend_name)
        self.motions_are_instant = (backend_name == 'sim'
                                    and self.get_parameter('time_scale').value == 0.0)
        arena = self._arena_msg(backend_name, layout_file, layout_yaml)
        self._schedule = motion.RecentreSchedule(
            self.get_parameter('recentre_every_n_turns').value)
        self._busy = False
        self._busy_lock = threading.Lock()
        # Set on Ctrl-C: a running motion stops at its next step instead of outliving the node.
        self.stopping = threading.Event()
        # Goals without a turn index and live stream frames (whose number depends on timing)
        # are counted; a turn's frame is numbered by its turn index.
        self._counts = {'unindexed': 0, 'stream': 0}
        self._count_lock = threading.Lock()

        self._image_pub = self.create_publisher(Image, CAMERA_TOPIC, IMAGE_QOS)
        self._pose_pub = self.create_publisher(RobotPose, POSE_TOPIC, 10)
        self._truth_pub = (self.create_publisher(GroundTruth, GROUND_TRUTH_TOPIC,
                                                 GROUND_TRUTH_QOS)
                           if backend_name == 'sim' else None)
        self._arena_pub = self.create_publisher(Arena, ARENA_TOPIC, ARENA_QOS)
        arena.header.stamp = self.get_clock().now().to_msg()
        self._arena_pub.publish(arena)
        actions = ReentrantCallbackGroup()
        # rclpy keeps a finished goal's result for result_timeout (900 s by default): with a
        # frame in every result that is ~165 kB a turn of memory for 15 minutes. Every goal kept
        # is also in every GoalStatusArray the server publishes (a few a goal), which each
        # client decodes: at 18 turns/s, keeping 10 s of goals cost the curiosity node more
        # CPU than anything else it did (800 turns: 18.5 turns/s with 10 s, 21.7 with 2 s).
        # Our client asks for the result as soon as the goal is accepted, before it ends.
        keep = self.get_parameter('result_timeout_s').value
        self._motion_server = ActionServer(
            self, ExecuteMotion, EXECUTE_MOTION_ACTION, self._execute_motion,
            goal_callback=self._on_motion_goal, cancel_callback=self._on_cancel,
            callback_group=actions, result_timeout=keep)
        self._recentre_server = ActionServer(
            self, Recentre, RECENTRE_ACTION, self._execute_recentre,
            goal_callback=self._on_recentre_goal, cancel_callback=self._on_cancel,
            callback_group=actions, result_timeout=keep)
        self._set_pose_service = self.create_service(SetPose, SET_POSE_SERVICE, self._set_pose,
                                                     callback_group=actions)
        self._stream_group = MutuallyExclusiveCallbackGroup()
        self._camera_timer = None
        self._set_camera_rate(self.get_parameter('camera_rate_hz').value)
        self._pose_timer = self.create_timer(
            1.0 / self.get_parameter('pose_rate_hz').value, self._publish_pose,
            callback_group=MutuallyExclusiveCallbackGroup())
        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)
        chance = ('' if math.isnan(arena.object_in_view_share) else
                  f'; chance {100 * arena.object_in_view_share:.1f} % of the motor space sees '
                  f'an object ({arena.grid_commands} commands, {self._chance_s:.2f} s)')
        self.get_logger().info(
            f"bridge up, back-end '{backend_name}'; layout {layout_file} "
            f'({len(self._layout.objects)} objects{chance}); camera on /cozmo/camera/image_raw '
            f"at {self.get_parameter('camera_rate_hz').value:g} Hz; publishing /cozmo/pose, "
            f'{ARENA_TOPIC}; actions /cozmo/execute_motion and /cozmo/recentre; service '
            f'{SET_POSE_SERVICE}')
        self._publish_pose()

    # -- parameters ---------------------------------------------------------------------------

    def _declare_parameters(self):
        self.declare_parameter('backend', 'sim', ParameterDescriptor(
            description="robot back-end: 'sim' (the simulated arena) or 'cozmo' (Anki SDK)",
            additional_constraints='one of: ' + ', '.join(BACKENDS), read_only=True))
        self.declare_parameter('result_timeout_s', 2, ParameterDescriptor(
            description="seconds a finished goal's result (its frame) is kept for a client that "
                        'asks late (rclpy keeps it 900 s by default)',
            integer_range=int_range(1, 3600), read_only=True))
        self.declare_parameter('layout_file', '', ParameterDescriptor(
            description="arena layout YAML (objects, camera, noise); '' = the paper's arena",
            read_only=True))
        self.declare_parameter('seed', 0, ParameterDescriptor(
            description='seed of every random choice of the simulator (drift, noise)',
            integer_range=int_range(0, 2**31 - 1), read_only=True))
        self.declare_parameter('chance_rotation_step_deg', 5.0, ParameterDescriptor(
            description='sim: rotation step of the grid of motor commands over which the '
                        "arena's chance level is computed (published on /cozmo/arena), deg",
            floating_point_range=float_range(0.5, 360.0), read_only=True))
        self.declare_parameter('chance_distance_step_mm', 20.0, ParameterDescriptor(
            description='sim: distance step of that grid, mm',
            floating_point_range=float_range(0.5, 1000.0), read_only=True))
        self.declare_parameter('camera_rate_hz', 15.0, ParameterDescriptor(
            description='rate of /cozmo/camera/image_raw, Hz (Cozmo streams ~15); 0 = off',
            floating_point_range=float_range(0.0, 60.0)))
        self.declare_parameter('pose_rate_hz', 2.0, ParameterDescriptor(
            description='rate of /cozmo/pose, Hz (also published after every motion)',
            floating_point_range=float_range(0.1, 50.0), read_only=True))
        self.declare_parameter('recentre_every_n_turns', 5, ParameterDescriptor(
            description='recentre (dock on the cube) after every n-th turn; 0 = never '
                        '(the paper: 5)',
            integer_range=int_range(0, 10000)))
        for name, axis, default in (('rotation_bounds_deg', 'rotation_deg', ROTATION_BOUNDS_DEG),
                                    ('distance_bounds_mm', 'distance_mm', DISTANCE_BOUNDS_MM)):
            self.declare_parameter(name, list(default), ParameterDescriptor(
                description=f'motor bounds of {axis} [low, high]; goals outside are rejected'))
        self.declare_parameter('default_time_allowance_s', 60.0, ParameterDescriptor(
            description='time allowance of a goal that gives 0, seconds',
            floating_point_range=float_range(0.1, 3600.0)))
        self.declare_parameter('time_scale', 0.0, ParameterDescriptor(
            description='sim: 0 = motions are instant; 1 = as long as on the robot',
            floating_point_range=float_range(0.0, 10.0), read_only=True))
        self.declare_parameter('sim_noise', True, ParameterDescriptor(
            description='sim: lighting and sensor noise on the frames', read_only=True))
        self.declare_parameter('cozmo_exposure_ms', 0.0, ParameterDescriptor(
            description='cozmo: manual camera exposure, ms; 0 = auto exposure',
            floating_point_range=float_range(0.0, 100.0), read_only=True))
        self.declare_parameter('cozmo_gain', 1.0, ParameterDescriptor(
            description='cozmo: manual camera gain (with cozmo_exposure_ms > 0)',
            floating_point_range=float_range(0.0, 4.0), read_only=True))

    @staticmethod
    def _bounds_problem(name, value):
        if len(value) != 2 or not all(math.isfinite(v) for v in value) or value[0] > value[1]:
            return f"parameter '{name}' is {list(value)}; expected [low, high] with low <= high"
        return None

    def _read_bounds(self):
        values = {}
        for name in ('rotation_bounds_deg', 'distance_bounds_mm'):
            value = list(self.get_parameter(name).value)
            problem = self._bounds_problem(name, value)
            if problem:
                raise ValueError(problem)
            values[name] = tuple(float(v) for v in value)
        return motion.MotorBounds(values['rotation_bounds_deg'], values['distance_bounds_mm'])

    def _validate_parameters(self, parameters):
        for parameter in parameters:
            if parameter.name in ('rotation_bounds_deg', 'distance_bounds_mm'):
                problem = self._bounds_problem(parameter.name, list(parameter.value or []))
                if problem:
                    return SetParametersResult(successful=False, reason=problem)
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters):
        for parameter in parameters:
            if parameter.name == 'camera_rate_hz':
                self._set_camera_rate(parameter.value)
            elif parameter.name == 'recentre_every_n_turns':
                self._schedule.every_n_turns = parameter.value
            elif parameter.name in ('rotation_bounds_deg', 'distance_bounds_mm'):
                self._bounds = self._read_bounds()

    def _set_camera_rate(self, rate_hz):
        if self._camera_timer is not None:
            self.destroy_timer(self._camera_timer)
            self._camera_timer = None
        if rate_hz > 0:
            self._camera_timer = self.create_timer(1.0 / rate_hz, self._stream,
                                                   callback_group=self._stream_group)

    def _arena_msg(self, backend_name, layout_file, layout_yaml):
        """Build the Arena message; in the simulator, compute the chance level (timed)."""
        chance, start = None, time.monotonic()
        if backend_name == 'sim':
            chance = chance_level(
                self._layout, self.get_parameter('chance_rotation_step_deg').value,
                self.get_parameter('chance_distance_step_mm').value,
                self._bounds.rotation_deg, self._bounds.distance_mm,
                renderer=self._backend.renderer)
        self._chance_s = time.monotonic() - start
        return Arena(**arena_fields(layout_file, layout_yaml, self._layout, chance))

    def _make_backend(self, name):
        seed = self.get_parameter('seed').value
        if name == 'sim':
            from .sim.backend import SimBackend
            return SimBackend(self._layout, seed=seed,
                              time_scale=self.get_parameter('time_scale').value,
                              noise=self.get_parameter('sim_noise').value)
        from .cozmo_sdk.backend import connect_cozmo
        try:
            return connect_cozmo(self._layout,
                                 exposure_ms=self.get_parameter('cozmo_exposure_ms').value,
                                 gain=self.get_parameter('cozmo_gain').value,
                                 logger=self.get_logger())
        except BackendError as error:
            raise ValueError(f'cozmo back-end: {error}') from None

    # -- topics -------------------------------------------------------------------------------

    def _publish_pose(self):
        if self.stopping.is_set():
            return      # the context is going away with Ctrl-C: publishing would fail
        try:
            self._pose_pub.publish(pose_msg(self._backend.pose()))
        except BackendError as error:
            self.get_logger().warning(f'pose unavailable: {error}', throttle_duration_sec=5.0)

    def _count(self, kind):
        with self._count_lock:
            count = self._counts[kind]
            self._counts[kind] += 1
            return count

    def _publish_frame(self, capture, index):
        """Publish a frame on the camera topic (and its ground truth); return (Image, index)."""
        image = image_msg(capture.rgb, self.get_clock().now().to_msg())
        self._image_pub.publish(image)
        if self._truth_pub is not None and capture.in_view is not None:
            self._truth_pub.publish(ground_truth_msg(capture, image.header, index))
        return image, index

    def _stream(self):
        if self._busy:
            return      # paused while the robot moves: the frames would be blurred
        try:
            capture = self._backend.stream_frame()
        except BackendError as error:
            self.get_logger().warning(f'camera: {error}', throttle_duration_sec=5.0)
            return
        if capture is not None and not self._busy:
            self._publish_frame(capture, STREAM_INDEX_BASE + self._count('stream'))

    # -- actions ------------------------------------------------------------------------------

    def _claim(self, what):
        with self._busy_lock:
            if self._busy:
                self.get_logger().warning(f'{what} rejected: the robot is busy with another goal')
                return False
            self._busy = True
            return True

    @property
    def busy(self):
        """Whether a motion or recentre goal is running."""
        return self._busy

    def drain(self, executor):
        """After a stop request: let a running goal abort and its result go out."""
        # The context stays valid meanwhile, so nothing is published into a dead context.
        self.stopping.set()
        deadline = time.monotonic() + 5.0
        while rclpy.ok() and self.busy and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        settle = time.monotonic() + 0.3        # the aborted goal's result goes out meanwhile
        while rclpy.ok() and time.monotonic() < settle:
            executor.spin_once(timeout_sec=0.05)

    def finish(self):
        """Stop what still runs before the executor and the node go ('' : no summary)."""
        self.stopping.set()
        return ''

    def _release(self):
        with self._busy_lock:
            self._busy = False

    def _allowance_problem(self, duration):
        """Return why a goal's time_allowance is unusable (it is negative), or None."""
        seconds = _seconds(duration)
        if seconds < 0:
            default = self.get_parameter('default_time_allowance_s').value
            return (f'time_allowance {motion.exact(seconds)} s is negative '
                    f'(0 = the default of {default:g} s)')
        return None

    @staticmethod
    def _turn_index_problem(turn_index):
        if turn_index < -1 or turn_index >= UNINDEXED_INDEX_BASE:
            return (f'turn_index {turn_index} is neither a turn index (0 to '
                    f'{UNINDEXED_INDEX_BASE - 1}) nor -1 (none)')
        return None

    def _on_motion_goal(self, goal):
        command = goal.command
        reason = (self._bounds.check(command.rotation_deg, command.distance_mm)
                  or self._allowance_problem(goal.time_allowance)
                  or self._turn_index_problem(goal.turn_index))
        if reason is not None:
            self.get_logger().warning(f'motion goal rejected: {reason}')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT if self._claim('motion goal') else GoalResponse.REJECT

    def _on_recentre_goal(self, goal):
        reason = self._allowance_problem(goal.time_allowance)
        if reason is not None:
            self.get_logger().warning(f'recentre goal rejected: {reason}')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT if self._claim('recentre goal') else GoalResponse.REJECT

    def _on_cancel(self, goal_handle):
        return CancelResponse.ACCEPT

    def _allowance(self, duration):
        # 0 = the default; a negative allowance never gets here (the goal is rejected).
        seconds = _seconds(duration)
        return seconds if seconds > 0 else self.get_parameter('default_time_allowance_s').value

    def _execute_motion(self, goal_handle):
        try:
            return self._run_motion(goal_handle)
        except RuntimeError:        # rclpy InvalidHandle, RCLError once the context is gone
            if not self.stopping.is_set():
                raise
            # Ctrl-C during a motion: the goal's handles go with the context; nothing to report.
            return ExecuteMotion.Result(error_code=ExecuteMotion.Result.ERROR_CANCELED,
                                        error_msg='bridge shutting down')
        finally:
            self._release()
            self._publish_pose()

    def _run_motion(self, goal_handle):
        goal = goal_handle.request
        phase_msg = ExecuteMotion.Feedback()
        if goal.turn_index >= 0:
            turn_index, key = goal.turn_index, (0, goal.turn_index)
            frame_index = goal.turn_index
        else:
            count = self._count('unindexed')
            turn_index, key, frame_index = None, (1, count), UNINDEXED_INDEX_BASE + count

        def feedback(phase, rotated, driven, fraction):
            phase_msg.phase, phase_msg.rotated_deg = phase, float(rotated)
            phase_msg.driven_mm, phase_msg.phase_fraction = float(driven), float(fraction)
            goal_handle.publish_feedback(phase_msg)

        outcome = motion.execute_motion(
            self._backend, goal.command.rotation_deg, goal.command.distance_mm,
            goal.return_to_centre, bounds=self._bounds, feedback=feedback,
            cancelled=lambda: goal_handle.is_cancel_requested or self.stopping.is_set(),
            time_allowance_s=self._allowance(goal.time_allowance), schedule=self._schedule,
            turn_index=turn_index, key=key)
        result = ExecuteMotion.Result(
            error_code=outcome.error_code, error_msg=outcome.error_msg,
            capture_pose=pose_msg(outcome.capture_pose), final_pose=pose_msg(outcome.final_pose),
            executed=MotorCommand(rotation_deg=float(outcome.rotated_deg),
                                  distance_mm=float(outcome.driven_mm)),
            total_elapsed_time=_duration(outcome.elapsed_s))
        if outcome.capture is not None and not self.stopping.is_set():
            # The index pairs the frame (and the turn made of it) with its GroundTruth.
            result.frame, result.frame_index = self._publish_frame(outcome.capture, frame_index)
        if self.stopping.is_set():
            goal_handle.abort()
            return result
        if outcome.recentred:
            self.get_logger().info('recentred (every '
                                   f'{self._schedule.every_n_turns} turns)')
        if outcome.error_code == motion.ERROR_NONE:
            goal_handle.succeed()
        elif outcome.error_code == motion.ERROR_CANCELED and goal_handle.is_cancel_requested:
            goal_handle.canceled()
        else:
            self.get_logger().warning(f'motion aborted: {outcome.error_msg}')
            goal_handle.abort()
        return result

    def _set_pose(self, request, response):
        """Put the simulated robot at the requested pose (refused while a goal runs)."""
        pose = request.pose
        where = f'({pose.x_mm:g} mm, {pose.y_mm:g} mm, {pose.heading_deg:g} deg)'
        if not self._claim('set_pose'):
            response.success, response.message = False, 'the robot is busy with a goal'
            return response
        try:
            placed = self._backend.place(pose)
        except BackendError as error:
            response.success, response.message = False, str(error)
            self.get_logger().warning(f'set_pose {where} refused: {error}')
        else:
            response.success = True
            response.message = (f'robot placed at ({placed.x_mm:g} mm, {placed.y_mm:g} mm, '
                                f'{placed.heading_deg:g} deg)')
            self.get_logger().info(response.message)
        finally:
            self._release()
            self._publish_pose()
        return response

    def _execute_recentre(self, goal_handle):
        start = time.monotonic()
        result = Recentre.Result()
        try:
            allowance = self._allowance(goal_handle.request.time_allowance)
            before = self._backend.pose()
            feedback = Recentre.Feedback(heading_error_deg=float(before.heading_deg),
                                         distance_error_mm=math.hypot(before.x_mm, before.y_mm))
            goal_handle.publish_feedback(feedback)
            if goal_handle.is_cancel_requested:
                result.error_code, result.error_msg = (Recentre.Result.ERROR_CANCELED,
                                                       'the client cancelled the recentre')
            else:
                before, after = self._backend.recentre(
                    goal_handle.request.use_cube,
                    stop=lambda: time.monotonic() - start > allowance)
                self._schedule.reset()
                result.pose_before, result.pose_after = pose_msg(before), pose_msg(after)
                goal_handle.publish_feedback(Recentre.Feedback(
                    heading_error_deg=float(after.heading_deg),
                    distance_error_mm=math.hypot(after.x_mm, after.y_mm)))
                if time.monotonic() - start > allowance:
                    result.error_code = Recentre.Result.ERROR_TIMEOUT
                    result.error_msg = f'time allowance of {allowance:g} s exceeded'
        except CubeNotFoundError as error:
            result.error_code, result.error_msg = Recentre.Result.ERROR_CUBE_NOT_FOUND, str(error)
        except BackendError as error:
            result.error_code, result.error_msg = Recentre.Result.ERROR_ROBOT, str(error)
        finally:
            self._release()
            self._publish_pose()
        result.total_elapsed_time = _duration(time.monotonic() - start)
        if result.error_code == Recentre.Result.ERROR_NONE:
            goal_handle.succeed()
        elif result.error_code == Recentre.Result.ERROR_CANCELED:
            goal_handle.canceled()
        else:
            self.get_logger().warning(f'recentre failed: {result.error_msg}')
            goal_handle.abort()
        return result

    def destroy_node(self):
        """Release the robot, then the action servers and the node."""
        backend = getattr(self, '_backend', None)
        if backend is not None:
            backend.close()
        # An action server left to destroy_node keeps its child logger on rosout, and the last
        # log line after Ctrl-C would fail to publish there.
        for server in (getattr(self, '_motion_server', None),
                       getattr(self, '_recentre_server', None)):
            if server is not None:
                server.destroy()
        super().destroy_node()


def executor_for(node):
    """Return the bridge's executor: threads only where a motion takes time."""
    # A motion that takes time (a robot, or the simulator at time_scale > 0) needs threads: the
    # stream keeps publishing and cancel requests arrive while the goal runs. An instant one
    # ends inside its callback, so the default single-threaded executor serves everything.
    if node.motions_are_instant and executor_choice() == 'events':
        return default_executor()
    return MultiThreadedExecutor(num_threads=4)


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('bridge', BridgeNode, args, executor_for=executor_for, period_s=0.2)


if __name__ == '__main__':
    sys.exit(main())
