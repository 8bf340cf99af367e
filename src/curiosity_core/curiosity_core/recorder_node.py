# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `recorder` node: writes one run into a rosbag2 MCAP bag, bags/<run-id>/.

It subscribes (raw CDR, QoS matching the publishers: curiosity_core.bag_layout) to the turns,
interest-tree snapshots, per-turn observations and frames, the bridge's ground truth (every
GroundTruth: the captured frames' and the live stream's; a turn pairs with its own through
Turn.frame_index) and the grounding events, and writes each message as it arrives, stamped with
its arrival time as rosbag2 does. Before the bag is opened it asks the curiosity node
(`source_node`) for its parameters: the run id is '<UTC time>_<preset>_s<seed>' (or `run_id`),
and the parameters, seed, package versions, git revision and, for a resumed run, the parent
run go into metadata.yaml's custom_data (curiosity_core.run_metadata). Messages that arrive
before are held and written first. One recorder process records one run.

Crash safety comes from curiosity_core.bag_writer (every message flushed, files split every
`split_turns` turns or `split_bytes` bytes) and curiosity_core.recovery (the reindex command).
"""

import pathlib
import signal
import sys
import threading
import time

from curiosity_core.bag_layout import (bag_topics, curiosity_typestore, TOPICS, TREE_TOPIC,
                                       TURN_TOPIC)
from curiosity_core.bag_writer import BagWriter
from curiosity_core.run_metadata import (check_run_id, encode_run_info, git_revision,
                                         make_run_id, package_versions, utc_now)
from curiosity_msgs.msg import GroundTruth, InterestTree, Observation, Turn
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import parameter_value_to_python
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import Image
from std_msgs.msg import String

MESSAGE_CLASSES = {'curiosity_msgs/msg/Turn': Turn,
                   'curiosity_msgs/msg/InterestTree': InterestTree,
                   'curiosity_msgs/msg/Observation': Observation,
                   'curiosity_msgs/msg/GroundTruth': GroundTruth, 'sensor_msgs/msg/Image': Image,
                   'std_msgs/msg/String': String}


def _qos(depth, transient_local):
    # A deep queue whatever the publisher's depth: a latched topic still gives a late joiner
    # only what the publisher kept, and a burst never overflows the recorder.
    return QoSProfile(depth=max(depth, 1000), reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST,
                      durability=(DurabilityPolicy.TRANSIENT_LOCAL if transient_local
                                  else DurabilityPolicy.VOLATILE))


class RecorderNode(Node):
    """Records the run's topics into bags/<run-id>/."""

    def __init__(self):
        super().__init__('recorder')
        specs = [
            ('bag_root', 'bags', 'folder that holds one rosbag2 folder per run', {}),
            ('run_id', '', "name of the run's bag folder; '' = <UTC time>_<preset>_s<seed>", {}),
            ('source_node', '/curiosity', 'the curiosity node whose parameters describe the run',
             {}),
            ('wait_for_source_s', 10.0, 'seconds to wait for the source node\'s parameters '
             'after the first message before recording without them',
             {'floating_point_range': [FloatingPointRange(from_value=0.0, to_value=3600.0)]}),
            ('split_turns', 100, 'start a new storage file after this many turns (0: never)',
             {'integer_range': [IntegerRange(from_value=0, to_value=10**7, step=1)]}),
            ('split_bytes', 0, 'start a new storage file once one holds this many bytes '
             '(0: never), like ros2 bag record --max-bag-size',
             {'integer_range': [IntegerRange(from_value=0, to_value=2**62, step=1)]}),
            ('log_every_s', 5.0, 'seconds between two interest-tree log lines (the first is '
             'always logged)',
             {'floating_point_range': [FloatingPointRange(from_value=0.0, to_value=3600.0)]}),
        ]
        for name, default, description, extra in specs:
            self.declare_parameter(name, default, ParameterDescriptor(
                description=description, read_only=True, **extra))
        self.p = {name: self.get_parameter(name).value for name, *_ in specs}
        if self.p['run_id']:
            check_run_id(self.p['run_id'])
        self.turns = 0
        self.snapshots = 0
        self.writer = None
        self.failed = None               # why writing stopped, if it did
        self._held = []                  # (topic, stamp ns, data) before the bag is open
        self._first_message = None
        self._asked = False
        self._source = None              # the source node's parameters, once known
        self._last_log = None
        self._subscriptions = [
            self.create_subscription(MESSAGE_CLASSES[msgtype], topic,
                                     lambda data, t=topic: self._on_message(t, data),
                                     _qos(*profile), raw=True)
            for topic, (msgtype, profile) in TOPICS.items()]
        self._timer = self.create_timer(0.2, self._tick)
        self.get_logger().info(
            f"recorder up; recording {', '.join(TOPICS)} into {self.p['bag_root']}/<run-id> "
            f"once {self.p['source_node']} tells the run's parameters")

    # -- the run's description ----------------------------------------------------------------

    def _tick(self):
        if self.writer is not None or self.failed:
            return
        if self._source is None and not self._asked and self._source_visible():
            self._ask_source()
        waited = self._first_message is not None and (
            time.monotonic() - self._first_message > self.p['wait_for_source_s'])
        if self._source is not None or waited:
            if self._source is None:
                self.get_logger().warning(
                    f"no parameters from {self.p['source_node']} within "
                    f"{self.p['wait_for_source_s']:g} s: recording without them")
                self._source = {}
            self._open()

    def _source_visible(self):
        name = self.p['source_node']
        return any((namespace.rstrip('/') + '/' + node) == name
                   for node, namespace in self.get_node_names_and_namespaces())

    def _ask_source(self):
        self._asked = True
        client = AsyncParameterClient(self, self.p['source_node'])
        self._client = client

        def got_values(future, names):
            try:
                values = future.result().values
                self._source = {name: parameter_value_to_python(value)
                                for name, value in zip(names, values)}
            except Exception as error:  # noqa: B902 - a source that went away mid-answer
                self.get_logger().warning(f'parameters of {self.p["source_node"]}: {error}')
                self._asked = False

        def got_names(future):
            try:
                names = list(future.result().result.names)
            except Exception as error:  # noqa: B902
                self.get_logger().warning(f'parameters of {self.p["source_node"]}: {error}')
                self._asked = False
                return
            client.get_parameters(names).add_done_callback(
                lambda f: got_values(f, names))

        if not client.services_are_ready():
            self._asked = False
            return
        client.list_parameters().add_done_callback(got_names)

    def _run_info(self):
        source = dict(self._source or {})
        preset = source.get('preset', 'unknown')
        seed = source.get('seed')
        if seed is None:
            seed = self._held_seed()
        parent_id, parent_path = '', source.get('resume_from', '') or ''
        if parent_path:
            from curiosity_core.bag_reader import RunBag
            from curiosity_core.recovery import BagError
            try:
                parent_id = RunBag(parent_path).run_id
            except BagError as error:
                parent_id = pathlib.Path(parent_path).name
                self.get_logger().warning(f'parent run: {error}; naming it {parent_id}')
        return {'preset': preset, 'seed': seed, 'parameters': source,
                'started': utc_now().isoformat(timespec='seconds'),
                'turns_requested': source.get('turns', ''),
                'recorder': {k: v for k, v in self.p.items()},
                'versions': package_versions(), 'git_revision': git_revision(),
                'parent_run_id': parent_id, 'parent_path': parent_path}

    def _held_seed(self):
        for topic, _, data in self._held:
            if topic == TURN_TOPIC:
                return int(deserialize_message(data, Turn).seed)
        return 0

    def _open(self):
        info = self._run_info()
        root = pathlib.Path(self.p['bag_root'])
        run_id = self.p['run_id'] or make_run_id(info['preset'], info['seed'])
        candidate, n = run_id, 1
        while (root / candidate).exists():
            candidate, n = f'{run_id}-{n}', n + 1
        info['run_id'] = candidate
        try:
            self.writer = BagWriter(root / candidate, candidate, bag_topics(),
                                    curiosity_typestore(), encode_run_info(info),
                                    split_turns=self.p['split_turns'],
                                    split_bytes=self.p['split_bytes'])
        except (OSError, LookupError, ValueError) as error:
            self._fail(f'cannot create the bag {root / candidate}: {error}')
            return
        parent = f", resuming {info['parent_run_id']}" if info['parent_run_id'] else ''
        self.get_logger().info(
            f"recording run {candidate} (preset '{info['preset']}', seed {info['seed']}"
            f"{parent}) into {root / candidate}; {len(self._held)} messages held so far")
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
        if topic == TURN_TOPIC:
            self.turns += 1
        elif topic == TREE_TOPIC:
            self.snapshots += 1
            self._log_tree(data)
        if self.writer is None:
            if self._first_message is None:
                self._first_message = time.monotonic()
            self._held.append((topic, stamp, data))
        else:
            self._write(topic, stamp, data)

    def _log_tree(self, data):
        now = time.monotonic()
        if self._last_log is not None and now - self._last_log < self.p['log_every_s']:
            return
        self._last_log = now
        tree = deserialize_message(data, InterestTree)
        leaves = sum(1 for region in tree.regions if region.is_leaf)
        self.get_logger().info(f'interest tree at turn {tree.turn_index}: '
                               f'{len(tree.regions)} regions, {leaves} categories')

    def finish(self):
        """Write what is held, close the bag; return a one-line account."""
        if self.writer is None and self._held and not self.failed:
            self._source = self._source or {}
            self._open()
        if self.writer is None:
            return f'{self.turns} turns, {self.snapshots} snapshots, no bag written'
        try:
            self.writer.close()
        except OSError as error:
            self._fail(f'closing {self.writer.bag_dir}: {error}')
        counts = self.writer.counts.get(TURN_TOPIC, 0)
        return (f'{self.turns} turns, {self.snapshots} snapshots; {counts} turns in '
                f'{self.writer.bag_dir}')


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
    summary = ''
    try:
        node = RecorderNode()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while rclpy.ok() and not asked_to_stop.is_set():
            executor.spin_once(timeout_sec=0.1)
    except ExternalShutdownException:
        pass
    except ValueError as error:
        print(f'recorder: {error}', file=sys.stderr)
        return 2
    finally:
        if node is not None:
            summary = node.finish()
            node.destroy_node()
            # The node is destroyed: log through the plain logger, not its rosout publisher.
            rclpy.logging.get_logger('recorder').info(f'recorder shutting down after {summary}')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
