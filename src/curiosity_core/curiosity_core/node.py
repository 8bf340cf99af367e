# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `curiosity` node: the IAC loop over ROS 2 (live mode) or its check from a bag (replay mode).

Live: each turn the agent (curiosity_core.agent) samples a goal and predicts; the node sends it
to the bridge's ExecuteMotion action (/cozmo/execute_motion), asks perception's Perceive service
(/perception/perceive) for the observation of the returned frame, lets the agent learn, and
publishes the Turn (/curiosity/turn) and the tree snapshot (/curiosity/interest_tree). A time-out
is retried `retries` times, then the turn is marked failed (Turn.STATUS_*) and the loop goes on;
the model lives here, so a bridge or perception crash loses nothing learned so far.

Each turn it also publishes the observation (/curiosity/observation, frame not attached) and
the captured frame (/curiosity/frame), both stamped with the turn's stamp, for the recorder.
With `resume_from` (a run's bag folder) it first re-derives the run's state from the recorded
turns (curiosity_core.resume) and then goes on for `turns` more turns.

Replay: the node learns from recorded turns (replay_turn_topic, e.g. a played bag's
/curiosity/turn) and compares its regions with the recorded snapshots (replay_tree_topic),
logging each verdict and publishing its own tree on /curiosity/replay/interest_tree.

The turn loop runs in a thread of its own and waits on futures that the spinning executor
completes, so callbacks (the pose, action and service responses) are never blocked.
"""

import gc
import signal
import sys
import threading
import time

from curiosity_core.action_client import ActionClient
from curiosity_core.agent import InvalidObservation, warm_up
from curiosity_core.competence import COMPETENCES
from curiosity_core.config import AgentConfig
from curiosity_core.presets import PRESET_NAMES, preset_config
from curiosity_core.qos import (TREE_PUBLISHER_QOS, TREE_QOS, TURN_DATA_QOS,
                                TURN_PUBLISHER_QOS, TURN_QOS)
from curiosity_core.replay import region_dict, ReplayChecker
from curiosity_core.split_rules import SPLIT_RULES
from curiosity_msgs.action import ExecuteMotion
from curiosity_msgs.msg import InterestTree, MotorCommand, Observation, Region, RobotPose, Turn
from curiosity_msgs.srv import Perceive
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
import rclpy
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import Image

MODES = ('live', 'replay')
ACTION_NAME = '/cozmo/execute_motion'
FRAME_ID = 'cozmo_camera'
SERVICE_NAME = '/perception/perceive'


def _floats(low, high):
    return [FloatingPointRange(from_value=low, to_value=high)]


def _ints(low, high):
    return [IntegerRange(from_value=low, to_value=high, step=1)]


class TurnFailed(Exception):
    """A turn could not be completed; carries the Turn status and a message."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


class CuriosityNode(Node):
    """Drives the IAC loop (live) or checks a recording (replay)."""

    def __init__(self):
        super().__init__('curiosity')
        self._declare_parameters()
        p = {name: self.get_parameter(name).value for name in self._parameter_names}
        self.preset = p['preset']
        self.mode = p['mode']
        if self.mode not in MODES:
            raise ValueError(f"parameter 'mode' is '{self.mode}'; expected one of {MODES}")
        self.config = self._config(p)
        self.seed = p['seed']
        self.turns = p['turns']
        self.retries = p['retries']
        self.action_timeout = p['action_timeout_s']
        self.service_timeout = p['service_timeout_s']
        self.return_to_centre = p['return_to_centre']
        self.resume_from = p['resume_from']
        self.failed = 0
        self._stop = threading.Event()
        self._seen_bridge = False
        self._pose_subscription = self.create_subscription(
            RobotPose, '/cozmo/pose', self._on_pose, 10)
        seconds = warm_up()
        if seconds > 1.0:
            self.get_logger().info(f"compiled the core's kernels in {seconds:.1f} s (numba; "
                                   'cached for the next runs)')
        if self.mode == 'live':
            self._start_live()
        else:
            self._start_replay(p['replay_turn_topic'], p['replay_tree_topic'])

    # -- parameters -------------------------------------------------------------------------

    def _declare_parameters(self):
        defaults = AgentConfig()
        specs = [
            ('preset', 'experiment2', 'experiment preset of the paper (competence, split rule): '
             + ', '.join(PRESET_NAMES), {}),
            ('mode', 'live', "'live' drives the robot; 'replay' rebuilds from recorded turns",
             {}),
            ('turns', 300, 'number of turns of a live run (0: run until stopped)',
             {'integer_range': _ints(0, 10**7)}),
            ('seed', 0, 'the one seed every random choice of the run flows from',
             {'integer_range': _ints(0, 2**31 - 1)}),
            ('rotation_bounds_deg', [-180.0, 180.0], 'motor bounds of the rotation, [min, max]'
             ' degrees', {}),
            ('distance_bounds_mm', [-80.0, 80.0], 'motor bounds of the straight travel, [min, '
             'max] millimetres', {}),
            ('max_points_per_region', defaults.max_points_per_region,
             'a region holding this many points splits when the next one arrives',
             {'integer_range': _ints(2, 100000)}),
            ('max_depth', defaults.max_depth, 'regions at this depth never split',
             {'integer_range': _ints(0, 64)}),
            ('epsilon', defaults.epsilon, 'probability of sampling a random region at each turn',
             {'floating_point_range': _floats(0.0, 1.0)}),
            ('progress_window', defaults.progress_window,
             'number of latest competences a region\'s learning progress is taken over '
             '(< max_points_per_region)', {'integer_range': _ints(2, 100000)}),
            ('split_rule', '', "split rule, one of {}; '' = the preset's".format(
                ', '.join(SPLIT_RULES)), {}),
            ('competence', '', "competence, one of {}; '' = the preset's".format(
                ', '.join(COMPETENCES)), {}),
            ('k', defaults.k, 'LWLR: number of nearest motor commands',
             {'integer_range': _ints(1, 1000)}),
            ('sigma', defaults.sigma, 'LWLR: Gaussian kernel width, in motor units',
             {'floating_point_range': _floats(1e-6, 1e6)}),
            ('sensory_dim', -1, "sensory vector length; 0 = the first observation's; -1 = the "
             "preset's", {'integer_range': _ints(-1, 100000)}),
            ('action_timeout_s', 60.0, 'seconds to wait for the motion action (per try)',
             {'floating_point_range': _floats(0.1, 3600.0)}),
            ('service_timeout_s', 10.0, 'seconds to wait for perception (per try)',
             {'floating_point_range': _floats(0.1, 3600.0)}),
            ('retries', 1, 'tries after a time-out before the turn is marked failed',
             {'integer_range': _ints(0, 100)}),
            ('return_to_centre', True, 'ask the bridge to return to the centre after capture',
             {}),
            ('resume_from', '', "live: a run's bag folder (bags/<run-id>) to rebuild the state "
             "from and go on for 'turns' more turns; '' = a fresh run", {}),
            ('replay_turn_topic', '/curiosity/turn', 'replay: topic of the recorded turns', {}),
            ('replay_tree_topic', '/curiosity/interest_tree',
             'replay: topic of the recorded interest-tree snapshots', {}),
        ]
        self._parameter_names = []
        for name, default, description, extra in specs:
            self.declare_parameter(name, default, ParameterDescriptor(
                description=description, read_only=True, **extra))
            self._parameter_names.append(name)

    def _config(self, p):
        overrides = {}
        for name in ('max_points_per_region', 'max_depth', 'epsilon', 'progress_window', 'k',
                     'sigma'):
            overrides[name] = p[name]
        for name in ('split_rule', 'competence'):
            if p[name]:
                overrides[name] = p[name]
        if p['sensory_dim'] >= 0:
            overrides['sensory_dim'] = p['sensory_dim']
        bounds = []
        for name in ('rotation_bounds_deg', 'distance_bounds_mm'):
            pair = list(p[name])
            if len(pair) != 2 or not pair[0] < pair[1]:
                raise ValueError(f"parameter '{name}' is {pair}; expected [min, max], "
                                 'min < max')
            bounds.append(pair)
        overrides['motor_low'] = (float(bounds[0][0]), float(bounds[1][0]))
        overrides['motor_high'] = (float(bounds[0][1]), float(bounds[1][1]))
        return preset_config(p['preset'], **overrides)

    # -- messages -----------------------------------------------------------------------------

    def _tree_message(self, agent, turn_index):
        tree = InterestTree(turn_index=turn_index, split_rule=self.config.split_rule,
                            max_points_per_region=self.config.max_points_per_region,
                            max_depth=self.config.max_depth,
                            progress_window=self.config.progress_window,
                            axis_names=list(self.config.axis_names),
                            regions=[Region(**r) for r in agent.regions()])
        tree.header.stamp = self.get_clock().now().to_msg()
        return tree

    def _on_pose(self, pose):
        if not self._seen_bridge:
            self._seen_bridge = True
            self.get_logger().info(
                f'bridge is up: robot at ({pose.x_mm:.0f} mm, {pose.y_mm:.0f} mm), '
                f'heading {pose.heading_deg:.1f} deg')

    # -- live ---------------------------------------------------------------------------------

    def _start_live(self):
        from curiosity_core.agent import CuriosityAgent
        resumed = ''
        if self.resume_from:
            self.agent, resumed = self._resume(self.resume_from)
        else:
            self.agent = CuriosityAgent(self.config, self.seed)
        self._turn_publisher = self.create_publisher(Turn, '/curiosity/turn',
                                                     TURN_PUBLISHER_QOS)
        self._tree_publisher = self.create_publisher(
            InterestTree, '/curiosity/interest_tree', TREE_PUBLISHER_QOS)
        self._observation_publisher = self.create_publisher(
            Observation, '/curiosity/observation', TURN_DATA_QOS)
        self._frame_publisher = self.create_publisher(Image, '/curiosity/frame', TURN_DATA_QOS)
        self._tree_publisher.publish(self._tree_message(self.agent, max(0, self.agent.turns - 1)))
        if resumed:
            self.get_logger().info(resumed)
        self._motion = ActionClient(self, ExecuteMotion, ACTION_NAME)
        self._perceive = self.create_client(Perceive, SERVICE_NAME)
        self.get_logger().info(
            f"curiosity up, preset '{self.preset}', seed {self.seed}, mode 'live': "
            f'{self.config.split_rule} split, {self.config.competence} competence; '
            'published the interest tree at turn 0; waiting for the bridge on /cozmo/pose and '
            f'{ACTION_NAME}')
        self._loop = threading.Thread(target=self._run_live, name='curiosity-loop',
                                      daemon=True)
        self._loop.start()

    def _resume(self, bag_dir):
        from curiosity_core.bag_reader import lineage
        from curiosity_core.recovery import BagError
        from curiosity_core.resume import rederive
        try:
            chain = lineage(bag_dir)
            turns = [turn for run in chain for turn in run.turns()]
        except BagError as error:
            raise ValueError(f"parameter 'resume_from': {error}") from None
        recorded = {int(t.seed) for t in turns}
        if recorded and recorded != {self.seed}:
            raise ValueError(f"parameter 'resume_from': {bag_dir} was recorded with seed "
                             f'{sorted(recorded)}; this node has seed {self.seed} (pass -p '
                             f'seed:={min(recorded)})')
        agent = rederive(self.config, self.seed, turns, where=str(bag_dir))
        return agent, (f'resuming run {chain[-1].run_id}: re-derived {agent.turns} turns '
                       f'({agent.learned} learned, {len(agent.tree.leaves)} categories) from '
                       f'{len(chain)} bag(s); going on for {self.turns} more turns')

    def destroy_node(self):
        """Stop the loop and release the action client before the node."""
        self.stop()
        motion = getattr(self, '_motion', None)
        if motion is not None:
            # rclpy's ActionClient keeps a rosout sublogger ('curiosity.action_client') until
            # its logger object is collected; while it lives, the plain 'curiosity' logger still
            # routes to the node's dead rosout publisher and the last log line fails.
            motion.destroy()
            self._motion = None
            del motion
            gc.collect()
        return super().destroy_node()

    def stop(self):
        """End the turn loop (it polls the stop flag at least every 0.2 s)."""
        self._stop.set()
        loop = getattr(self, '_loop', None)
        if loop is not None:
            loop.join(timeout=5.0)

    def _wait(self, future, timeout):
        done = threading.Event()
        future.add_done_callback(lambda _: done.set())
        deadline = timeout
        while not self._stop.is_set() and deadline > 0:
            if done.wait(min(0.2, deadline)):
                return True
            deadline -= 0.2
        return done.is_set()

    def _wait_for_peers(self):
        for what, ready in ((f'the bridge action {ACTION_NAME}', self._motion.server_is_ready),
                            (f'the perception service {SERVICE_NAME}',
                             self._perceive.service_is_ready)):
            waited = 0.0
            while not ready():
                if self._stop.wait(0.5):
                    return False
                if waited % 10.0 == 0.0:
                    self.get_logger().info(f'waiting for {what}')
                waited += 0.5
        self.get_logger().info(f'{ACTION_NAME} and {SERVICE_NAME} are up: starting the loop')
        return True

    def _run_live(self):
        try:
            if not self._wait_for_peers():
                return
            turn = 0
            while not self._stop.is_set() and (self.turns == 0 or turn < self.turns):
                self._one_turn()
                turn += 1
            if not self._stop.is_set():
                self.get_logger().info(
                    f'{turn} turns done ({self.failed} failed), '
                    f'{len(self.agent.tree.leaves)} categories')
        except Exception as error:  # noqa: B902 - a shutdown mid-wait must not print a trace
            if not self._stop.is_set() and rclpy.ok():
                self.get_logger().error(f'turn loop stopped: {error!r}')

    def _execute(self, goal):
        request = ExecuteMotion.Goal(command=MotorCommand(rotation_deg=float(goal[0]),
                                                          distance_mm=float(goal[1])),
                                     return_to_centre=self.return_to_centre)
        request.time_allowance = Duration(seconds=self.action_timeout).to_msg()
        unaccepted = 0
        for attempt in range(self.retries + 1):
            sent = self._motion.send_goal_async(request)
            if not self._wait(sent, self.service_timeout):
                unaccepted += 1
                continue
            handle = sent.result()
            if not handle.accepted:
                raise TurnFailed(Turn.STATUS_MOTION_FAILED, 'the bridge rejected the goal')
            result = handle.get_result_async()
            if not self._wait(result, self.action_timeout):
                handle.cancel_goal_async()
                continue
            answer = result.result().result
            if answer.error_code != ExecuteMotion.Result.ERROR_NONE:
                raise TurnFailed(Turn.STATUS_MOTION_FAILED,
                                 f'bridge error {answer.error_code}: {answer.error_msg}')
            return answer
        # Say which wait ran out: the goal's acceptance (service_timeout_s) or its result.
        tries = self.retries + 1
        if unaccepted == tries:
            reason = f'the bridge did not accept the goal within {self.service_timeout:g} s'
        elif unaccepted:
            reason = (f'no motion result within {self.action_timeout:g} s '
                      f'({unaccepted} goals not accepted within {self.service_timeout:g} s)')
        else:
            reason = f'no motion result within {self.action_timeout:g} s'
        raise TurnFailed(Turn.STATUS_MOTION_TIMEOUT, f'{reason} ({tries} tries)')

    def _observe(self, frame):
        for attempt in range(self.retries + 1):
            future = self._perceive.call_async(Perceive.Request(frame=frame, attach_frame=False))
            if not self._wait(future, self.service_timeout):
                continue
            response = future.result()
            if not response.success:
                raise TurnFailed(Turn.STATUS_PERCEPTION_FAILED,
                                 f'perception failed: {response.message}')
            return response.observation
        raise TurnFailed(Turn.STATUS_PERCEPTION_TIMEOUT,
                         f'no observation within {self.service_timeout:g} s '
                         f'({self.retries + 1} tries)')

    def _one_turn(self):
        started = time.monotonic()
        proposal = self.agent.propose()
        propose_time = time.monotonic() - started
        turn = Turn(index=proposal.turn_index, seed=self.seed,
                    goal=MotorCommand(rotation_deg=float(proposal.goal[0]),
                                      distance_mm=float(proposal.goal[1])),
                    goal_was_random=proposal.was_random, region_id=proposal.region_id,
                    category_id=proposal.category_id, status=Turn.STATUS_OK)
        if proposal.prediction is not None:
            turn.predicted_vector = proposal.prediction.tolist()
        result = observation = None
        started = time.monotonic()
        try:
            result = self._execute(proposal.goal)
            turn.motion_time_s = time.monotonic() - started
            turn.executed = result.executed
            turn.capture_pose = result.capture_pose
            turn.frame_index = result.frame_index
            started = time.monotonic()
            observation = self._observe(result.frame)
            turn.perception_time_s = time.monotonic() - started
            started = time.monotonic()
            turn.object_present = observation.object_present
            turn.encoder_name = observation.encoder_name
            turn.observed_vector = list(observation.sensory_vector)
            try:
                outcome = self.agent.observe(proposal, observation.sensory_vector)
            except InvalidObservation as error:
                raise TurnFailed(Turn.STATUS_INVALID_OBSERVATION, str(error)) from None
            turn.predicted_vector = outcome.prediction.tolist()
            turn.competence = outcome.competence
            turn.learning_progress = outcome.learning_progress
            turn.model_time_s = propose_time + time.monotonic() - started
        except TurnFailed as failure:
            if self._stop.is_set():
                return
            self.failed += 1
            turn.status = failure.status
            turn.status_message = str(failure)
            self.get_logger().warning(f'turn {proposal.turn_index} failed: {failure} '
                                      f'({self.failed} failed so far)')
        turn.region_count = len(self.agent.tree.leaves)
        turn.header.stamp = self.get_clock().now().to_msg()
        if result is not None:
            # The turn's data carry its stamp, so the recorder's topics pair up by stamp.
            result.frame.header.stamp = turn.header.stamp
            result.frame.header.frame_id = FRAME_ID
            self._frame_publisher.publish(result.frame)
        if observation is not None:
            observation.header.stamp = turn.header.stamp
            observation.frame_index = observation.frame_index or result.frame_index
            self._observation_publisher.publish(observation)
        self._turn_publisher.publish(turn)
        self._tree_publisher.publish(self._tree_message(self.agent, proposal.turn_index))

    # -- replay -------------------------------------------------------------------------------

    def _start_replay(self, turn_topic, tree_topic):
        self.checker = ReplayChecker(self.config, self.seed)
        self._tree_publisher = self.create_publisher(
            InterestTree, '/curiosity/replay/interest_tree', TREE_QOS)
        self._turns = self.create_subscription(Turn, turn_topic, self._on_recorded_turn,
                                               TURN_QOS)
        self._trees = self.create_subscription(InterestTree, tree_topic,
                                               self._on_recorded_tree, TREE_QOS)
        self.get_logger().info(
            f"curiosity up, preset '{self.preset}', seed {self.seed}, mode 'replay': "
            f'rebuilding from {turn_topic}, checking against {tree_topic}')

    def _on_recorded_turn(self, turn):
        checks = self.checker.on_turn(turn.index, turn.status == Turn.STATUS_OK,
                                      [turn.goal.rotation_deg, turn.goal.distance_mm],
                                      list(turn.predicted_vector), list(turn.observed_vector),
                                      turn.competence)
        if self.checker.refused and self.checker.refused[-1][0] == turn.index:
            self.get_logger().warning(f'replay: turn {turn.index} refused: '
                                      f'{self.checker.refused[-1][1]}')
        self._report(checks)

    def _on_recorded_tree(self, tree):
        mismatch = [f'{name} {mine} recorded {theirs}' for name, mine, theirs in (
            ('split_rule', self.config.split_rule, tree.split_rule),
            ('max_points_per_region', self.config.max_points_per_region,
             tree.max_points_per_region),
            ('progress_window', self.config.progress_window, tree.progress_window))
            if mine != theirs]
        if mismatch:
            self.get_logger().warning('replay: parameters differ from the recording: '
                                      + '; '.join(mismatch))
        self._report(self.checker.on_snapshot(tree.turn_index,
                                              [region_dict(r) for r in tree.regions]))

    def _report(self, checks):
        for check in checks:
            if check.matches:
                self.get_logger().info(f'replay: regions at turn {check.turn_index} match '
                                       f'({check.regions} regions)')
            else:
                self.get_logger().warning(
                    f'replay: regions at turn {check.turn_index} differ: '
                    + '; '.join(check.problems[:3]))
        if checks:
            self._tree_publisher.publish(self._tree_message(self.checker.agent,
                                                            checks[-1].turn_index))

    def summary(self):
        """Return a one-line account of the run, for the shutdown log."""
        if self.mode == 'live':
            return f'{self.agent.turns} turns, {self.failed} failed'
        matched = sum(check.matches for check in self.checker.checks)
        return (f'replay: {len(self.checker.processed)} turns, {matched}/'
                f'{len(self.checker.checks)} snapshots match, '
                f'{len(self.checker.pending)} not compared')


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    # The signals only set a flag that the loop polls: rclpy's own handler raises
    # KeyboardInterrupt wherever the main thread is, and inside a take it becomes a
    # RuntimeError and exit code 1 (seen in CI; ros/joint_state_publisher#117).
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    asked_to_stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: asked_to_stop.set())
    node = None
    try:
        node = CuriosityNode()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while rclpy.ok() and not asked_to_stop.is_set():
            executor.spin_once(timeout_sec=0.1)
    except ExternalShutdownException:
        pass
    except ValueError as error:
        print(f'curiosity: {error}', file=sys.stderr)
        return 2
    finally:
        if node is not None:
            node.stop()
            summary = node.summary()
            node.destroy_node()
            # The node is destroyed: log through the plain logger, not its rosout publisher.
            rclpy.logging.get_logger('curiosity').info(f'curiosity shutting down ({summary})')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
