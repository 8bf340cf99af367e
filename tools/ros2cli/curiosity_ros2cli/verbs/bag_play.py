# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 bag play PATH`: publish a bag's raw CDR messages, timed by their recorded stamps.

Differences from rosbag2 (Jazzy): the control services use std_srvs/srv/Trigger, since
rosbag2_interfaces is not installed in the pip environment; `--as-fast-as-possible` has no
rosbag2 counterpart; types not installed here are published from the definitions the bag stores.
Before it exits, the player waits (up to `--wait-for-acks` seconds, not in rosbag2) until the
matched reliable subscriptions have acknowledged every message, instead of destroying its
publishers with the end of the bag still in flight; what is not acknowledged in time is named in
one warning, and the exit status stays 0, as in rosbag2. Best-effort subscriptions do not
acknowledge and are not waited for.
"""

import os
import select
import sys
import time

from curiosity_ros2cli import bagfiles
from curiosity_ros2cli import bagtypes
from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
from curiosity_ros2cli.playclock import PlayClock
import rclpy
from rclpy.duration import Duration
from rclpy.qos import QoSDurabilityPolicy
from rclpy.qos import QoSHistoryPolicy
from rclpy.qos import QoSProfile
from rclpy.qos import QoSReliabilityPolicy

DEFAULT_CLOCK_HZ = 40.0
DEFAULT_WAIT_FOR_ACKS_S = 10.0
# One wait_for_all_acked call at most this long, so signals and services get their turn.
ACK_POLL_S = 0.05
# Debugging aid: publish every topic from the bag's stored definitions, installed or not.
FROM_SCHEMA_ENV = 'CURIOSITY_ROS2_BAG_PLAY_FROM_SCHEMA'
SERVICES = ('pause', 'resume', 'toggle_paused', 'is_paused', 'play_next')


def add_verb(verbs):
    """Add `ros2 bag play`."""
    parser = verbs.add_parser(
        'play', help='Play back ROS data from a bag',
        description='Play back ROS data from a bag. The player node /rosbag2_player offers '
                    'the services ' + ', '.join(f'/rosbag2_player/{s}' for s in SERVICES) +
                    ' as std_srvs/srv/Trigger (rosbag2 uses rosbag2_interfaces types, not '
                    'installed here). On a terminal, space toggles pause and the right arrow '
                    'plays the next message while paused.')
    parser.add_argument('bag_path', help='Bag to open')
    parser.add_argument('-s', '--storage', default='', help='Storage implementation of bag '
                        '(accepted for compatibility; it is detected)')
    parser.add_argument('-r', '--rate', type=float, default=1.0,
                        help='rate at which to play back messages. Valid range > 0.0.')
    parser.add_argument('--as-fast-as-possible', action='store_true',
                        help='Publish without waiting between messages (not in rosbag2; '
                             'reliable topics are published with history KEEP_ALL, so the '
                             'player never overwrites unacknowledged messages). --rate is then '
                             'ignored.')
    parser.add_argument('--topics', nargs='+', default=[], help='topics to replay, separated '
                        'by space. If none specified, all topics will be replayed.')
    parser.add_argument('-l', '--loop', action='store_true',
                        help='enables loop playback when playing a bagfile: it starts back at '
                             'the beginning on reaching the end and plays indefinitely.')
    parser.add_argument('-d', '--delay', type=float, default=0.0,
                        help='Sleep duration before play (each loop), in seconds.')
    parser.add_argument('--start-offset', type=float, default=0.0,
                        help='Start the playback player this many seconds into the bag file.')
    parser.add_argument('-p', '--start-paused', action='store_true',
                        help='Start the playback player in a paused state '
                             '(resume with /rosbag2_player/resume or the space key).')
    parser.add_argument('--clock', type=float, nargs='?', const=DEFAULT_CLOCK_HZ, default=0.0,
                        metavar='HZ',
                        help='Publish to /clock at a specific frequency in Hz, to act as a ROS '
                             f'Time Source. Value must be positive. Defaults to not publishing; '
                             f'without a value {DEFAULT_CLOCK_HZ:g} Hz.')
    parser.add_argument('--disable-keyboard-controls', action='store_true',
                        help='disables keyboard controls for playback')
    parser.add_argument('--wait-for-subscribers', type=float, default=3.0, metavar='SEC',
                        help='Wait up to SEC seconds for the subscriptions already in the graph '
                             'to match before the first message (not in rosbag2; default: 3)')
    parser.add_argument('--wait-for-acks', type=float, default=DEFAULT_WAIT_FOR_ACKS_S,
                        metavar='SEC',
                        help='Before exiting, wait up to SEC seconds for the reliable '
                             'subscriptions to acknowledge every message played; a warning '
                             'names the topics not acknowledged in time (not in rosbag2; '
                             f'default: {DEFAULT_WAIT_FOR_ACKS_S:g}; 0: check without waiting)')
    parser.set_defaults(func=_play)


def log(level, text):
    """Print a log line like rosbag2's, on stderr."""
    print(f'[{level}] [{time.time():.9f}] [rosbag2_player]: {text}', file=sys.stderr,
          flush=True)


def publisher_qos(offered, fast=False):
    """
    Pick a QoS matching the recorded publishers: reliable / transient local if all were.

    As fast as possible, a reliable publisher keeps all samples until acknowledged (publish
    then blocks when its resource limit is reached) instead of overwriting unacknowledged ones.
    """
    profile = QoSProfile(depth=max([10] + [q.depth for q in offered]))
    if offered and not all(q.reliability.name == 'RELIABLE' for q in offered):
        profile.reliability = QoSReliabilityPolicy.BEST_EFFORT
    elif fast:
        profile.history = QoSHistoryPolicy.KEEP_ALL
    if offered and all(q.durability.name == 'TRANSIENT_LOCAL' for q in offered):
        profile.durability = QoSDurabilityPolicy.TRANSIENT_LOCAL
    return profile


def _register_bag_schema(store, info):
    """Add the definitions a bag stores for a topic's type to a rosbags typestore."""
    from rosbags.typesys import get_types_from_idl
    from rosbags.typesys import get_types_from_msg
    for connection in info.connections:
        msgdef = connection.msgdef
        if msgdef is None or not msgdef.data.strip():
            continue
        if msgdef.format.name == 'IDL':
            types = get_types_from_idl(msgdef.data)
        else:
            types = get_types_from_msg(msgdef.data, connection.msgtype)
        # Types this store already knows keep their definition (a conflict would raise).
        store.register({k: v for k, v in types.items() if k not in store.fielddefs})


def _schema_class(store, info):
    """Build a raw-publishing class from the bag's (or rosbags') definition of the type."""
    from curiosity_ros2cli import dyntypes
    try:
        _register_bag_schema(store, info)
    except Exception as exc:  # noqa: B902 (rosbags' parsers raise many kinds)
        raise dyntypes.UnavailableType(
            f"its stored definition cannot be parsed: {' '.join(str(exc).split())}") from None
    if info.msgtype not in store.fielddefs:
        try:
            bagtypes.ensure_type(store, info.msgtype)
        except LookupError:
            raise dyntypes.UnavailableType('the bag stores no definition of it') from None
    return dyntypes.raw_message_class(store, info.msgtype)


def _message_class(store, topic, info):
    """Return the class to publish a topic with, or None after a warning naming why not."""
    if not os.environ.get(FROM_SCHEMA_ENV):
        try:
            return msgutil.get_interface_class(info.msgtype or '')
        except ValueError:
            pass
    from curiosity_ros2cli import dyntypes
    try:
        cls = _schema_class(store, info)
    except dyntypes.UnavailableType as exc:
        log('WARN', f"Skipping topic '{topic}' of type '{info.msgtype}': the type is not "
            f'installed here and cannot be built from the bag ({exc})')
        return None
    except (OSError, AttributeError, ValueError) as exc:  # a library of rmw not found
        log('WARN', f"Skipping topic '{topic}' of type '{info.msgtype}': the type is not "
            f'installed here and no typesupport could be made for it ({exc})')
        return None
    log('INFO', f"Topic '{topic}': type '{info.msgtype}' is not installed here; publishing "
        'it from the definition stored in the bag')
    return cls


def _wait_for_matches(node, publishers, timeout):
    """Let existing subscriptions match, so the first messages are not lost to discovery."""
    if timeout <= 0 or not publishers:
        return
    start = time.monotonic()
    # No daemon: first let discovery show the subscriptions there are, then let them match.
    # The graph must stay still for two of our profile's participant announcements (0.3 s
    # apart): a participant that missed the player's first hello shows up at the next one
    # (with 0.5 s and 0.2 s, a replay node once lost its first four turns).
    graph.wait_for_graph(node, timeout, min_wait=min(0.6, timeout / 2),
                         settle=min(0.6, timeout / 3))

    def matched():
        return all(p.get_subscription_count() >= node.count_subscribers(t)
                   for t, p in publishers.items())
    left = timeout - (time.monotonic() - start)
    if left > 0:
        graph.wait_for_graph(node, left, ready=matched, settle=0.1, snapshot=lambda: [
            (node.count_subscribers(t), p.get_subscription_count())
            for t, p in publishers.items()])


class _Keyboard:
    """Space toggles pause, right arrow plays the next message; only on a terminal."""

    def __init__(self, enabled):
        self.fd = None
        if enabled and sys.stdin.isatty():
            import termios
            import tty
            self.fd = sys.stdin.fileno()
            self.saved = termios.tcgetattr(self.fd)
            tty.setcbreak(self.fd)
            log('INFO', 'Press space to pause or resume; the right arrow plays the next '
                'message while paused')

    def keys(self):
        """Return the keys pressed since the last call ('space', 'right')."""
        if self.fd is None or not select.select([self.fd], [], [], 0)[0]:
            return []
        text = os.read(self.fd, 64).decode(errors='replace')
        keys = ['right'] * text.count('\x1b[C')
        return keys + ['space'] * text.replace('\x1b[C', '').count(' ')

    def close(self):
        """Give the terminal its settings back."""
        if self.fd is not None:
            import termios
            termios.tcsetattr(self.fd, termios.TCSADRAIN, self.saved)


class Player:
    """Publishes a bag's messages on the recorded schedule, with its control services."""

    def __init__(self, node, reader, publishers, args):
        """Play `reader`'s messages of `publishers`' topics with `node` as `args` say."""
        from std_srvs.srv import Trigger
        self.node, self.reader, self.publishers, self.args = node, reader, publishers, args
        self.fast = args.as_fast_as_possible
        self.clock = PlayClock(reader.start_time, args.rate, paused=args.start_paused)
        self.last_stamp = reader.start_time
        self.next_requested = False
        self.count = 0
        self.published = dict.fromkeys(publishers, 0)
        self.keyboard = _Keyboard(not args.disable_keyboard_controls)
        self.clock_publisher = None
        self.next_clock = time.monotonic()
        if args.clock > 0:
            from rosgraph_msgs.msg import Clock
            # Like rclcpp's ClockQoS: keep last 1, best effort.
            self.clock_msg = Clock()
            self.clock_publisher = node.create_publisher(
                Clock, '/clock', QoSProfile(depth=1,
                                            reliability=QoSReliabilityPolicy.BEST_EFFORT))
        for name in SERVICES:
            node.create_service(Trigger, f'~/{name}',
                                lambda req, resp, name=name: self._service(name, resp))

    def _service(self, name, response):
        if name == 'is_paused':
            response.success, response.message = self.clock.paused, ''
        elif name == 'play_next':
            response.success = self.clock.paused
            response.message = '' if self.clock.paused else 'play_next only works when paused'
            self.next_requested = self.clock.paused
        else:
            if name == 'pause':
                changed = self.clock.pause()
            elif name == 'resume':
                changed = self.clock.resume()
            else:
                self.clock.toggle()
                changed = True
            response.success = True
            response.message = ('' if changed else
                                'already paused' if name == 'pause' else 'not paused')
            if changed:
                self._report()
        return response

    def _report(self):
        log('INFO', 'Pausing play.' if self.clock.paused else 'Resuming play.')

    def playback_time(self):
        """Return the bag time (ns) playback has reached."""
        return self.last_stamp if self.fast else self.clock.bag_now()

    def _tick(self, now):
        """Publish /clock when due; return the wall seconds until the next tick."""
        if self.clock_publisher is None:
            return 0.1
        if now >= self.next_clock:
            ns = self.playback_time()
            self.clock_msg.clock.sec, self.clock_msg.clock.nanosec = divmod(ns, 10**9)
            self.clock_publisher.publish(self.clock_msg)
            self.next_clock = max(self.next_clock + 1.0 / self.args.clock, now)
        return self.next_clock - now

    def _handle_keys(self):
        for key in self.keyboard.keys():
            if key == 'space':
                self.clock.toggle()
                self._report()
            elif key == 'right' and self.clock.paused:
                self.next_requested = True

    def wait_until(self, stamp):
        """Spin until bag time reaches `stamp` (or a play_next); False once shut down."""
        while rclpy.ok():
            self._handle_keys()
            if self.next_requested:
                self.next_requested = False
                self.clock.jump(stamp)
                return True
            if self.fast and not self.clock.paused:
                self.count += 1
                if self.count % 50 == 0:  # the services still get their turn
                    rclpy.spin_once(self.node, timeout_sec=0)
                return True
            left = self.clock.wall_until(stamp)
            if left == 0.0:
                return True
            step = min(0.1 if left is None else left, self._tick(time.monotonic()), 0.1)
            rclpy.spin_once(self.node, timeout_sec=max(step, 0.0))
        return False

    def publish(self, topic, data):
        """Publish one message."""
        self.publishers[topic].publish(bytes(data))
        self.published[topic] += 1

    def play_once(self):
        """Play the bag (from --start-offset) once; False when interrupted."""
        connections = [c for c in self.reader.connections if c.topic in self.publishers]
        start = self.reader.start_time + int(self.args.start_offset * 1e9)
        first = True
        for connection, stamp, data in self.reader.messages(connections=connections,
                                                            start=start):
            if first:
                # Each loop starts from its first message, paused or not.
                self.clock.jump(stamp)
                first = False
            if not self.wait_until(stamp):
                return False
            self.last_stamp = stamp
            self.publish(connection.topic, data)
            self._tick(time.monotonic())
        return True

    def wait_for_acks(self, timeout):
        """
        Wait until the reliable subscriptions acknowledged all messages; warn of those not.

        Destroying a publisher drops what it still holds for its readers (the end of a bag
        played as fast as possible): a reliable reader acknowledges what it got, so wait for
        that, at most `timeout` seconds. Best-effort publishers return at once.
        """
        pending = [t for t, n in self.published.items() if n]
        end = time.monotonic() + max(timeout, 0.0)
        poll = Duration(nanoseconds=int(ACK_POLL_S * 1e9))
        while pending and rclpy.ok():
            pending = [t for t in pending
                       if not self.publishers[t].wait_for_all_acked(poll if timeout > 0 else
                                                                    Duration())]
            if not pending or time.monotonic() >= end:
                break
            rclpy.spin_once(self.node, timeout_sec=0)  # the services still get their turn
        if pending and rclpy.ok():
            log('WARN', f'Not acknowledged within --wait-for-acks {timeout:g} s, so possibly not '
                'delivered to every subscription: ' + ', '.join(
                    f"'{t}' (up to {self._unacked_bound(t)} of its {self.published[t]} "
                    'messages)' for t in pending))
        return not pending

    def _unacked_bound(self, topic):
        """Return how many of a topic's messages its publisher may still hold unacknowledged."""
        qos = self.publishers[topic].qos_profile
        if qos.history == QoSHistoryPolicy.KEEP_LAST:
            return min(self.published[topic], qos.depth)
        return self.published[topic]

    def close(self):
        """Restore the terminal."""
        self.keyboard.close()


def _make_publishers(node, reader, wanted, fast):
    publishers = {}
    store = bagtypes.new_typestore()
    for topic, info in sorted(reader.topics.items()):
        if wanted and topic not in wanted:
            continue
        msg_class = _message_class(store, topic, info)
        if msg_class is None:
            continue
        offered = [q for c in info.connections
                   for q in getattr(c.ext, 'offered_qos_profiles', [])]
        publishers[topic] = node.create_publisher(msg_class, topic, publisher_qos(offered, fast))
    return publishers


def _play(args):
    if args.rate <= 0:
        return ('rate must be greater than zero (use --as-fast-as-possible to publish without '
                'waiting)')
    if args.clock < 0:
        return 'Invalid clock frequency: must be positive'
    if args.wait_for_acks < 0:
        return '--wait-for-acks must not be negative (0: check without waiting)'
    reader = bagfiles.open_bag(args.bag_path)
    if isinstance(reader, str):
        return reader
    player = None
    try:
        with graph.cli_node('rosbag2_player') as node:
            wanted = {graph.expand(node, t) for t in args.topics}
            publishers = _make_publishers(node, reader, wanted, args.as_fast_as_possible)
            if not publishers:
                return 'ros2 bag play: no topic of the bag to play'
            player = Player(node, reader, publishers, args)
            _wait_for_matches(node, publishers, args.wait_for_subscribers)
            if args.start_paused:
                log('INFO', 'Playback paused: call /rosbag2_player/resume (std_srvs/srv/'
                    'Trigger) or press space to start')
            try:
                while True:
                    if args.delay > 0:
                        graph.spin_for(node, args.delay)
                    if not player.play_once() or not args.loop:
                        break
                # Reliable subscriptions acknowledge the last messages; best-effort ones do
                # not, so they get a moment before the publishers go.
                player.wait_for_acks(args.wait_for_acks)
                graph.spin_for(node, 0.2)
            except KeyboardInterrupt:
                pass
    except Exception as exc:  # noqa: B902 (a bag corrupt past its index)
        return f"ros2 bag play: error reading '{args.bag_path}': {' '.join(str(exc).split())}"
    finally:
        if player is not None:
            player.close()
        reader.close()
    return 0
