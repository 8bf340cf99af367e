# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 bag info`; `record`, `play` and `reindex` live in bag_record.py, bag_play.py, bag_reindex.py.

Like rosbag2, `ros2 bag info` of a bag folder reports what its metadata.yaml says (so a bag
reindexed after a crash shows what could be read of it); without a usable metadata.yaml it asks
the storage files through rosbags.
"""

import collections
import datetime
import os

from curiosity_ros2cli import bagfiles
from curiosity_ros2cli.command import add_verbs
from curiosity_ros2cli.verbs import bag_play
from curiosity_ros2cli.verbs import bag_record
from curiosity_ros2cli.verbs import bag_reindex
from rclpy.serialization import deserialize_message
from service_msgs.msg import ServiceEventInfo

INDENT = ' ' * 19  # width of 'Topic information: '
SERVICE_INDENT = ' ' * 21  # width of 'Service information: '
SERVICE_EVENT_SUFFIX = '/_service_event'
REQUEST_EVENTS = (ServiceEventInfo.REQUEST_SENT, ServiceEventInfo.REQUEST_RECEIVED)
RESPONSE_EVENTS = (ServiceEventInfo.RESPONSE_SENT, ServiceEventInfo.RESPONSE_RECEIVED)

# What `ros2 bag info` prints; topics are (name, type, count, serialization formats).
Summary = collections.namedtuple(
    'Summary', 'files storage_id distro start duration count topics')


def add_command(commands):
    """Add `ros2 bag` and its verbs."""
    verbs = add_verbs(commands, 'bag', 'Various rosbag related sub-commands')
    parser = verbs.add_parser('info', help='Print information about a bag to the screen')
    parser.add_argument('bag_path', help='Bag to open')
    parser.add_argument('-s', '--storage', default='', help='Storage implementation of bag '
                        '(accepted for compatibility; it is detected)')
    parser.add_argument('-t', '--topic-name', action='store_true',
                        help='Only display topic names.')
    parser.add_argument('-v', '--verbose', action='store_true',
                        help='Display request/response information for services')
    parser.set_defaults(func=_info)
    bag_play.add_verb(verbs)
    bag_record.add_verb(verbs)
    bag_reindex.add_verb(verbs)


def format_size(size):
    """Format a byte count like rosbag2 does ('24.5 KiB')."""
    units = ('B', 'KiB', 'MiB', 'GiB', 'TiB')
    index = 0
    value = float(size)
    while value >= 1024 and index < len(units) - 1:
        value /= 1024
        index += 1
    return f'{value:.{0 if index == 0 else 1}f} {units[index]}'


def format_time(ns):
    """Format a time point like rosbag2: 'Jan  1 2024 12:00:00.123456789 (1704110400.1...)'."""
    sec, nsec = divmod(ns, 10**9)
    local = datetime.datetime.fromtimestamp(sec)
    return (f"{local.strftime('%b')} {local.day:2d} {local.strftime('%Y %H:%M:%S')}."
            f'{nsec:09d} ({sec}.{nsec:09d})')


def _summary_from_metadata(folder):
    """Return the Summary that folder/metadata.yaml gives, or None where it gives none."""
    try:
        information = bagfiles.read_information(folder)
        if information is None:
            return None
        topics = []
        for entry in information['topics_with_message_count']:
            topic = entry['topic_metadata']
            topics.append((topic['name'], topic['type'], int(entry['message_count']),
                           topic.get('serialization_format') or 'cdr'))
        count = int(information['message_count'])
        return Summary(
            files=[os.path.join(folder, name) for name in information['relative_file_paths']],
            storage_id=information.get('storage_identifier') or '',
            distro=information.get('ros_distro') or '',
            start=int(information['starting_time']['nanoseconds_since_epoch']) if count else 0,
            duration=int(information['duration']['nanoseconds']) if count else 0,
            count=count, topics=sorted(topics))
    except (ValueError, KeyError, TypeError):
        return None  # rosbags' Reader then says what is wrong with the bag


def _summary_from_storage(reader, path):
    """Return the Summary of a bag that rosbags' Reader opened (a lone file, or no metadata)."""
    storage = reader.storage
    files = [str(p) for p in getattr(storage, 'paths', None) or [getattr(storage, 'path', path)]]
    count = reader.message_count
    start = reader.start_time if count else 0
    topics = []
    for name, info in reader.topics.items():
        formats = {c.ext.serialization_format for c in info.connections
                   if hasattr(c.ext, 'serialization_format')} or {'cdr'}
        topics.append((name, info.msgtype, info.msgcount, ', '.join(sorted(formats))))
    return Summary(
        files=files, storage_id=os.path.splitext(files[0])[1].lstrip('.'),
        distro=reader.ros_distro or '', start=start,
        # rosbags' end_time lies one nanosecond after the last message; rosbag2 prints the last.
        duration=max(0, reader.end_time - 1 - start) if count else 0,
        count=count, topics=sorted(topics))


def _summary(path):
    """Return the Summary of the bag at path, or an error string."""
    if os.path.isdir(path):
        summary = _summary_from_metadata(path)
        if summary is not None:
            return summary
    reader = bagfiles.open_bag(path)
    if isinstance(reader, str):
        return reader
    try:
        return _summary_from_storage(reader, path)
    finally:
        reader.close()


def is_service_event_topic(name, msgtype):
    """Tell whether a topic holds service events (rosbag2 records services as such topics)."""
    return (len(name) > len(SERVICE_EVENT_SUFFIX) and name.endswith(SERVICE_EVENT_SUFFIX)
            and len(msgtype) > len('_Event') and '/srv/' in msgtype
            and msgtype.endswith('_Event'))


def _service(topic):
    """Return (service name, service type) of a service event topic's (name, type, ...)."""
    return topic[0][:-len(SERVICE_EVENT_SUFFIX)], topic[1][:-len('_Event')]


def count_requests_and_responses(events):
    """
    Count the requests and the responses among a service's events, as rosbag2 does.

    events: (event_type, client_gid, sequence_number) of each recorded event. A request or a
    response is one (client, sequence number): its _SENT and _RECEIVED events count once.
    """
    requests, responses = set(), set()
    for event_type, client, sequence in events:
        if event_type in REQUEST_EVENTS:
            requests.add((client, sequence))
        elif event_type in RESPONSE_EVENTS:
            responses.add((client, sequence))
    return len(requests), len(responses)


def read_service_counts(path, summary):
    """Return {service event topic: (requests, responses)} read from the bag's messages."""
    names = [t[0] for t in summary.topics if is_service_event_topic(t[0], t[1])]
    if not names:
        return {}
    reader = bagfiles.open_bag(path)
    if isinstance(reader, str):
        return reader
    events = {name: [] for name in names}
    try:
        connections = [c for c in reader.connections if c.topic in events]
        for connection, _, data in reader.messages(connections=connections):
            try:
                # The event's first field is its ServiceEventInfo: read just that prefix.
                info = deserialize_message(bytes(data), ServiceEventInfo)
            except Exception as exc:  # noqa: B902 (rmw reports bad data in several ways)
                return f"ros2 bag: cannot read a service event of '{connection.topic}': {exc}"
            events[connection.topic].append(
                (info.event_type, bytes(info.client_gid), info.sequence_number))
    except Exception as exc:  # noqa: B902 (rosbags raises many kinds on corrupt input)
        return f"ros2 bag: cannot read the bag '{path}': {' '.join(str(exc).split())}"
    finally:
        reader.close()
    return {name: count_requests_and_responses(found) for name, found in events.items()}


def info_text(summary, size, service_counts=None):
    """
    Return what `ros2 bag info` prints, rosbag2's layout line for line.

    Service event topics are not topics there: they are counted out of Messages and listed
    under Service information, with their event counts, or with service_counts (from
    read_service_counts: `--verbose`) their request and response counts.
    """
    events = [t for t in summary.topics if is_service_event_topic(t[0], t[1])]
    topics = [t for t in summary.topics if not is_service_event_topic(t[0], t[1])]
    names = [os.path.basename(f) for f in summary.files] or ['']
    duration = summary.duration
    lines = ['', f'Files:             {names[0]}']
    lines += [f'{INDENT}{name}' for name in names[1:]]
    lines += [
        f'Bag size:          {format_size(size)}',
        f'Storage id:        {summary.storage_id}',
        f"ROS Distro:        {summary.distro or 'unknown'}",
        f'Duration:          {duration // 10**9}.{duration % 10**9:09d}s',
        f'Start:             {format_time(summary.start)}',
        f'End:               {format_time(summary.start + duration)}',
        f'Messages:          {summary.count - sum(t[2] for t in events)}']
    rows = [f'Topic: {name} | Type: {msgtype} | Count: {count} | Serialization Format: {fmt}'
            for name, msgtype, count, fmt in topics] or ['']
    lines.append('Topic information: ' + f'\n{INDENT}'.join(rows))
    lines.append(f'Service:           {len(events)}')
    if service_counts is None:
        rows = [f'Service: {name} | Type: {msgtype} | Event Count: {topic[2]} | '
                f'Serialization Format: {topic[3]}'
                for topic, (name, msgtype) in ((t, _service(t)) for t in events)]
    else:
        rows = [f'Service: {name} | Type: {msgtype} | '
                f'Request Count: {service_counts[topic[0]][0]} | '
                f'Response Count: {service_counts[topic[0]][1]} | '
                f'Serialization Format: {topic[3]}'
                for topic, (name, msgtype) in ((t, _service(t)) for t in events)]
    # rosbag2 ends a list of services with an empty line, a bag without any right after the
    # title.
    text = '\n'.join(lines) + '\nService information: '
    if rows:
        text += f'\n{SERVICE_INDENT}'.join(rows) + '\n'
    return text + '\n'


def _info(args):
    summary = _summary(args.bag_path)
    if isinstance(summary, str):
        return summary
    if args.topic_name and args.verbose:
        print("Warning! You have set both the '-t' and '-v' parameters. The '-t' parameter "
              'will be ignored.')
    if args.topic_name and not args.verbose:
        for name, msgtype, _, _ in summary.topics:
            if not is_service_event_topic(name, msgtype):
                print(name)
        return 0
    counts = read_service_counts(args.bag_path, summary) if args.verbose else None
    if isinstance(counts, str):
        return counts
    size = sum(os.path.getsize(f) for f in summary.files if os.path.isfile(f))
    print(info_text(summary, size, counts), end='')
    return 0
