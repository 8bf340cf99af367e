# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A peer process for the cross-process DDS tests: the other side of every exchange.

It stands in for the project's nodes with deterministic logic, so that the test process
can check that curiosity_msgs types survive a real trip through Fast DDS:

* ``turn``: publishes one :class:`curiosity_msgs.msg.Turn` (latched) on ``/peer/turn``;
  :func:`make_turn` builds it, and the test rebuilds the same message to compare.
* ``echo``: subscribes to ``/test/interest_tree`` (InterestTree) and publishes, latched,
  a JSON digest of what it decoded on ``/peer/interest_tree_digest`` (std_msgs/String).
* ``classify``: serves ``/peer/classify`` (curiosity_msgs/srv/Classify).
* ``label``: serves ``/peer/label_category`` (curiosity_msgs/srv/LabelCategory).
* ``motion``: an ``/peer/execute_motion`` action server (curiosity_msgs/action/ExecuteMotion)
  that simulates turn, drive, capture and return at fixed speeds.

Usage: ``python dds_peer.py [--roles turn,echo,classify,label,motion] [--lifetime-s 120]``.
The peer prints ``READY`` once every role is set up, exits on SIGINT/SIGTERM, when its
parent process goes away, or after ``--lifetime-s`` seconds, whichever comes first.
"""

import argparse
import json
import math
import os
import sys
import threading
import time

from builtin_interfaces.msg import Duration
from curiosity_msgs.action import ExecuteMotion
from curiosity_msgs.msg import InterestTree, MotorCommand, RobotPose, Turn
from curiosity_msgs.srv import Classify, LabelCategory
import numpy as np
import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image
from std_msgs.msg import String

ROLES = ('turn', 'echo', 'classify', 'label', 'motion')

TURN_TOPIC = '/peer/turn'
TREE_TOPIC = '/test/interest_tree'
DIGEST_TOPIC = '/peer/interest_tree_digest'
CLASSIFY_SERVICE = '/peer/classify'
LABEL_SERVICE = '/peer/label_category'
MOTION_ACTION = '/peer/execute_motion'

# Latched: a late subscriber still gets the last sample, so neither side has to sleep.
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)

VECTOR_LENGTH = 1280                # EfficientNet-lite0 embedding length
MAX_ROTATION_DEG = 180.0            # motor bounds of the paper
MAX_DISTANCE_MM = 80.0
TURN_SPEED_DPS = 180.0              # simulated speeds: a full 180 deg turn takes 1 s
DRIVE_SPEED_MMPS = 200.0
CAPTURE_S = 0.05
FEEDBACK_PERIOD_S = 0.05
FRAME_WIDTH = 32
FRAME_HEIGHT = 24
WORDS = {0: 'ball', 1: 'cube', 2: 'duck'}
KNOWN_CATEGORY_IDS = frozenset(range(8))


def make_vector(scale, length=VECTOR_LENGTH):
    """Return a deterministic, non-trivial float32 vector (both sides compute the same)."""
    i = np.arange(length, dtype=np.float64)
    return (scale * np.sin(0.37 * i + 0.1) * np.exp(-i / 2000.0)).astype(np.float32)


def make_turn():
    """Return the Turn the peer publishes; the test builds it too and compares field by field."""
    msg = Turn()
    msg.header.stamp.sec = 1767225600
    msg.header.stamp.nanosec = 123456789
    msg.header.frame_id = 'arena'
    msg.index = 41
    msg.seed = 2 ** 63 + 12345                  # checks the full uint64 range survives
    msg.goal = MotorCommand(rotation_deg=-137.25, distance_mm=61.5)
    msg.goal_was_random = True
    msg.executed = MotorCommand(rotation_deg=-136.0, distance_mm=60.75)
    msg.predicted_vector = make_vector(0.5)
    msg.observed_vector = make_vector(1.5)
    msg.object_present = True
    msg.encoder_name = 'efficientnet'
    msg.competence = 0.8125
    msg.region_id = 17
    msg.category_id = -1
    msg.learning_progress = 0.03125
    msg.region_count = 9
    msg.status = Turn.STATUS_PERCEPTION_TIMEOUT
    msg.status_message = 'perception: no answer after 3 retries (2.0 s each) — skipped'
    return msg


def make_frame(stamp, pose):
    """Return a small deterministic rgb8 frame whose pixels depend on the pose."""
    y, x = np.mgrid[0:FRAME_HEIGHT, 0:FRAME_WIDTH]
    shade = int(abs(pose.heading_deg)) % 256
    rgb = np.stack([x * 8, y * 10, np.full_like(x, shade)], axis=-1).astype(np.uint8)
    frame = Image()
    frame.header.stamp = stamp
    frame.header.frame_id = 'cozmo_camera'
    frame.height = FRAME_HEIGHT
    frame.width = FRAME_WIDTH
    frame.encoding = 'rgb8'
    frame.is_bigendian = 0
    frame.step = FRAME_WIDTH * 3
    frame.data = rgb.tobytes()
    return frame


def tree_digest(msg):
    """Summarise a decoded InterestTree in plain JSON, enough to prove every field arrived."""
    return {
        'frame_id': msg.header.frame_id,
        'turn_index': msg.turn_index,
        'split_rule': msg.split_rule,
        'axis_names': list(msg.axis_names),
        'region_count': len(msg.regions),
        'region_ids': [r.id for r in msg.regions],
        'parent_ids': [r.parent_id for r in msg.regions],
        'leaf_ids': [r.id for r in msg.regions if r.is_leaf],
        'leaf_category_ids': [r.category_id for r in msg.regions if r.is_leaf],
        'split_axes': [r.split_axis for r in msg.regions],
        'lower_bounds': [list(r.lower_bounds) for r in msg.regions],
        'upper_bounds': [list(r.upper_bounds) for r in msg.regions],
        'point_total': sum(r.point_count for r in msg.regions if r.is_leaf),
        'point_turn_indices': [list(r.point_turn_indices) for r in msg.regions],
        'max_leaf_progress': max((r.max_leaf_progress for r in msg.regions), default=0.0),
    }


def _duration(seconds):
    nanos = int(round(seconds * 1e9))
    return Duration(sec=nanos // 1_000_000_000, nanosec=nanos % 1_000_000_000)


class Peer(Node):
    """One node serving every requested role."""

    def __init__(self, roles):
        """Create the publishers, subscriptions, services and action server of ``roles``."""
        super().__init__('dds_peer')
        self._group = ReentrantCallbackGroup()
        if 'turn' in roles:
            self._turn_pub = self.create_publisher(Turn, TURN_TOPIC, LATCHED_QOS)
            self._turn_pub.publish(make_turn())
        if 'echo' in roles:
            self._digest_pub = self.create_publisher(String, DIGEST_TOPIC, LATCHED_QOS)
            self.create_subscription(InterestTree, TREE_TOPIC, self._on_tree, LATCHED_QOS)
        if 'classify' in roles:
            self.create_service(Classify, CLASSIFY_SERVICE, self._classify,
                                callback_group=self._group)
        if 'label' in roles:
            self.create_service(LabelCategory, LABEL_SERVICE, self._label,
                                callback_group=self._group)
        if 'motion' in roles:
            self._motion = ActionServer(
                self, ExecuteMotion, MOTION_ACTION, self._execute_motion,
                goal_callback=self._motion_goal, cancel_callback=self._motion_cancel,
                callback_group=self._group)

    def _on_tree(self, msg):
        self._digest_pub.publish(String(data=json.dumps(tree_digest(msg), sort_keys=True)))

    def _classify(self, request, response):
        vector = np.asarray(request.observation.sensory_vector, dtype=np.float64)
        if vector.size == 0:
            response.success = False
            response.message = 'empty sensory_vector'
            return response
        if not np.all(np.isfinite(vector)):
            response.success = False
            response.message = 'sensory_vector contains NaN or inf'
            return response
        # Deterministic stand-in for WAC: the first few entries score the categories.
        scores = vector[:len(KNOWN_CATEGORY_IDS)]
        probs = np.exp(scores - scores.max())
        probs /= probs.sum()
        ranked = np.argsort(-probs, kind='stable')
        prediction = response.prediction
        prediction.header = request.observation.header
        prediction.category_id = int(ranked[0])
        prediction.word = WORDS.get(int(ranked[0]), '')
        prediction.confidence = float(probs[ranked[0]])
        prediction.ranked_category_ids = [int(c) for c in ranked]
        prediction.ranked_confidences = [float(probs[c]) for c in ranked]
        response.success = True
        return response

    def _label(self, request, response):
        word = request.word
        response.category_id = -1
        if not word or not word.isprintable() or len(word) > 64:
            response.success = False
            response.message = 'word must be printable, 1 to 64 characters'
            return response
        category_id = request.category_id
        if category_id == -1:
            vector = request.observation.sensory_vector
            if len(vector) == 0:
                response.success = False
                response.message = 'category_id is -1 and the observation has no sensory_vector'
                return response
            category_id = int(np.argmax(vector[:len(KNOWN_CATEGORY_IDS)]))
        if category_id not in KNOWN_CATEGORY_IDS:
            response.success = False
            response.message = f'unknown category id {category_id}'
            return response
        response.success = True
        response.category_id = category_id
        return response

    def _motion_goal(self, goal):
        command = goal.command
        ok = (math.isfinite(command.rotation_deg) and math.isfinite(command.distance_mm)
              and abs(command.rotation_deg) <= MAX_ROTATION_DEG
              and abs(command.distance_mm) <= MAX_DISTANCE_MM)
        return GoalResponse.ACCEPT if ok else GoalResponse.REJECT

    def _motion_cancel(self, goal_handle):
        return CancelResponse.ACCEPT

    def _execute_motion(self, goal_handle):
        command = goal_handle.request.command
        allowance = goal_handle.request.time_allowance
        allowance_s = allowance.sec + allowance.nanosec * 1e-9 or 30.0
        start = time.monotonic()
        result = ExecuteMotion.Result()
        progress = {'rotated': 0.0, 'driven': 0.0}
        turn_s = abs(command.rotation_deg) / TURN_SPEED_DPS
        drive_s = abs(command.distance_mm) / DRIVE_SPEED_MMPS

        def run_phase(phase, duration_s, rotate_deg=0.0, drive_mm=0.0):
            """Simulate one phase with feedback; return an error code, ERROR_NONE when done."""
            base = dict(progress)
            phase_start = time.monotonic()
            while True:
                fraction = min(1.0, (time.monotonic() - phase_start) / duration_s
                               if duration_s > 0 else 1.0)
                progress['rotated'] = base['rotated'] + fraction * rotate_deg
                progress['driven'] = base['driven'] + fraction * drive_mm
                goal_handle.publish_feedback(ExecuteMotion.Feedback(
                    phase=phase, rotated_deg=progress['rotated'],
                    driven_mm=progress['driven'], phase_fraction=fraction))
                if fraction >= 1.0:
                    return ExecuteMotion.Result.ERROR_NONE
                if goal_handle.is_cancel_requested:
                    return ExecuteMotion.Result.ERROR_CANCELED
                if time.monotonic() - start > allowance_s:
                    return ExecuteMotion.Result.ERROR_TIMEOUT
                time.sleep(FEEDBACK_PERIOD_S)

        phases = [(ExecuteMotion.Feedback.PHASE_TURNING, turn_s, command.rotation_deg, 0.0),
                  (ExecuteMotion.Feedback.PHASE_DRIVING, drive_s, 0.0, command.distance_mm),
                  (ExecuteMotion.Feedback.PHASE_CAPTURING, CAPTURE_S, 0.0, 0.0)]
        if goal_handle.request.return_to_centre:
            phases.append((ExecuteMotion.Feedback.PHASE_RETURNING, drive_s + turn_s,
                           -command.rotation_deg, -command.distance_mm))
        for phase, duration_s, rotate_deg, drive_mm in phases:
            error = run_phase(phase, duration_s, rotate_deg, drive_mm)
            if phase == ExecuteMotion.Feedback.PHASE_CAPTURING and error == 0:
                heading = math.radians(command.rotation_deg)
                result.capture_pose = RobotPose(
                    x_mm=command.distance_mm * math.cos(heading),
                    y_mm=command.distance_mm * math.sin(heading),
                    heading_deg=command.rotation_deg)
                result.final_pose = result.capture_pose
                result.frame = make_frame(self.get_clock().now().to_msg(), result.capture_pose)
            if error != ExecuteMotion.Result.ERROR_NONE:
                result.error_code = error
                result.frame = Image()
                result.executed = MotorCommand(rotation_deg=progress['rotated'],
                                               distance_mm=progress['driven'])
                result.total_elapsed_time = _duration(time.monotonic() - start)
                if error == ExecuteMotion.Result.ERROR_CANCELED:
                    result.error_msg = 'cancelled by the client'
                    goal_handle.canceled()
                else:
                    result.error_msg = f'time_allowance of {allowance_s:.3f} s exceeded'
                    goal_handle.abort()
                return result
        if goal_handle.request.return_to_centre:
            result.final_pose = RobotPose()
        result.executed = MotorCommand(rotation_deg=command.rotation_deg,
                                       distance_mm=command.distance_mm)
        result.error_code = ExecuteMotion.Result.ERROR_NONE
        result.total_elapsed_time = _duration(time.monotonic() - start)
        goal_handle.succeed()
        return result


def _watch_parent(parent_pid, deadline, stop):
    """Set ``stop`` when the parent goes away or the lifetime is over."""
    while time.monotonic() < deadline and os.getppid() == parent_pid:
        time.sleep(0.2)
    stop.set()


def main(argv=None):
    """Parse the roles, serve them until told to stop, and return the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--roles', default=','.join(ROLES),
                        help='comma-separated subset of ' + ','.join(ROLES))
    parser.add_argument('--lifetime-s', type=float, default=120.0,
                        help='exit after this many seconds even if nobody stops the peer')
    args = parser.parse_args(argv)
    roles = {r for r in args.roles.split(',') if r}
    unknown = roles - set(ROLES)
    if unknown:
        parser.error(f'unknown roles: {sorted(unknown)}')

    rclpy.init()
    node = Peer(roles)
    executor = MultiThreadedExecutor(num_threads=4)
    executor.add_node(node)
    stop = threading.Event()
    threading.Thread(target=_watch_parent,
                     args=(os.getppid(), time.monotonic() + args.lifetime_s, stop),
                     daemon=True).start()
    print('READY', flush=True)
    try:
        # Not executor.spin(): rclpy's SIGTERM handler shuts the context down from its own
        # thread without waking a wait with no timeout, so spin() can block forever
        # (about 1 in 12 here). A bounded wait sees the shut-down context within 0.2 s.
        while rclpy.ok() and not stop.is_set():
            executor.spin_once(timeout_sec=0.2)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
