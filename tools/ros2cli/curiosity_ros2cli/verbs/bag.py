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

INDENT = ' ' * 19  # width of 'Topic information: '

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


def _info(args):
    summary = _summary(args.bag_path)
    if isinstance(summary, str):
        return summary
    size = sum(os.path.getsize(f) for f in summary.files if os.path.isfile(f))
    print()
    names = [os.path.basename(f) for f in summary.files] or ['']
    print(f'Files:             {names[0]}')
    for name in names[1:]:
        print(f'{INDENT}{name}')
    print(f'Bag size:          {format_size(size)}')
    print(f'Storage id:        {summary.storage_id}')
    print(f"ROS Distro:        {summary.distro or 'unknown'}")
    duration = summary.duration
    print(f'Duration:          {duration // 10**9}.{duration % 10**9:09d}s')
    print(f'Start:             {format_time(summary.start)}')
    print(f'End:               {format_time(summary.start + duration)}')
    print(f'Messages:          {summary.count}')
    lines = [f'Topic: {name} | Type: {msgtype} | Count: {count} | Serialization Format: {fmt}'
             for name, msgtype, count, fmt in summary.topics]
    print('Topic information: ' + f'\n{INDENT}'.join(lines))
    print('Service:           0')
    print('Service information: ')
    return 0
