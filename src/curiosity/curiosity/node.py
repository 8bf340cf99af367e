# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `curiosity` node: the IAC loop over ROS 2, driving the robot.

Each turn (curiosity_core.turn_loop) the agent samples a goal and predicts; the node sends it to
the bridge's ExecuteMotion action, asks perception's Perceive service for the observation of the
returned frame, lets the agent learn, and publishes the Turn and what the turn changed in the
interest tree (a full snapshot now and then: curiosity_common.tree_updates). It also
publishes the turn's observation (frame not attached) and captured frame, both stamped with the
turn's stamp, for the recorder. The model lives here, so a bridge or perception crash loses
nothing learned so far.

At start it decides the run's identity (RunInfo: run id, preset, seed, parameters, parent run)
and latches it on /curiosity/run_info, where a recorder finds it whenever it starts. With
`resume_from` (a run's bag folder) it first re-derives the run's state from the recorded turns
(curiosity_core.resume), puts the simulated robot where the last recorded turn left it
(/cozmo/set_pose; a real robot recentres instead), and then goes on for `turns` more turns.
Every goal carries its turn index, from which the simulator draws the motion's randomness, so
the resumed turns are those of the uninterrupted run. Before a motion is tried again (after a
time-out, e.g. a bridge that restarted) the robot is put back where the turn started.

After its `turns` (0: until stopped) the node ends by itself, exit code 0: it sets `done`, and
run_node stops it as on Ctrl-C (drain: the final snapshot, every subscriber's acknowledgement).
It logs one line every `log_every_n_turns` turns (progress_line).

The turn loop runs in a thread of its own and waits on futures that the spinning executor
completes, so callbacks (the pose, action and service responses) are never blocked.
"""

import gc
import json
import threading
import time

from action_msgs.msg import GoalStatus
from curiosity.messages import tree_message, tree_update_message, turn_message
from curiosity.parameters import agent_config, agent_specs, declare
from curiosity_common.discovery import discovery_settings, what_to_check
from curiosity_common.ros.action_client import ActionClient
from curiosity_common.ros.node_main import run_node
from curiosity_common.ros.parameters import float_range, int_range
from curiosity_common.ros.qos import (RUN_INFO_QOS, TREE_PUBLISHER_QOS, TURN_DATA_QOS,
                                      TURN_PUBLISHER_QOS)
from curiosity_common.run_id import check_run_id, make_run_id
from curiosity_common.slow_turns import SlowTurns
from curiosity_common.topics import (CAMERA_FRAME_ID, EXECUTE_MOTION_ACTION, FRAME_TOPIC,
                                     OBSERVATION_TOPIC, PERCEIVE_SERVICE, POSE_TOPIC,
                                     RECENTRE_ACTION, RUN_INFO_TOPIC, SET_POSE_SERVICE,
                                     TREE_TOPIC, TREE_UPDATE_TOPIC, TURN_TOPIC)
from curiosity_common.tree_updates import is_snapshot_turn
from curiosity_core.agent import CuriosityAgent, warm_up
from curiosity_core.turn_loop import (NoAnswer, NoResult, NotAccepted, Rejected, TurnFailed,
                                      TurnLoop)
from curiosity_msgs.action import ExecuteMotion, Recentre
from curiosity_msgs.msg import (InterestTree, InterestTreeUpdate, MotorCommand, Observation,
                                RobotPose, RunInfo, Turn)
from curiosity_msgs.srv import Perceive, SetPose
from rcl_interfaces.msg import ParameterDescriptor
import rclpy
from rclpy.duration import Duration
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.node import Node
from sensor_msgs.msg import Image

# How long, at shutdown, the turn data waits for its subscribers' acknowledgements.
ACK_TIMEOUT_S = 10.0
# What placing the robot (/cozmo/set_pose) came to.
PLACED, NOT_NOW, CANNOT = 'placed', 'not now', 'cannot'
GOAL_STATUS_NAMES = {GoalStatus.STATUS_UNKNOWN: 'unknown to the bridge',
                     GoalStatus.STATUS_ABORTED: 'aborted', GoalStatus.STATUS_CANCELED: 'canceled'}
# Turns in a row with no goal accepted, while the bridge is discovered, before saying so.
STUCK_LINK_TURNS = 3


def progress_line(count, turns, record):
    """Return the log line of a turn: count is its number in this run, from 1; turns 0 = open."""
    of = f'/{turns}' if turns else ''
    seen = 'object seen' if record.object_present else 'nothing seen'
    return (f'turn {count}{of}: goal ({record.goal[0]:.1f}\u00b0, {record.goal[1]:.0f} mm), '
            f'{seen}, category {record.category_id}, competence {record.competence:.3f}, '
            f'{record.region_count} categories')


class CuriosityNode(Node):
    """Drives the IAC loop: one turn after the other, until `turns` are done."""

    def __init__(self):
        super().__init__('curiosity')
        p = declare(self, agent_specs() + [
            ('mode', 'live', "'live' only: replay is its own node (ros2 run curiosity replay)",
             {}),
            ('turns', 300, 'number of turns of the run (0: run until stopped)',
             {'integer_range': int_range(0, 10**7)}),
            ('run_id', '', "the run's id, which names its bag folder; '' = "
             '<UTC time>_<preset>_s<seed>, decided at start', {}),
            ('action_timeout_s', 60.0, 'seconds to wait for the motion action (per try)',
             {'floating_point_range': float_range(0.1, 3600.0)}),
            ('service_timeout_s', 10.0, 'seconds to wait for perception (per try)',
             {'floating_point_range': float_range(0.1, 3600.0)}),
            ('retries', 1, 'tries after a time-out before the turn is marked failed',
             {'integer_range': int_range(0, 100)}),
            ('return_to_centre', True, 'ask the bridge to return to the centre after capture',
             {}),
            ('resume_from', '', "a run's bag folder (bags/<run-id>) to rebuild the state from "
             "and go on for 'turns' more turns; '' = a fresh run", {}),
        ])
        if p['mode'] != 'live':
            raise ValueError(f"parameter 'mode' is '{p['mode']}'; the curiosity node only "
                             'drives live runs: replay a bag with `ros2 run curiosity replay`')
        self.preset, self.seed, self.turns = p['preset'], p['seed'], p['turns']
        self.config = agent_config(p)
        if p['run_id']:
            check_run_id(p['run_id'])
        self.action_timeout = p['action_timeout_s']
        self.service_timeout = p['service_timeout_s']
        self.return_to_centre = p['return_to_centre']
        self._stop = threading.Event()
        self.done = threading.Event()       # set after the last turn: run_node then stops us
        # Not part of the run's identity (RunInfo), and may change while the node runs.
        self.declare_parameter('log_every_n_turns', 1, ParameterDescriptor(
            description='log a progress line every n-th turn (and after the last); 0 = none',
            integer_range=int_range(0, 10**7)))
        # A launch starts every node at once: without this, a wac whose start-up is slower than
        # the loop's misses the first turns (its turn subscription is volatile).
        self.declare_parameter('wait_for_turn_subscribers', 0, ParameterDescriptor(
            description='before the first turn, wait until /curiosity/turn has this many '
            'subscribers (e.g. 2: the recorder and wac); 0 = start at once',
            read_only=True, integer_range=int_range(0, 100)))
        self._seen_bridge = False
        self._pose_subscription = self.create_subscription(
            RobotPose, POSE_TOPIC, self._on_pose, 10)
        seconds = warm_up()
        if seconds > 1.0:
            self.get_logger().info(f"compiled the core's kernels in {seconds:.1f} s (numba; "
                                   'cached for the next runs)')
        resumed, parent_id = '', ''
        # Where the run's robot stands before the next turn: a fresh run's at the centre.
        self._resume_pose, pose = None, RobotPose()
        if p['resume_from']:
            self.agent, resumed, parent_id, pose = self._resume(p['resume_from'])
            self._resume_pose = pose
        else:
            self.agent = CuriosityAgent(self.config, self.seed)
        self.loop = TurnLoop(self.agent, self.seed, self._execute_once, self._perceive_once,
                             retries=p['retries'], action_timeout_s=self.action_timeout,
                             service_timeout_s=self.service_timeout,
                             stopping=self._stop.is_set, place=self._place, pose=pose)
        self.run_info = self._run_info(p, parent_id)
        self.create_publisher(RunInfo, RUN_INFO_TOPIC, RUN_INFO_QOS).publish(self.run_info)
        self._turn_publisher = self.create_publisher(Turn, TURN_TOPIC, TURN_PUBLISHER_QOS)
        # A full snapshot only now and then (curiosity_common.tree_updates): at turns 2^k - 1,
        # the last turn, and for a subscriber that matches late; every turn an update.
        self._snapshot_wanted = threading.Event()
        self._tree_publisher = self.create_publisher(
            InterestTree, TREE_TOPIC, TREE_PUBLISHER_QOS, event_callbacks=PublisherEventCallbacks(
                matched=self._on_tree_matched))
        self._update_publisher = self.create_publisher(InterestTreeUpdate, TREE_UPDATE_TOPIC,
                                                       TREE_PUBLISHER_QOS)
        self._observation_publisher = self.create_publisher(Observation, OBSERVATION_TOPIC,
                                                            TURN_DATA_QOS)
        self._frame_publisher = self.create_publisher(Image, FRAME_TOPIC, TURN_DATA_QOS)
        self._publish_snapshot(max(0, self.agent.turns - 1))
        if resumed:
            self.get_logger().info(resumed)
        self._motion = ActionClient(self, ExecuteMotion, EXECUTE_MOTION_ACTION)
        self._recentre = ActionClient(self, Recentre, RECENTRE_ACTION)
        self._perceive = self.create_client(Perceive, PERCEIVE_SERVICE)
        self._set_pose = self.create_client(SetPose, SET_POSE_SERVICE)
        self.get_logger().info(
            f"curiosity up, preset '{self.preset}', seed {self.seed}, run "
            f'{self.run_info.run_id}: {self.config.split_rule} split, '
            f'{self.config.competence} competence; published the interest tree at turn 0; '
            f'waiting for the bridge on {POSE_TOPIC} and {EXECUTE_MOTION_ACTION}')
        more = ' more' if resumed else ''
        self.get_logger().info(
            f'will run {self.turns}{more} turns and exit' if self.turns else
            'will run until stopped (turns 0): Ctrl-C ends the run')
        self._slow_turns = SlowTurns()
        self._published = 0
        self._bridge_gids, self.restarts, self._restart_note = None, 0, ''
        self._turn_index = -1
        self._thread = threading.Thread(target=self._run, name='curiosity-loop', daemon=True)
        self._thread.start()

    def _run_info(self, p, parent_id):
        info = RunInfo(run_id=p['run_id'] or make_run_id(self.preset, self.seed),
                       preset=self.preset, seed=self.seed, turns_requested=self.turns,
                       parameters_json=json.dumps(p, sort_keys=True),
                       parent_run_id=parent_id, parent_path=p['resume_from'],
                       messages_version=RunInfo.MESSAGES_VERSION)
        info.header.stamp = self.get_clock().now().to_msg()
        return info

    def _publish_snapshot(self, turn_index):
        self._tree_publisher.publish(tree_message(self.config, self.agent, turn_index,
                                                  self.get_clock().now().to_msg()))
        self._tree_mark = self.agent.tree_mark()
        self._snapshot_mark = self._tree_mark

    def _on_tree_matched(self, info):
        if info.current_count_change > 0:
            self._snapshot_wanted.set()   # the loop thread publishes it after its next turn

    def _on_pose(self, pose):
        if not self._seen_bridge:
            self._seen_bridge = True
            self.get_logger().info(
                f'bridge is up: robot at ({pose.x_mm:.0f} mm, {pose.y_mm:.0f} mm), '
                f'heading {pose.heading_deg:.1f} deg')

    def _resume(self, bag_dir):
        from curiosity_bag.bag_reader import BagError, lineage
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
        # The last turn's final pose: a bag of messages version 3 or older has none.
        last = max(turns, key=lambda turn: int(turn.index)) if turns else None
        pose = RobotPose() if last is None else getattr(last, 'final_pose', None)
        if pose is not None:
            pose = RobotPose(x_mm=float(pose.x_mm), y_mm=float(pose.y_mm),
                             heading_deg=float(pose.heading_deg))
        return agent, (f'resuming run {chain[-1].run_id}: re-derived {agent.turns} turns '
                       f'({agent.learned} learned, {len(agent.tree.leaves)} categories) from '
                       f'{len(chain)} bag(s); going on for {self.turns} more turns'), \
            chain[-1].run_id, pose

    # -- the loop -------------------------------------------------------------------------

    def drain(self, executor):
        """
        Stop the turn loop (it polls the stop flag at least every 0.2 s), then deliver.

        A reliable sample that a subscriber has not yet acknowledged dies with this process:
        a recorder slowed by a busy machine lost the last turns of runs stopped right after
        their last turn. So the turn data waits for every subscriber's acknowledgement first,
        at most ACK_TIMEOUT_S in all.
        """
        self._stop.set()
        self._thread.join(timeout=5.0)
        if executor is None:
            return
        if not self._thread.is_alive() and self._tree_mark != self._snapshot_mark:
            self._publish_snapshot(max(0, self.agent.turns - 1))   # the tree as the run ends
        deadline = time.monotonic() + ACK_TIMEOUT_S
        for publisher in (self._turn_publisher, self._update_publisher, self._tree_publisher,
                          self._observation_publisher, self._frame_publisher):
            left = deadline - time.monotonic()
            if left <= 0 or not publisher.wait_for_all_acked(Duration(seconds=left)):
                self.get_logger().warning(
                    f'{publisher.topic_name}: not every subscriber acknowledged the last '
                    f'messages within {ACK_TIMEOUT_S:g} s; a recorder may miss them')
                break

    def finish(self):
        """Return a one-line account of the run, for the shutdown line."""
        self.drain(None)
        # Turns published, not proposed: a turn still in flight at Ctrl-C is in no bag.
        return f'{self._published} turns, {self.loop.failed} failed'

    def destroy_node(self):
        """Release the action client before the node."""
        for name in ('_motion', '_recentre'):
            client = getattr(self, name, None)
            if client is not None:
                # rclpy's ActionClient keeps a rosout sublogger ('curiosity.action_client')
                # until its logger object is collected; while it lives, the plain 'curiosity'
                # logger still routes to the node's dead rosout publisher and the last log line
                # fails.
                client.destroy()
                setattr(self, name, None)
                del client
        gc.collect()
        return super().destroy_node()

    def _wait(self, future, timeout, give_up=None):
        """Wait for future; False after timeout s, or as soon as give_up() says so."""
        done = threading.Event()
        future.add_done_callback(lambda _: done.set())
        deadline = timeout
        while not self._stop.is_set() and deadline > 0:
            if done.wait(min(0.2, deadline)):
                return True
            deadline -= 0.2
            if give_up is not None and give_up() and not done.is_set():
                return False
        return done.is_set()

    def _wait_for_peers(self):
        wanted = self.get_parameter('wait_for_turn_subscribers').value
        peers = [(f'the bridge action {EXECUTE_MOTION_ACTION}', self._motion.server_is_ready),
                 (f'the perception service {PERCEIVE_SERVICE}', self._perceive.service_is_ready)]
        if wanted:
            peers.append((f'{wanted} subscribers of {TURN_TOPIC} (wait_for_turn_subscribers)',
                          lambda: self.count_subscribers(TURN_TOPIC) >= wanted))
        for what, ready in peers:
            waited = 0.0
            while not ready():
                if self._stop.wait(0.5):
                    return False
                if waited % 10.0 == 0.0:
                    self.get_logger().info(
                        f'waiting for {what} '
                        f'({discovery_settings(self.context.get_domain_id())}): '
                        f'{what_to_check()}')
                waited += 0.5
        self.get_logger().info(f'{EXECUTE_MOTION_ACTION} and {PERCEIVE_SERVICE} are up'
                               + (f', {TURN_TOPIC} has {wanted} subscribers' if wanted else '')
                               + ': starting the loop')
        return True

    def _run(self):
        try:
            if not self._wait_for_peers():
                return
            if not self._start_where_the_run_was():
                return
            done = 0
            while not self._stop.is_set() and (self.turns == 0 or done < self.turns):
                record = self.loop.turn()
                if record is not None:
                    self._publish(record, last=done + 1 == self.turns)
                    self._log_turn(done + 1, record)
                    slow = self._slow_turns.check(record)
                    if slow:
                        self.get_logger().warning(slow)
                    self._check_link(record)
                done += 1
            if not self._stop.is_set():
                self.get_logger().info(
                    f'{done} turns done ({self.loop.failed} failed), '
                    f'{len(self.agent.tree.leaves)} categories; exiting')
                self.done.set()
        except Exception as error:  # noqa: B902 - a shutdown mid-wait must not print a trace
            if not self._stop.is_set() and rclpy.ok():
                self.get_logger().error(f'turn loop stopped: {error!r}')

    def _check_link(self, record):
        """Say it once per streak when a bridge that is discovered accepts no goal."""
        if (self.loop.unaccepted_in_a_row != STUCK_LINK_TURNS
                or not self._motion.server_is_ready()):
            return
        self.get_logger().error(
            f'turn {record.index}: {STUCK_LINK_TURNS} turns in a row without a goal accepted '
            f'by the bridge, whose action {EXECUTE_MOTION_ACTION} is still discovered '
            f'({discovery_settings(self.context.get_domain_id())}). The link may be down, or '
            'broken for good: across hosts over TCP (ros2_ws/fastdds_profile_large_data.xml), '
            'Fast DDS 2.14 does not reconnect after an outage in which a host dropped its own '
            'packets (docs/two_hosts.md, outages and restarts). If the link is up, start the '
            'bridge again (Ctrl-C, then the same ros2 run): this run goes on from where it is.')

    def _log_turn(self, count, record):
        every = self.get_parameter('log_every_n_turns').value
        # A failed turn has its warning line already (_publish).
        if every and record.status == Turn.STATUS_OK and (count % every == 0
                                                          or count == self.turns):
            self.get_logger().info(progress_line(count, self.turns, record))

    def _start_where_the_run_was(self):
        """For a resumed run: put the robot where the last recorded turn left it."""
        if not self.get_parameter('resume_from').value:
            return True
        if self._resume_pose is None:
            self.get_logger().warning(
                'the resumed bag records no final poses (messages version 3 or older): the '
                'robot goes on from where it stands, so the resumed turns differ from an '
                'uninterrupted run')
            return True
        for _ in range(self.loop.retries + 1):
            state, why = self._place_robot(self._resume_pose)
            if state != NOT_NOW or self._stop.is_set():
                break
        if state == PLACED or self._stop.is_set():
            return not self._stop.is_set()
        # A real robot cannot be put anywhere: it recentres (and the run differs).
        self.get_logger().warning(f'{why}: recentring instead; the resumed turns differ from '
                                  'an uninterrupted run')
        sent = self._recentre.send_goal_async(Recentre.Goal(use_cube=True))
        if self._wait(sent, self.service_timeout) and sent.result().accepted:
            self._wait(sent.result().get_result_async(), self.action_timeout)
        self.loop.pose = RobotPose()
        return not self._stop.is_set()

    def _place(self, pose):
        """Place the robot for the turn loop: True placed, False not now (no goal), None never."""
        placed = {PLACED: True, NOT_NOW: False, CANNOT: None}[self._place_robot(pose)[0]]
        if placed:
            self._check_bridge(self._turn_index)    # placed by a new bridge: say so
        return placed

    def _place_robot(self, pose):
        """Put the robot at pose (/cozmo/set_pose); return (PLACED, NOT_NOW or CANNOT, why)."""
        where = f'({pose.x_mm:.2f} mm, {pose.y_mm:.2f} mm, {pose.heading_deg:.2f} deg)'
        waited = 0.0
        while not self._set_pose.service_is_ready():
            if waited >= self.service_timeout or self._stop.wait(0.2):
                why = (f'could not put the robot at {where}: {SET_POSE_SERVICE} is not '
                       f'served within {self.service_timeout:g} s')
                self.get_logger().warning(why)
                return NOT_NOW, why
            waited += 0.2
        # The bridge refuses while a goal runs: the first try's goal may still be finishing.
        deadline = time.monotonic() + self.service_timeout
        state = NOT_NOW
        while not self._stop.is_set():
            future = self._set_pose.call_async(SetPose.Request(pose=pose))
            if not self._wait(future, self.service_timeout):
                why = f'could not put the robot at {where}: {SET_POSE_SERVICE} did not answer'
                break
            answer = future.result()
            if answer.success:
                self.get_logger().info(f'robot put back at {where}, where the run had it')
                return PLACED, ''
            why = f'could not put the robot at {where}: {answer.message}'
            if 'busy' not in answer.message:
                state = CANNOT          # a real robot, or a pose off the floor
                break
            if time.monotonic() > deadline:
                break
            self._stop.wait(0.1)
        else:
            return NOT_NOW, 'stopped'
        self.get_logger().warning(why)
        return state, why

    def _pose_publishers(self):
        return {bytes(info.endpoint_gid) for info in self.get_publishers_info_by_topic(
            POSE_TOPIC)}

    def _bridge_restarted(self):
        """Return True once when a pose publisher that the last turn did not know is there."""
        gids = self._pose_publishers()
        if not gids:
            return False        # no bridge now: the goal's wait and retries handle that
        known, self._bridge_gids = self._bridge_gids, gids
        # New, not only different: a bridge killed a moment ago stays in the graph until its
        # lease ends, beside the one started again.
        return known is not None and bool(gids - known)

    def _new_bridge_while_waiting(self):
        """Return True when a bridge started again after this try's goal went to the old one."""
        if self._bridge_gids is None or not self._pose_publishers() - self._bridge_gids:
            return False
        self.get_logger().warning(
            f'turn {self._turn_index}: a new bridge started while this try waited for the '
            'old one: trying again')
        return True

    def _check_bridge(self, turn_index):
        """Return True (and say it, and note it for the turn) when the bridge restarted."""
        if not self._bridge_restarted():
            return False
        self.restarts += 1
        self._restart_note = (f'the bridge restarted before this turn (a new {POSE_TOPIC} '
                              f'publisher; restart {self.restarts} of this run)')
        self.get_logger().warning(f'turn {turn_index}: {self._restart_note}')
        return True

    def _execute_once(self, goal, turn_index):
        self._turn_index = turn_index
        if self._check_bridge(turn_index):
            # A new bridge starts its robot at the centre: the turn must start where the run's
            # robot stood, as after a crash (retries place it too).
            if self.loop.pose is not None and self._place(self.loop.pose) is False:
                raise NotAccepted()
        request = ExecuteMotion.Goal(command=MotorCommand(rotation_deg=float(goal[0]),
                                                          distance_mm=float(goal[1])),
                                     return_to_centre=self.return_to_centre,
                                     turn_index=int(turn_index))
        request.time_allowance = Duration(seconds=self.action_timeout).to_msg()
        sent = self._motion.send_goal_async(request)
        if not self._wait(sent, self.service_timeout, self._new_bridge_while_waiting):
            raise NotAccepted()
        handle = sent.result()
        if not handle.accepted:
            raise Rejected()
        result = handle.get_result_async()
        if not self._wait(result, self.action_timeout, self._new_bridge_while_waiting):
            handle.cancel_goal_async()
            raise NoResult()
        answer = result.result().result
        status = result.result().status
        if (status != GoalStatus.STATUS_SUCCEEDED
                and answer.error_code == ExecuteMotion.Result.ERROR_NONE):
            # Not a motion: rclpy's server answers a result request for a goal it does not
            # know (seen after an outage) with status unknown and an empty result (no frame).
            # The try counts as no result.
            self.get_logger().warning(f'turn {turn_index}: the bridge answered with no result '
                                      f'(goal status {GOAL_STATUS_NAMES.get(status, status)})')
            raise NoResult()
        if answer.error_code != ExecuteMotion.Result.ERROR_NONE:
            raise TurnFailed(Turn.STATUS_MOTION_FAILED,
                             f'bridge error {answer.error_code}: {answer.error_msg}',
                             motion=answer)
        return answer

    def _perceive_once(self, frame):
        future = self._perceive.call_async(Perceive.Request(frame=frame, attach_frame=False))
        if not self._wait(future, self.service_timeout):
            raise NoAnswer()
        response = future.result()
        if not response.success:
            raise TurnFailed(Turn.STATUS_PERCEPTION_FAILED,
                             f'perception failed: {response.message}')
        return response.observation

    def _publish(self, record, last=False):
        # The turn carries what happened before it (recorded, so the report can say it).
        note, self._restart_note = self._restart_note, ''
        if note:
            record.status_message = (f'{record.status_message}; {note}'
                                     if record.status_message else note)
        if record.status != Turn.STATUS_OK:
            self.get_logger().warning(f'turn {record.index} failed: {record.status_message} '
                                      f'({self.loop.failed} failed so far)')
        turn = turn_message(record, self.get_clock().now().to_msg())
        if record.motion is not None:
            # The turn's data carry its stamp, so the recorder's topics pair up by stamp.
            frame = record.motion.frame
            frame.header.stamp = turn.header.stamp
            frame.header.frame_id = CAMERA_FRAME_ID
            self._frame_publisher.publish(frame)
        if record.observation is not None:
            observation = record.observation
            observation.header.stamp = turn.header.stamp
            observation.frame_index = observation.frame_index or record.motion.frame_index
            self._observation_publisher.publish(observation)
        self._turn_publisher.publish(turn)
        self._published += 1
        mark, self._tree_mark = self._tree_mark, self.agent.tree_mark()
        self._update_publisher.publish(tree_update_message(self.agent, mark, record.index,
                                                           turn.header.stamp))
        if last or is_snapshot_turn(record.index) or self._snapshot_wanted.is_set():
            self._snapshot_wanted.clear()
            self._publish_snapshot(record.index)


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('curiosity', CuriosityNode, args)
