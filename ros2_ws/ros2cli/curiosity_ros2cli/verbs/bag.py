# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 bag info|reindex`; `ros2 bag record` and `play` live in bag_record.py, bag_play.py."""

import datetime
import os

from curiosity_ros2cli.verbs import bag_play
from curiosity_ros2cli.verbs import bag_record

INDENT = ' ' * 19  # width of 'Topic information: '


def add_command(commands):
    """Add `ros2 bag` and its verbs."""
    from curiosity_ros2cli.main import add_verbs
    verbs = add_verbs(commands, 'bag', 'Various rosbag related sub-commands')
    parser = verbs.add_parser('info', help='Print information about a bag to the screen')
    parser.add_argument('bag_path', help='Bag to open')
    parser.add_argument('-s', '--storage', default='', help='Storage implementation of bag '
                        '(accepted for compatibility; it is detected)')
    parser.set_defaults(func=_info)
    parser = verbs.add_parser('reindex', help='Reconstruct metadata file for a bag')
    parser.add_argument('bag_path', help='Bag to reindex')
    parser.add_argument('-s', '--storage', default='', help='Storage implementation of bag '
                        '(accepted for compatibility; MCAP only)')
    parser.set_defaults(func=_reindex)
    bag_play.add_verb(verbs)
    bag_record.add_verb(verbs)


def open_bag(path):
    """Open a bag with rosbags' Reader; an error string when missing, corrupt, unsupported."""
    from rosbags.rosbag2 import Reader
    if not os.path.exists(path):
        return f"ros2 bag: no bag at '{path}'"
    try:
        reader = Reader(path)
        reader.open()
    except Exception as exc:  # noqa: B902 (rosbags raises many kinds on corrupt input)
        detail = ' '.join(str(exc).split()) or type(exc).__name__
        if len(detail) > 160:
            detail = detail[:157] + '...'
        return f"ros2 bag: cannot read the bag '{path}': {detail}"
    return reader


def _reindex(args):
    # curiosity_core's recovery reads what it can of every MCAP file (a crashed recorder's
    # last file has no summary), rewrites the damaged ones and writes metadata.yaml.
    try:
        from curiosity_core.recovery import BagError, reindex
    except ImportError:
        return ('ros2 bag reindex: needs the curiosity_core package of this workspace '
                '(source ros2_ws/setup.bash)')
    if args.storage not in ('', 'mcap'):
        return f"ros2 bag reindex: storage '{args.storage}' is not supported (MCAP only)"
    try:
        for line in reindex(args.bag_path, any_bag=True):
            print(line)
    except (BagError, OSError) as error:
        return f'ros2 bag reindex: {error}'
    return 0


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


def _storage_files(reader, path):
    storage = reader.storage
    paths = getattr(storage, 'paths', None) or [getattr(storage, 'path', path)]
    if os.path.isdir(path):
        meta = os.path.join(path, 'metadata.yaml')
        try:
            import yaml
            with open(meta, encoding='utf-8') as handle:
                info = yaml.safe_load(handle)['rosbag2_bagfile_information']
            return [os.path.join(path, p) for p in info['relative_file_paths']], info
        except (OSError, KeyError, TypeError, ValueError):
            pass
    return [str(p) for p in paths], {}


def _info(args):
    reader = open_bag(args.bag_path)
    if isinstance(reader, str):
        return reader
    try:
        files, meta = _storage_files(reader, args.bag_path)
        size = sum(os.path.getsize(f) for f in files if os.path.isfile(f))
        storage_id = meta.get('storage_identifier') or os.path.splitext(files[0])[1].lstrip('.')
        count = reader.message_count
        start = reader.start_time if count else 0
        # rosbags' end_time lies one nanosecond after the last message; rosbag2 prints the last.
        duration = max(0, reader.end_time - 1 - start) if count else 0
        topics = sorted(reader.topics.items())
        print()
        names = [os.path.basename(f) for f in files] or ['']
        print(f'Files:             {names[0]}')
        for name in names[1:]:
            print(f'{INDENT}{name}')
        print(f'Bag size:          {format_size(size)}')
        print(f'Storage id:        {storage_id}')
        print(f"ROS Distro:        {meta.get('ros_distro') or reader.ros_distro or 'unknown'}")
        print(f'Duration:          {duration // 10**9}.{duration % 10**9:09d}s')
        print(f'Start:             {format_time(start)}')
        print(f'End:               {format_time(start + duration)}')
        print(f'Messages:          {count}')
        lines = []
        for topic, info in topics:
            fmt = {c.ext.serialization_format for c in info.connections
                   if hasattr(c.ext, 'serialization_format')} or {'cdr'}
            lines.append(f'Topic: {topic} | Type: {info.msgtype} | Count: {info.msgcount} | '
                         f"Serialization Format: {', '.join(sorted(fmt))}")
        print('Topic information: ' + f'\n{INDENT}'.join(lines))
        print('Service:           0')
        print('Service information: ')
    finally:
        reader.close()
    return 0
