# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Stand-ins for the curiosity node's peers, for the cross-process tests (test/test_curiosity_*).

    python fake_peers.py robot --record turns.jsonl [--dim 8] [--drop-goal N] [--nan N] ...
    python fake_peers.py play turns.jsonl

robot: a fake bridge (ExecuteMotion on /cozmo/execute_motion, /cozmo/pose at the centre) and a
fake perception (Perceive on /perception/perceive) in one process, plus a recorder that writes
every /curiosity/turn, /curiosity/interest_tree and /curiosity/interest_tree_update it hears,
serialised, one JSON line each.
The frame returned by the bridge carries the goal's rotation in header.frame_id; perception
turns it into a vector: a fixed 'cat' prototype near +55 deg, -1s (nothing seen) elsewhere.
--drop-goal N leaves the Nth goal unanswered (a time-out), --empty-result N aborts the Nth with
an empty result and no error (as rclpy answers for a goal it does not know), --nan N gives the
Nth observation a NaN, --fail-perception N makes the Nth perception answer success false (all
1-based).

play: publishes a recorded file's messages again, in order, as a bag player would.
"""

import argparse
import base64
import json
import signal
import sys
import threading
import time

from curiosity_msgs.action import ExecuteMotion
from curiosity_msgs.msg import InterestTree, InterestTreeUpdate, Observation, RobotPose, Turn
from curiosity_msgs.srv import Perceive
import rclpy
from rclpy.action import ActionServer
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future

TURN_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
TREE_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)
TYPES = {'turn': Turn, 'tree': InterestTree, 'update': InterestTreeUpdate}


class FakeRobot(Node):
    """Bridge + perception + recorder."""

    def __init__(self, args):
        super().__init__('fake_robot')
        self.args = args
        self.goals = 0
        self.perceptions = 0
        self.lock = threading.Lock()
        self.out = open(args.record, 'w') if args.record else None
        self.pose = self.create_publisher(RobotPose, '/cozmo/pose', 10)
        self.create_timer(0.2, lambda: self.pose.publish(RobotPose()))
        self.action = ActionServer(self, ExecuteMotion, '/cozmo/execute_motion',
                                   self._execute)
        self.service = self.create_service(Perceive, '/perception/perceive', self._perceive)
        self.create_subscription(Turn, '/curiosity/turn', lambda m: self._record('turn', m),
                                 TURN_QOS)
        self.create_subscription(InterestTree, '/curiosity/interest_tree',
                                 lambda m: self._record('tree', m), TREE_QOS)
        self.create_subscription(InterestTreeUpdate, '/curiosity/interest_tree_update',
                                 lambda m: self._record('update', m), TURN_QOS)
        self.get_logger().info('fake robot up')

    def _record(self, kind, message):
        if self.out is None:
            return
        with self.lock:
            self.out.write(json.dumps({
                'kind': kind,
                'data': base64.b64encode(serialize_message(message)).decode()}) + '\n')
            self.out.flush()

    async def _execute(self, handle):
        with self.lock:
            self.goals += 1
            number = self.goals
        if number == self.args.drop_goal:
            await self._later(self.args.drop_seconds)   # longer than the node's time-out
        result = ExecuteMotion.Result(error_code=ExecuteMotion.Result.ERROR_NONE)
        if number == self.args.empty_result:
            handle.abort()
            return result
        result.executed = handle.request.command
        result.frame.header.frame_id = repr(handle.request.command.rotation_deg)
        result.frame.width, result.frame.height, result.frame.encoding = 4, 3, 'rgb8'
        result.frame.step = 12
        result.frame.data = bytes(36)
        handle.succeed()
        return result

    def _later(self, seconds):
        # A future done after `seconds`, from a one-shot timer: the dropped goal waits without
        # holding the (single) executor thread, so every other goal is answered at once.
        future = Future()

        def fire():
            timer.cancel()
            self.destroy_timer(timer)
            future.set_result(None)
        timer = self.create_timer(seconds, fire)
        return future

    def _perceive(self, request, response):
        with self.lock:
            self.perceptions += 1
            number = self.perceptions
        if number == self.args.fail_perception:
            response.success, response.message = False, 'empty image'
            return response
        rotation = float(request.frame.header.frame_id)
        dim = self.args.dim
        seen = abs(rotation - 55.0) < 40.0
        vector = [0.5 + 0.1 * i for i in range(dim)] if seen else [-1.0] * dim
        if number == self.args.nan:
            vector[1] = float('nan')
        response.success = True
        response.observation = Observation(object_present=seen, sensory_vector=vector,
                                           encoder_name='fake', detector_name='fake')
        return response


class Player(Node):
    """Publishes recorded messages again, in order."""

    def __init__(self, path):
        super().__init__('fake_player')
        self.turns = self.create_publisher(Turn, '/curiosity/turn', TURN_QOS)
        self.trees = self.create_publisher(InterestTree, '/curiosity/interest_tree', TREE_QOS)
        self.updates = self.create_publisher(InterestTreeUpdate, '/curiosity/interest_tree_update',
                                             TURN_QOS)
        with open(path) as lines:
            self.messages = [json.loads(line) for line in lines if line.strip()]

    def play(self, wait_for_subscribers=20.0):
        deadline = time.monotonic() + wait_for_subscribers
        while (self.turns.get_subscription_count() == 0
               or self.trees.get_subscription_count() == 0) and time.monotonic() < deadline:
            time.sleep(0.1)
        for message in self.messages:
            kind = message['kind']
            decoded = deserialize_message(base64.b64decode(message['data']), TYPES[kind])
            {'turn': self.turns, 'tree': self.trees, 'update': self.updates}[kind].publish(decoded)
            time.sleep(0.02)
        self.get_logger().info(f'played {len(self.messages)} messages')


def main():
    """Run one role until Ctrl-C (robot) or the end of the file (play)."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('role', choices=('robot', 'play'))
    parser.add_argument('file', nargs='?')
    parser.add_argument('--record')
    parser.add_argument('--dim', type=int, default=8)
    parser.add_argument('--drop-goal', type=int, default=0)
    parser.add_argument('--drop-seconds', type=float, default=3.0)
    parser.add_argument('--nan', type=int, default=0)
    parser.add_argument('--empty-result', type=int, default=0)
    parser.add_argument('--fail-perception', type=int, default=0)
    args = parser.parse_args()
    # Ctrl-C is Python's KeyboardInterrupt here, not rclpy's handler: rclpy 7.1's spin() misses
    # a SIGINT now and then on a busy machine (5 of 20 beside a make test), and its handler can
    # shut the context down between rclpy.ok() and spin_once's timer (RCLError, exit 1). Set
    # explicitly: a process started in the background inherits SIGINT ignored.
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    node = None
    try:
        if args.role == 'robot':
            node = FakeRobot(args)
            while True:                     # a 0.2 s wait lets the KeyboardInterrupt in
                rclpy.spin_once(node, timeout_sec=0.2)
        else:
            node = Player(args.file)        # publishing needs no spinning
            node.play()
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
