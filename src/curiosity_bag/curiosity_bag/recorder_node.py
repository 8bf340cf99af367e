# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `recorder` node: writes one run into a rosbag2 MCAP bag, bags/<run-id>/.

It subscribes (raw CDR, QoS matching the publishers: curiosity_bag.bag_layout) to the run's
identity, turns, interest-tree snapshots, per-turn observations and frames, the bridge's ground
truth (every GroundTruth: the captured frames' and the live stream's; a turn pairs with its own
through Turn.frame_index) and the grounding events, and writes each message as it arrives,
stamped with its arrival time as rosbag2 does.

The run's identity comes with it: the curiosity node latches a RunInfo on /curiosity/run_info
(run id, preset, seed, parameters, parent run), so a recorder started long before the run or
after its first turns names and describes the bag the same way, without asking anyone. The bag
is opened when the RunInfo arrives (messages that come before are held and written first); its
metadata.yaml custom_data (curiosity_bag.run_metadata) adds the recorder's parameters, package
versions and git revision, and the arena's identity (its layout file, SHA-256 and chance level)
from the bridge's latched /cozmo/arena: when that comes after the bag opened, metadata.yaml gets
it at its next rewrite (a split, the close). One recorder process records one run.

The run's end (RunEnd): its last turn (RunInfo.turns_requested turns recorded) and the tree
snapshot of that turn are recorded, or the run's curiosity node left the graph (its RunInfo
publisher unmatched). From then on no more ground truth is recorded (the bridge streams it for
every camera frame; only a late one of a turn's own frame is still taken), and with
`close_at_run_end` (default) the recorder closes the bag and exits 0, through run_node as on
Ctrl-C (drain, then finish). The experiment runner sets it false: it asks wac for its evaluation
after the last turn and wants it in the bag, then stops the recorder itself.

Crash safety comes from curiosity_bag.bag_writer (every message flushed, files split every
`split_turns` turns or `split_bytes` bytes) and curiosity_bag.recovery (the reindex command).
"""

import datetime
import json
import pathlib
import re
import threading
import time

from curiosity_bag.bag_layout import bag_topics, curiosity_typestore, TOPICS
from curiosity_bag.bag_writer import BagWriter, COMPRESSIONS
from curiosity_bag.run_metadata import (arena_custom_data, encode_run_info, git_revision,
                                        package_versions)
from curiosity_common.ros.node_main import run_node
from curiosity_common.ros.parameters import float_range, int_range
from curiosity_common.run_id import check_run_id, make_run_id
from curiosity_common.topics import (ARENA_TOPIC, FRAME_TOPIC, GROUND_TRUTH_TOPIC,
                                     OBSERVATION_TOPIC, RUN_INFO_TOPIC, TREE_TOPIC,
                                     TREE_UPDATE_TOPIC, TURN_TOPIC)
from curiosity_msgs.msg import (Arena, GroundTruth, InterestTree, InterestTreeUpdate, Observation,
                                RunInfo, Turn)
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import Image
from std_msgs.msg import String

MESSAGE_CLASSES = {'curiosity_msgs/msg/Turn': Turn,
                   'curiosity_msgs/msg/InterestTree': InterestTree,
                   'curiosity_msgs/msg/InterestTreeUpdate': InterestTreeUpdate,
                   'curiosity_msgs/msg/Observation': Observation,
                   'curiosity_msgs/msg/GroundTruth': GroundTruth,
                   'curiosity_msgs/msg/RunInfo': RunInfo, 'curiosity_msgs/msg/Arena': Arena,
                   'sensor_msgs/msg/Image': Image,
                   'std_msgs/msg/String': String}


# A turn's own messages besides its Turn (stamped like it): they stay in its file at a split.
TURN_DATA_TOPICS = (FRAME_TOPIC, OBSERVATION_TOPIC, TREE_UPDATE_TOPIC)

# At a stop request, the recorder goes on writing what arrives until no run data (anything but
# the bridge's ground-truth stream) came for DRAIN_QUIET_S, at most DRAIN_TIMEOUT_S.
DRAIN_QUIET_S = 0.5
DRAIN_TIMEOUT_S = 5.0


class RunEnd:
    """
    Whether the run being recorded is over, from what the recorder takes in (no ROS here).

    Over when every requested turn (distinct indices: a resumed run's go on from its parent's)
    and a snapshot of the last of them are in, or when the run's curiosity node left. A run of
    turns 0 (until stopped) ends only by the node leaving.
    """

    def __init__(self):
        self.turns_requested = None         # from the RunInfo; None before it came
        self.turn_indices = set()
        self.turn_frames = set()            # Turn.frame_index of every recorded turn
        self.last_snapshot = -1             # the latest turn_index of a snapshot
        self.reason = None                  # why the run ended, once it did
        self.truth_dropped = 0              # ground truth not recorded after the end

    @property
    def ended(self):
        """Return True once the run is over."""
        return self.reason is not None

    def on_run_info(self, turns_requested):
        """Take the run's turns_requested; return the end's reason if the run is now over."""
        if self.turns_requested is None:
            self.turns_requested = int(turns_requested)
        return self._check()

    def on_turn(self, index, frame_index):
        """Take a recorded Turn; return the end's reason if the run is now over."""
        self.turn_indices.add(int(index))
        self.turn_frames.add(int(frame_index))
        return self._check()

    def on_snapshot(self, turn_index):
        """Take a recorded snapshot; return the end's reason if the run is now over."""
        self.last_snapshot = max(self.last_snapshot, int(turn_index))
        return self._check()

    def on_publisher_left(self):
        """Take the curiosity node's leaving (after its RunInfo came); return the reason."""
        if self.ended or self.turns_requested is None:
            return None
        done = len(self.turn_indices)
        of = f' of {self.turns_requested}' if self.turns_requested else ''
        self.reason = f'the curiosity node left the graph after {done}{of} turns'
        return self.reason

    def keep_ground_truth(self, frame_index):
        """Return whether to record a GroundTruth: all before the end, a turn's own after."""
        if not self.ended or int(frame_index) in self.turn_frames:
            return True
        self.truth_dropped += 1
        return False

    def _check(self):
        n = self.turns_requested
        if self.ended or not n or len(self.turn_indices) < n or \
                self.last_snapshot < max(self.turn_indices):
            return None
        self.reason = (f'its {n} turns and the tree after the last (turn '
                       f'{max(self.turn_indices)}) are recorded')
        return self.reason


def bag_folder_name(announced, preset, seed):
    """
    Return (folder name, problem) for the run id a RunInfo announced ('' = none announced).

    The id names a folder under bag_root, so one that could name anything else ('../x', an
    absolute path, '..', a control character: a hostile or broken RunInfo) is not used as it
    is: its unsafe characters become '-' (the run id rule, curiosity_common.run_id), or, if
    nothing is left, the id is made from the preset and seed. problem says why (None if the id
    was fine).
    """
    if not announced:
        return make_run_id(preset, seed), None
    try:
        return check_run_id(announced), None
    except ValueError as error:
        safe = re.sub(r'[^A-Za-z0-9_.-]+', '-', announced).strip('.-')
        return (safe or make_run_id(preset, seed)), str(error)


def _qos(depth, transient_local):
    # A deep queue whatever the publisher's depth: a latched topic still gives a late joiner
    # only what the publisher kept, and a burst never overflows the recorder.
    return QoSProfile(depth=max(depth, 1000), reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST,
                      durability=(DurabilityPolicy.TRANSIENT_LOCAL if transient_local
                                  else DurabilityPolicy.VOLATILE))


def run_description(run, recorder_parameters):
    """Return the run-info dict of a RunInfo message (None: unknown), for the bag's metadata."""
    info = {'preset': 'unknown', 'seed': 0, 'parameters': {}, 'turns_requested': '',
            'parent_run_id': '', 'parent_path': '', 'messages_version': '',
            'started': datetime.datetime.now(datetime.timezone.utc).isoformat(
                timespec='seconds')}
    if run is not None:
        try:
            parameters = json.loads(run.parameters_json) if run.parameters_json else {}
        except json.JSONDecodeError:
            parameters = {'unreadable': run.parameters_json}
        started = datetime.datetime.fromtimestamp(
            run.header.stamp.sec + run.header.stamp.nanosec * 1e-9, datetime.timezone.utc)
        info.update(run_id=run.run_id, preset=run.preset, seed=int(run.seed),
                    parameters=parameters, turns_requested=int(run.turns_requested),
                    parent_run_id=run.parent_run_id, parent_path=run.parent_path,
                    messages_version=int(run.messages_version),
                    started=started.isoformat(timespec='seconds'))
    info.update(recorder=dict(recorder_parameters), versions=package_versions(),
                git_revision=git_revision())
    return info


class RecorderNode(Node):
    """Records the run's topics into bags/<run-id>/."""

    def __init__(self):
        super().__init__('recorder')
        specs = [
            ('bag_root', 'bags', 'folder that holds one rosbag2 folder per run', {}),
            ('run_id', '', "name of the run's bag folder; '' = the run id of the run's RunInfo "
             '(<UTC time>_<preset>_s<seed>)', {}),
            ('split_turns', 100, 'start a new storage file after this many turns (0: never)',
             {'integer_range': int_range(0, 10**7)}),
            ('split_bytes', 0, 'start a new storage file once one holds this many bytes '
             '(0: never), like ros2 bag record --max-bag-size',
             {'integer_range': int_range(0, 2**62)}),
            ('compression', 'zstd', "MCAP chunk compression: 'zstd' (level 1) or '' (none); "
             'a chunk is one message either way, so a SIGKILL loses at most the one being '
             'written', {}),
            ('log_every_s', 5.0, 'seconds between two progress lines (latest tree, turns '
             'recorded; the first is always logged)',
             {'floating_point_range': float_range(0.0, 3600.0)}),
            ('close_at_run_end', True, 'close the bag and exit 0 when the run ended (its '
             'last turn and final tree recorded, or its curiosity node gone); false: record '
             "on until stopped (the experiment runner: wac's evaluation comes after the "
             'turns); either way no more ground truth after the end', {}),
        ]
        for name, default, description, extra in specs:
            self.declare_parameter(name, default, ParameterDescriptor(
                description=description, read_only=True, **extra))
        self.p = {name: self.get_parameter(name).value for name, *_ in specs}
        if self.p['run_id']:
            check_run_id(self.p['run_id'])
        if self.p['compression'] not in COMPRESSIONS:
            raise ValueError(f"parameter 'compression' is '{self.p['compression']}'; expected "
                             f'one of {COMPRESSIONS}')
        root = pathlib.Path(self.p['bag_root'])
        if root.exists() and not root.is_dir():
            raise ValueError(f"parameter 'bag_root' is '{root}', which is not a folder; "
                             'expected the folder that holds the run bags')
        self.turns = 0
        self.snapshots = 0
        self.run_messages = 0               # every message but ground truth (see drain)
        self.writer = None
        self.failed = None               # why writing stopped, if it did
        self.run = None                  # the run's RunInfo, once it came
        self.arena = None                # the bridge's Arena, once it came
        self._held = []                  # (topic, stamp ns, data) before the bag is open
        self._last_log = None
        self.run_end = RunEnd()
        self.done = threading.Event()    # the run ended and the bag is to close (run_node)
        events = {RUN_INFO_TOPIC: SubscriptionEventCallbacks(matched=self._on_run_info_matched)}
        self._subscriptions = [
            self.create_subscription(MESSAGE_CLASSES[msgtype], topic,
                                     lambda data, t=topic: self._on_message(t, data),
                                     _qos(*profile), raw=True, event_callbacks=events.get(topic))
            for topic, (msgtype, profile) in TOPICS.items()]
        self.get_logger().info(
            f"recorder up; recording {', '.join(TOPICS)} into {self.p['bag_root']}/<run-id> "
            f'once the run tells its identity on {RUN_INFO_TOPIC}')

    def _open(self):
        info = run_description(self.run, self.p)
        if self.run is None:
            info['seed'] = self._held_seed()
        root = pathlib.Path(self.p['bag_root'])
        run_id = self.p['run_id']         # checked at start-up
        if not run_id:
            announced = info.get('run_id') or ''
            run_id, problem = bag_folder_name(announced, info['preset'], info['seed'])
            if problem:
                self.get_logger().warning(
                    f"the run's RunInfo names the run id {announced!r}, which cannot name a "
                    f'bag folder ({problem}); recording it as {run_id!r}')
        candidate, n = run_id, 1
        while (root / candidate).exists():
            candidate, n = f'{run_id}-{n}', n + 1
        info['run_id'] = candidate
        custom_data = encode_run_info(info)
        if self.arena is not None:
            custom_data.update(arena_custom_data(self.arena))
        try:
            self.writer = BagWriter(root / candidate, candidate, bag_topics(),
                                    curiosity_typestore(), custom_data,
                                    turn_data_topics=TURN_DATA_TOPICS,
                                    compression=self.p['compression'],
                                    split_turns=self.p['split_turns'],
                                    split_bytes=self.p['split_bytes'])
        except (OSError, LookupError, ValueError) as error:
            self._fail(f'cannot create the bag {root / candidate}: {error}')
            return
        parent = f", resuming {info['parent_run_id']}" if info['parent_run_id'] else ''
        self.get_logger().info(
            f"recording run {candidate} (preset '{info['preset']}', seed {info['seed']}"
            f'{parent}) into {root / candidate}; {len(self._held)} messages held so far')
        held, self._held = self._held, []
        for topic, stamp, data in held:
            self._write(topic, stamp, data)

    # -- messages -----------------------------------------------------------------------------

    def _fail(self, reason):
        self.failed = reason
        self.get_logger().error(f'recording stopped: {reason}')

    def _write(self, topic, stamp, data):
        if self.failed:
            return
        try:
            self.writer.write(topic, stamp, data)
        except OSError as error:
            self._fail(f'writing {topic} to {self.writer.bag_dir}: {error}')

    def _on_message(self, topic, data):
        stamp = self.get_clock().now().nanoseconds
        if topic == GROUND_TRUTH_TOPIC:
            # Only after the end is a GroundTruth decoded: 15 a second while the bridge streams.
            if self.run_end.ended and not self.run_end.keep_ground_truth(
                    deserialize_message(data, GroundTruth).frame_index):
                return
        else:
            self.run_messages += 1
        ended = None
        if topic == TURN_TOPIC:
            self.turns += 1
            turn = deserialize_message(data, Turn)
            self._log_progress(turn)
            ended = self.run_end.on_turn(turn.index, turn.frame_index)
        elif topic == TREE_TOPIC:
            self.snapshots += 1
            ended = self.run_end.on_snapshot(deserialize_message(data, InterestTree).turn_index)
        elif topic == RUN_INFO_TOPIC:
            ended = self._on_run_info(deserialize_message(data, RunInfo))
        elif topic == ARENA_TOPIC:
            self._on_arena(deserialize_message(data, Arena))
        self._store(topic, stamp, data)
        if ended:
            self._on_run_end(ended)

    def _store(self, topic, stamp, data):
        if self.writer is None:
            self._held.append((topic, stamp, data))
            if self.run is not None and not self.failed:
                self._open()
        else:
            self._write(topic, stamp, data)

    def _held_seed(self):
        for topic, _, data in self._held:
            if topic == TURN_TOPIC:
                return int(deserialize_message(data, Turn).seed)
        return 0

    def _on_run_info(self, run):
        if self.run is None:
            self.run = run
            return self.run_end.on_run_info(run.turns_requested)
        if run.run_id != self.run.run_id:
            self.get_logger().warning(
                f'run {run.run_id} started while recording {self.run.run_id}: one recorder '
                'records one run; start another recorder for it')
        return None

    def _on_run_info_matched(self, info):
        if info.current_count == 0 and self.run is not None:
            ended = self.run_end.on_publisher_left()
            if ended:
                self._on_run_end(ended)

    def _on_run_end(self, reason):
        closing = ('closing the bag' if self.p['close_at_run_end'] else
                   'recording on until stopped (close_at_run_end false), without more ground '
                   'truth')
        self.get_logger().info(f'run {self.run.run_id} ended: {reason}; {self.turns} turns '
                               f'recorded; {closing}')
        if self.p['close_at_run_end']:
            self.done.set()

    def _on_arena(self, arena):
        if self.arena is not None and arena.sha256 != self.arena.sha256:
            self.get_logger().warning(
                f'a second arena ({arena.source}) came while recording in {self.arena.source}: '
                'the metadata keeps the first (was a second bridge started?)')
            return
        self.arena = arena
        if self.writer is not None:
            # Written into metadata.yaml at the next split or at the close.
            self.writer.custom_data.update(arena_custom_data(arena))

    def _log_progress(self, turn):
        now = time.monotonic()
        if self._last_log is not None and now - self._last_log < self.p['log_every_s']:
            return
        self._last_log = now
        self.get_logger().info(f'turn {turn.index}: {turn.region_count} categories; '
                               f'{self.snapshots} tree snapshots, {self.turns} turns recorded')

    def drain(self, executor):
        """
        Write what is still queued before closing.

        A Ctrl-C often comes right after a run's last turn (a runner, a test, a user), while
        the last turns sit in the subscriptions' queues of a recorder slowed by a busy machine:
        stopping at once lost them (a resumed run's bag held 1 of its 10 turns).
        """
        start = time.monotonic()
        quiet_since, seen = start, self.run_messages
        while (time.monotonic() - quiet_since < DRAIN_QUIET_S
               and time.monotonic() - start < DRAIN_TIMEOUT_S):
            executor.spin_once(timeout_sec=0.05)
            if self.run_messages != seen:
                seen, quiet_since = self.run_messages, time.monotonic()

    def finish(self):
        """Write what is held, close the bag; return a one-line account."""
        if self.writer is None and self._held and not self.failed:
            self.get_logger().warning(
                f'no RunInfo came on {RUN_INFO_TOPIC}: the bag records the run without its '
                'preset and parameters (was the curiosity node started?)')
            self._open()
        if self.writer is None:
            return f'{self.turns} turns, {self.snapshots} snapshots, no bag written'
        try:
            self.writer.close()
        except OSError as error:
            self._fail(f'closing {self.writer.bag_dir}: {error}')
        counts = self.writer.counts.get(TURN_TOPIC, 0)
        dropped = self.run_end.truth_dropped
        after = f"; {dropped} ground truths after the run's end not recorded" if dropped else ''
        return (f'{self.turns} turns, {self.snapshots} snapshots; {counts} turns in '
                f'{self.writer.bag_dir}{after}')


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('recorder', RecorderNode, args)
