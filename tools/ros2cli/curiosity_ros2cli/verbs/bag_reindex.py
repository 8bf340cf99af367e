# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 bag reindex PATH`: write a bag folder's metadata.yaml again from its MCAP files.

For any rosbag2 bag stored as MCAP, as rosbag2's reindex does it. Each *.mcap file of the folder
is read front to back with mcap's StreamReader, so a file whose writer died before writing its
summary and footer still counts as far as its records go. The .mcap files are only read, never
changed or removed. Of an existing readable metadata.yaml, custom_data, ros_distro and every key
that the files cannot tell are kept; an unreadable one is kept beside as metadata.yaml.bak.
"""

import os
import re

from curiosity_ros2cli import bagfiles
from mcap.exceptions import EndOfFile
from mcap.records import Channel
from mcap.records import Header
from mcap.records import Message
from mcap.records import Metadata
from mcap.records import Schema
from mcap.stream_reader import StreamReader
import yaml

MCAP_MAGIC = b'\x89MCAP0\r\n'
METADATA_VERSION = 9


class ReindexError(Exception):
    """A path that cannot be reindexed; the message names it and says what is wrong."""


def add_verb(verbs):
    """Add `ros2 bag reindex`."""
    parser = verbs.add_parser(
        'reindex', help='Reconstruct metadata file for a bag',
        description='Reconstruct the metadata.yaml of a bag folder from its MCAP files, read '
                    'as far as they go (a file whose recorder crashed has no summary). The '
                    'storage files are not changed.')
    parser.add_argument('bag_path', help='Bag to reindex')
    parser.add_argument('-s', '--storage', default='mcap', help='Storage implementation of bag '
                        '(MCAP only)')
    parser.set_defaults(func=_reindex)


class FileCount:
    """What one MCAP file holds, counted while it is read front to back."""

    def __init__(self, path):
        self.path = path
        self.per_topic = {}
        self.first_ns = None
        self.last_ns = None
        self.ended = None          # why reading stopped short of the footer (None: it did not)
        self.embedded = {}         # the file's own copy of the bag metadata, when it has one

    @property
    def messages(self):
        """Return how many messages were read."""
        return sum(self.per_topic.values())

    def add_message(self, topic, log_time):
        """Count one message of a topic received at log_time (ns)."""
        self.per_topic[topic] = self.per_topic.get(topic, 0) + 1
        self.first_ns = log_time if self.first_ns is None else min(self.first_ns, log_time)
        self.last_ns = log_time if self.last_ns is None else max(self.last_ns, log_time)

    def file_entry(self):
        """Return this file's entry of the metadata's `files` list."""
        start = self.first_ns or 0
        return {'path': os.path.basename(self.path),
                'starting_time': {'nanoseconds_since_epoch': start},
                'duration': {'nanoseconds': (self.last_ns or 0) - start},
                'message_count': self.messages}


def _natural_key(path):
    """Order bag_2.mcap before bag_10.mcap, as a split recording was written."""
    return [int(part) if part.isdigit() else part
            for part in re.split(r'(\d+)', os.path.basename(path))]


def _storage_files(folder):
    if not os.path.exists(folder):
        raise ReindexError(f'{folder}: no such bag folder')
    if not os.path.isdir(folder):
        raise ReindexError(f'{folder}: is not a folder (reindex takes the bag folder that holds '
                           'the .mcap files)')
    names = [n for n in os.listdir(folder) if n.endswith('.mcap')
             and os.path.isfile(os.path.join(folder, n))]
    if not names:
        raise ReindexError(f'{folder}: holds no MCAP storage file (*.mcap); reindex supports '
                           'the MCAP storage only')
    return sorted((os.path.join(folder, n) for n in names), key=_natural_key)


def _channel_topic(channel, schemas, topics):
    """Note a channel's topic description the first time the topic is seen; return its name."""
    if channel.topic not in topics:
        schema = schemas.get(channel.schema_id)
        topics[channel.topic] = {
            'type': schema.name if schema else '',
            'serialization_format': channel.message_encoding or 'cdr',
            'qos_text': channel.metadata.get('offered_qos_profiles', ''),
            'hash': channel.metadata.get('topic_type_hash', ''),
            'schema': schema,
        }
    return channel.topic


def _embedded_metadata(record):
    """Return the bag metadata a rosbag2 writer stores in the file at close, or {}."""
    try:
        found = yaml.safe_load(record.metadata.get('serialized_metadata', '')) or {}
    except yaml.YAMLError:
        return {}
    if isinstance(found, dict) and isinstance(found.get(bagfiles.INFORMATION_KEY), dict):
        found = found[bagfiles.INFORMATION_KEY]
    return found if isinstance(found, dict) else {}


def count_file(path, topics):
    """
    Read one MCAP file as far as it goes; return its FileCount.

    Topic descriptions of its channels are added to topics (name -> description). Raises
    ReindexError when the file is not a ROS 2 MCAP file at all.
    """
    counted = FileCount(path)
    with open(path, 'rb') as stream:
        head = stream.read(len(MCAP_MAGIC))
        if not head:
            counted.ended = 'the file is empty'
            return counted
        if head != MCAP_MAGIC[:len(head)]:
            raise ReindexError(f'{path}: is not an MCAP file (it does not start with the MCAP '
                               'magic bytes)')
        stream.seek(0)
        schemas, channel_topics = {}, {}
        try:
            for record in StreamReader(stream, validate_crcs=True).records:
                if isinstance(record, Message):
                    topic = channel_topics.get(record.channel_id)
                    if topic is not None:
                        counted.add_message(topic, record.log_time)
                elif isinstance(record, Channel):
                    channel_topics[record.id] = _channel_topic(record, schemas, topics)
                elif isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Header) and record.profile != 'ros2':
                    raise ReindexError(f"{path}: is an MCAP file of profile '{record.profile}', "
                                       "not a ROS 2 bag file (profile 'ros2')")
                elif isinstance(record, Metadata) and record.name == 'rosbag2':
                    counted.embedded = _embedded_metadata(record)
            # The records ran out at the footer and the closing magic: the file is whole.
        except EndOfFile:
            counted.ended = ('truncated: it ends without its MCAP summary and footer (its '
                             'writer did not close it, or it was cut short)')
        except ReindexError:
            raise
        except Exception as exc:  # noqa: B902 (a damaged record: bad CRC, bad compression, ...)
            reason = ' '.join(str(exc).split())[:120]
            counted.ended = (f'damaged: reading stopped at a bad record '
                             f'({type(exc).__name__}: {reason})')
    return counted


def _type_hash(description):
    """Return the RIHS01 hash of a topic's type: the recorded one, else one from its schema."""
    if description['hash']:
        return description['hash']
    schema = description['schema']
    if schema is None or schema.encoding != 'ros2msg':
        return ''
    try:
        from rosbags.typesys import get_types_from_msg
        from rosbags.typesys import get_typestore
        from rosbags.typesys import Stores
        store = get_typestore(Stores.EMPTY)
        store.register(get_types_from_msg(schema.data.decode('utf-8'), schema.name))
        return store.hash_rihs01(schema.name)
    except Exception:  # noqa: B902 (a definition rosbags cannot parse: no hash, as rosbag2)
        return ''


def _qos_v9(text):
    """Return a channel's offered QoS profiles (YAML text) in the version 9 metadata layout."""
    from rosbags.rosbag2.metadata import dump_qos_v9
    from rosbags.rosbag2.metadata import parse_qos
    try:
        return dump_qos_v9(parse_qos(text)) if text else []
    except Exception:  # noqa: B902 (unreadable profiles: record none)
        return []


def _topic_entries(topics, counts):
    totals = {}
    for counted in counts:
        for topic, number in counted.per_topic.items():
            totals[topic] = totals.get(topic, 0) + number
    entries = []
    for name, description in topics.items():
        entries.append({'topic_metadata': {
            'name': name, 'type': description['type'],
            'serialization_format': description['serialization_format'],
            'offered_qos_profiles': _qos_v9(description['qos_text']),
            'type_description_hash': _type_hash(description)},
            'message_count': totals.get(name, 0)})
    return entries


def _information(counts, topics, old):
    """Return the new rosbag2_bagfile_information: rebuilt keys first, then the old others."""
    stamped = [c for c in counts if c.messages]
    start = min((c.first_ns for c in stamped), default=0)
    end = max((c.last_ns for c in stamped), default=0)
    embedded = next((c.embedded for c in counts if c.embedded), {})
    information = {
        'version': METADATA_VERSION,
        'storage_identifier': 'mcap',
        'duration': {'nanoseconds': end - start},
        'starting_time': {'nanoseconds_since_epoch': start},
        'message_count': sum(c.messages for c in counts),
        'topics_with_message_count': _topic_entries(topics, counts),
        'compression_format': '',
        'compression_mode': '',
        'relative_file_paths': [os.path.basename(c.path) for c in counts],
        'files': [c.file_entry() for c in counts],
    }
    # An empty or missing value of the old file gives way to the one the files carry.
    fallback = {'custom_data': {}, 'ros_distro': os.environ.get('ROS_DISTRO', '')}
    for key, default in fallback.items():
        information[key] = old.get(key) or embedded.get(key) or default
    for key, value in old.items():
        information.setdefault(key, value)
    return information


def _old_information(folder, report):
    """Return what of the old metadata.yaml can be kept ({} if none); set aside a broken one."""
    try:
        return bagfiles.read_information(folder) or {}
    except ValueError as exc:
        path = os.path.join(folder, bagfiles.METADATA_FILE)
        os.replace(path, path + '.bak')
        report.append(f'{exc}; kept as {bagfiles.METADATA_FILE}.bak, nothing of it is reused')
        return {}


def _write_metadata(folder, information):
    path = os.path.join(folder, bagfiles.METADATA_FILE)
    partial = path + '.reindex-partial'
    with open(partial, 'w', encoding='utf-8') as handle:
        yaml.safe_dump({bagfiles.INFORMATION_KEY: information}, handle, sort_keys=False,
                       default_flow_style=False, allow_unicode=True)
    os.replace(partial, path)
    return path


def reindex(folder):
    """Rebuild folder/metadata.yaml from the folder's MCAP files; return the report lines."""
    paths = _storage_files(folder)
    topics, listed, report = {}, [], []
    for path in paths:
        counted = count_file(path, topics)
        if counted.ended is None:
            report.append(f'{path}: whole, {counted.messages} messages')
            listed.append(counted)
        elif counted.messages:
            report.append(f'{path}: {counted.ended}; read {counted.messages} messages up to '
                          'there')
            listed.append(counted)
        else:
            report.append(f'{path}: {counted.ended}; no message could be read, so it is left '
                          'out of the metadata (the file is kept)')
    if not listed:
        raise ReindexError(f'{folder}: none of its MCAP files holds a readable message')
    old = _old_information(folder, report)
    information = _information(listed, topics, old)
    written = _write_metadata(folder, information)
    kept = [key for key in ('custom_data', 'ros_distro') if old.get(key)]
    report.append(
        f"{written}: written from {len(listed)} file{'s' if len(listed) != 1 else ''}: "
        f"{information['message_count']} messages on {len(topics)} "
        f"topic{'s' if len(topics) != 1 else ''}"
        + (f" ({' and '.join(kept)} kept from the old metadata.yaml)" if kept else ''))
    if any(c.ended for c in listed):
        report.append('note: rosbag2 reads a file without its footer as far as it goes; '
                      'rosbags, which `ros2 bag play` of this venv uses, opens closed files only')
    return report


def _reindex(args):
    if args.storage not in ('', 'mcap'):
        return f"ros2 bag reindex: storage '{args.storage}' is not supported (MCAP only)"
    try:
        for line in reindex(args.bag_path):
            print(line)
    except (ReindexError, OSError) as exc:
        return f'ros2 bag reindex: {exc}'
    return 0
