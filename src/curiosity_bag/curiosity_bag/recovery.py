# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Make a run's bag folder whole again after a crash (like `ros2 bag reindex`), and check one.

    ros2 run curiosity_bag reindex bags/<run-id>

Reads every MCAP file of the folder -- the finished ones beside metadata.yaml and the one the
recorder was writing in .writing/ -- with mcap's non-seeking reader, as far as each goes; a file
without its summary (the recorder was killed) or cut short is rewritten, the way the recorder
writes (bag_writer.open_storage, write_message: a chunk a message, with its CRC, compressed as
the file was), from the records it holds; then metadata.yaml is rebuilt from the files
(custom_data is kept from the old metadata.yaml or, failing that, from a finished file's own
copy of it). Chunks may be uncompressed (older bags) or zstd (or lz4) compressed; a chunk
whose data no longer decompresses, or whose records' CRC does not match, is named and left out.

Bad input -- not a folder, no MCAP file, a file that is not MCAP, a bag of another project --
raises BagError, whose message names the file and what is wrong; the command prints it and
exits 1 (never a traceback).
"""

import dataclasses
import io
import pathlib
import re
import shutil
import sys
import zlib

from curiosity_bag.bag_layout import TOPICS, TURN_TOPIC
from curiosity_bag.bag_writer import (merge_metadata, open_storage, STAGING, write_message,
                                      write_metadata, zstd)
from curiosity_bag.cli import run_on_bags
from curiosity_bag.errors import BagError
from mcap.data_stream import ReadDataStream
from mcap.exceptions import EndOfFile, McapError
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, Message, MessageIndex, Metadata, Schema
from mcap.stream_reader import breakup_chunk, StreamReader
from rosbags.rosbag2.metadata import dump_qos_v9, parse_qos
from rosbags.typesys import get_types_from_msg, get_typestore, Stores
import yaml

BACKUP = '.reindex-backup'         # originals of the files reindex rewrote
MAGIC = b'\x89MCAP0\r\n'
FOOTER_START = b'\x02\x14\x00\x00\x00\x00\x00\x00\x00'


def _split_number(path):
    found = re.search(r'_(\d+)\.mcap$', path.name)
    return (int(found.group(1)) if found else -1, path.name)


def storage_problem(path):
    """Return what is wrong with one MCAP storage file (None when its ends look whole)."""
    path = pathlib.Path(path)
    if not path.is_file():
        return 'is missing'
    size = path.stat().st_size
    if size == 0:
        return 'is empty'
    with open(path, 'rb') as handle:
        head = handle.read(8)
        if head != MAGIC[:len(head)] or len(head) < 8:
            return ('is not an MCAP file (bad magic)' if head != MAGIC[:len(head)]
                    else 'is truncated (shorter than the MCAP magic)')
        if size < 8 + 37:
            return 'is truncated (no MCAP footer)'
        handle.seek(-37, 2)
        tail = handle.read(37)
    if tail[-8:] != MAGIC or tail[:9] != FOOTER_START:
        return 'is truncated or was not closed (no MCAP footer)'
    return None


class Scan:
    """What one MCAP file holds, read front to back as far as it goes."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.schemas = {}          # id -> Schema
        self.channels = {}         # id -> Channel
        self.messages = []         # (channel id, log time, data)
        self.custom_data = None    # from rosbags' serialized_metadata record, when present
        self.damaged = []          # what the damaged chunks held, and why (left out)
        self.compressions = set()  # of the chunks read ('' for none)
        self._unnamed = None       # the last chunk read, when undecodable: named as read on
        self.problem = None        # why reading stopped early (None: the file is whole)
        self.complete = False      # it has its footer
        self._read()

    def _read(self):
        with open(self.path, 'rb') as handle:
            data = handle.read()
        if not data:
            # A file the recorder had just opened when it died: nothing to lose, not an error.
            self.problem = 'is empty'
            return
        if data[:8] != MAGIC[:min(8, len(data))]:
            raise BagError(f'{self.path}: is not an MCAP file (bad magic)')
        try:
            for record in StreamReader(io.BytesIO(data), emit_chunks=True).records:
                if isinstance(record, Chunk):
                    self._chunk(record)
                else:
                    self._take(record)
            self._unnamed = None
            self.complete = storage_problem(self.path) is None
            if self.damaged and self.complete:
                self._summary_channels(data)
            self._drop_orphans()
            if not self.complete:
                self.problem = 'has no MCAP summary (not closed)'
            elif self.damaged:
                self.problem = 'has damaged chunks: ' + '; '.join(self.damaged)
        except EndOfFile:
            self.problem = (f'ends after {len(self.messages)} messages without its MCAP '
                            'summary (not closed, or cut short)')
            self._drop_orphans()
        except McapError as error:
            self.problem = (f'is corrupt after {len(self.messages)} messages '
                            f'({type(error).__name__}: {error})')
            self._resync(data)
            self._drop_orphans()
        except Exception as error:  # noqa: B902 - struct errors of a cut-off record
            self.problem = (f'is cut short after {len(self.messages)} messages '
                            f'({type(error).__name__}: {error})')
            self._resync(data)
            self._drop_orphans()

    def _resync(self, data):
        """Read every chunk the file's summary indexes, past a damaged one, if it has one."""
        try:
            summary = make_reader(io.BytesIO(data)).get_summary()
        except Exception:  # noqa: B902 - no readable summary: what the stream gave is all
            return
        if summary is None or not summary.chunk_indexes:
            return
        read_before = len(self.messages)
        self.messages, self.damaged = [], []
        self.schemas.update(summary.schemas)
        self.channels.update(summary.channels)
        unreadable = 0
        for index in summary.chunk_indexes:
            start = index.chunk_start_offset + 9          # past the opcode and the length
            try:
                chunk = Chunk.read(ReadDataStream(io.BytesIO(
                    data[start:index.chunk_start_offset + index.chunk_length])))
                self._chunk(chunk, dict.fromkeys(index.message_index_offsets))
            except Exception:  # noqa: B902 - a chunk whose framing is broken: left out
                unreadable += 1
        self.messages.sort(key=lambda m: m[1])
        self.problem += (f'; read again by its chunk index: {len(self.messages)} messages '
                         f'(the stream gave {read_before}), {unreadable} chunk(s) unreadable')

    def _summary_channels(self, data):
        """Take the channels a damaged chunk held (the first has them) from the summary."""
        try:
            summary = make_reader(io.BytesIO(data)).get_summary()
        except Exception:  # noqa: B902 - no readable summary: the stream's channels are all
            return
        if summary is not None:
            for key, schema in summary.schemas.items():
                self.schemas.setdefault(key, schema)
            for key, channel in summary.channels.items():
                self.channels.setdefault(key, channel)

    def _drop_orphans(self):
        """Leave out (and name) messages of a channel whose record was in a damaged chunk."""
        orphans = {}
        for message in self.messages:
            if message[0] not in self.channels:
                orphans[message[0]] = orphans.get(message[0], 0) + 1
        if orphans:
            self.messages = [m for m in self.messages if m[0] in self.channels]
            self.damaged += [f'{count} messages of channel {channel} (its channel record was '
                             'in a damaged chunk)' for channel, count in sorted(orphans.items())]

    def _take(self, record):
        if isinstance(record, MessageIndex):
            self._name_undecodable({record.channel_id: len(record.records)})
            return
        self._unnamed = None
        if isinstance(record, Schema):
            self.schemas[record.id] = record
        elif isinstance(record, Channel):
            self.channels[record.id] = record
        elif isinstance(record, Message):
            self.messages.append((record.channel_id, record.log_time, record.data))
        elif isinstance(record, Metadata) and record.name == 'rosbag2':
            self._custom_data(record.metadata.get('serialized_metadata', ''))

    def _chunk(self, chunk, channels=None):
        # A chunk written with a CRC (0 = none, as older files have) that no longer matches, or
        # whose compressed data no longer decompresses, holds bytes that changed on disk: its
        # messages are named and left out, never used. channels: {channel id: None} of its
        # messages, from the chunk index (the stream gives them in the message indexes after
        # the chunk).
        self.compressions.add(chunk.compression)
        self._unnamed = None
        try:
            data = _chunk_data(chunk)
            reason = None
        except Exception as error:  # noqa: B902 - zstd and lz4 raise kinds of their own
            reason = (f'its {chunk.compression} data does not decompress: '
                      f'{type(error).__name__}: {error}')
        if reason is None:
            plain = dataclasses.replace(chunk, compression='', data=data)
            if not chunk.uncompressed_crc or zlib.crc32(data) == chunk.uncompressed_crc:
                for record in breakup_chunk(plain):
                    self._take(record)
                return
            try:
                records = breakup_chunk(plain)
            except Exception:  # noqa: B902 - records too damaged to read: the chunk is named
                reason = 'its CRC does not match and its records do not parse'
        if reason is not None:
            self.damaged.append('')
            self._unnamed = {'at': len(self.damaged) - 1, 'chunk': chunk, 'reason': reason,
                             'counts': {}}
            self._name_undecodable(channels or {})
            return
        for record in records:
            if isinstance(record, Message):
                self.damaged.append(self._describe(record) + ' (its chunk CRC does not match)')
            else:
                self._take(record)
        self._unnamed = None

    def _name_undecodable(self, counts):
        """Name the undecodable chunk just read: {channel id: messages (None: unknown)}."""
        if self._unnamed is None:
            return
        known = self._unnamed['counts']
        for channel_id, count in counts.items():
            topic = self.topic(channel_id) if channel_id in self.channels else \
                f'channel {channel_id}'
            known[topic] = count
        chunk = self._unnamed['chunk']
        span = (f'logged at {chunk.message_start_time} ns'
                if chunk.message_start_time == chunk.message_end_time else
                f'logged from {chunk.message_start_time} to {chunk.message_end_time} ns')
        topics = ', '.join(known)
        if None not in known.values() and sum(known.values()) == 1:
            what = f'a {topics} message'
        elif None not in known.values() and known:
            what = f'{sum(known.values())} messages on {topics}'
        else:
            what = 'a chunk' + (f' of {topics} messages' if topics else '')
        self.damaged[self._unnamed['at']] = f"{what} {span} ({self._unnamed['reason']})"

    def _describe(self, message):
        topic = self.topic(message.channel_id) if message.channel_id in self.channels else \
            f'channel {message.channel_id}'
        what = f'a {topic} message logged at {message.log_time} ns'
        if topic == TURN_TOPIC and len(message.data) >= 24:
            # Turn: CDR header (4), stamp (8), frame_id (4 + n, padded to 4), then index.
            length = int.from_bytes(message.data[12:16], 'little')
            at = 16 + length + (-(16 + length) % 4)
            if at + 4 <= len(message.data):
                what += f" (turn {int.from_bytes(message.data[at:at + 4], 'little')})"
        return what

    def _custom_data(self, text):
        try:
            info = yaml.safe_load(text) or {}
            self.custom_data = info.get('custom_data') or None
        except yaml.YAMLError:
            pass

    def topic(self, channel_id):
        """Return the topic of a channel id."""
        return self.channels[channel_id].topic

    def check_project(self):
        """Raise BagError unless the file holds this project's turn topic."""
        topics = {c.topic: self.schemas[c.schema_id].name if c.schema_id in self.schemas
                  else '?' for c in self.channels.values()}
        if not topics and not self.messages:
            return
        if topics.get(TURN_TOPIC) != TOPICS[TURN_TOPIC][0]:
            shown = ', '.join(f'{t} ({n})' for t, n in sorted(topics.items())) or 'none'
            raise BagError(f'{self.path}: not a Curious Cozmo run bag (no {TURN_TOPIC} of type '
                           f'{TOPICS[TURN_TOPIC][0]}; its topics: {shown})')

    def file_record(self, name):
        """Return the per-file record merge_metadata takes."""
        counts = {}
        for channel_id, _, _ in self.messages:
            topic = self.topic(channel_id)
            counts[topic] = counts.get(topic, 0) + 1
        stamps = [stamp for _, stamp, _ in self.messages]
        return {'path': name, 'start_ns': min(stamps) if stamps else 0,
                'end_ns': max(stamps) if stamps else 0, 'counts': counts}


def _chunk_data(chunk):
    """Return a chunk's uncompressed records; raise when they do not decompress whole."""
    if chunk.compression == 'zstd':
        data = zstd.decompress(chunk.data)
    elif chunk.compression == 'lz4':
        import lz4.frame
        data = lz4.frame.decompress(chunk.data)
    elif chunk.compression:
        raise ValueError(f"unknown chunk compression '{chunk.compression}'")
    else:
        return chunk.data
    if len(data) != chunk.uncompressed_size:
        raise ValueError(f'{len(data)} bytes, not the {chunk.uncompressed_size} it says')
    return data


def _topic_info(scans):
    """Return {topic: metadata} of every channel in the scans, first seen first."""
    store = get_typestore(Stores.ROS2_JAZZY)
    topics = {}
    for scan in scans:
        for channel in scan.channels.values():
            if channel.topic in topics:
                continue
            schema = scan.schemas.get(channel.schema_id)
            msgtype = schema.name if schema else ''
            digest = ''
            if schema and schema.encoding == 'ros2msg':
                try:
                    if msgtype not in store.fielddefs:
                        store.register(get_types_from_msg(schema.data.decode(), msgtype))
                    digest = store.hash_rihs01(msgtype)
                except Exception:  # noqa: B902 - a schema rosbags cannot parse: no hash
                    digest = ''
            qos_text = channel.metadata.get('offered_qos_profiles', '')
            try:
                qos = parse_qos(yaml.safe_load(qos_text) or []) if qos_text else []
            except Exception:  # noqa: B902 - unreadable QoS: record none, as rosbag2 does
                qos = []
            topics[channel.topic] = {'type': msgtype, 'qos': qos, 'msgdef': (
                schema.data.decode() if schema else ''), 'hash': digest}
    return topics


def _rewrite(scan, target, topics):
    """Write the readable messages of a scan into a complete MCAP file at target."""
    staging = target.parent / STAGING / ('reindex-' + target.stem)
    shutil.rmtree(staging, ignore_errors=True)
    staging.parent.mkdir(parents=True, exist_ok=True)
    # Compressed as the file was: zstd if any of its chunks was compressed, else none.
    compression = 'zstd' if scan.compressions - {''} else ''
    writer = open_storage(staging / target.stem, {str(k): str(v) for k, v in
                                                  (scan.custom_data or {}).items()}, compression)
    connections = {}
    for channel_id, channel in scan.channels.items():
        meta = topics[channel.topic]
        connections[channel_id] = writer.add_connection(
            channel.topic, meta['type'], msgdef=meta['msgdef'], rihs01=meta['hash'] or 'RIHS01_',
            offered_qos_profiles=meta['qos'])
    for channel_id, stamp, data in scan.messages:
        write_message(writer, connections[channel_id], stamp, data)
    writer.close()
    written = staging / target.stem / f'{target.stem}.mcap'
    written.replace(target)
    shutil.rmtree(staging, ignore_errors=True)


def _old_custom_data(bag_dir):
    path = bag_dir / 'metadata.yaml'
    if not path.is_file():
        return None
    try:
        document = yaml.safe_load(path.read_text(encoding='utf-8')) or {}
        return document['rosbag2_bagfile_information'].get('custom_data') or None
    except (yaml.YAMLError, KeyError, TypeError, AttributeError, UnicodeDecodeError):
        return None


def reindex(bag_dir):
    """Rebuild a run bag's storage files and metadata.yaml; return the lines of a report."""
    bag_dir = pathlib.Path(bag_dir)
    if not bag_dir.is_dir():
        raise BagError(f'{bag_dir}: is not a folder')
    finished = sorted(bag_dir.glob('*.mcap'), key=_split_number)
    staged = sorted(bag_dir.glob(f'{STAGING}/*/*.mcap'), key=_split_number)
    if not finished and not staged:
        raise BagError(f'{bag_dir}: holds no MCAP storage file (*.mcap) to reindex')
    scans = [(path, Scan(path)) for path in finished + staged]
    for _, scan in scans:
        scan.check_project()
    topics = _topic_info(scan for _, scan in scans)
    custom_data = _old_custom_data(bag_dir)
    if custom_data is None:
        custom_data = next((s.custom_data for _, s in scans if s.custom_data), None) or {}
    report, files = [], []
    for path, scan in sorted(scans, key=lambda item: _split_number(item[0])):
        target = bag_dir / path.name
        if not scan.messages:
            report.append(f'{path}: no message could be read ({scan.problem or "empty"}); '
                          'left out')
            if path.parent != bag_dir:
                path.unlink()
            continue
        if scan.problem or path.parent != bag_dir:
            if path.parent == bag_dir:
                backup = bag_dir / BACKUP / path.name
                if not backup.exists():           # the first original is the one kept
                    backup.parent.mkdir(exist_ok=True)
                    shutil.copy2(path, backup)
                report.append(f'{path}: the original is kept as {backup}')
            for damaged in scan.damaged:
                report.append(f'{path}: left out {damaged}')
            _rewrite(scan, target, topics)
            if path.parent != bag_dir and path.exists():
                path.unlink()
            report.append(f'{path}: {scan.problem or "was being written"}; rewrote '
                          f'{len(scan.messages)} messages to {target.name}')
        else:
            report.append(f'{path}: whole, {len(scan.messages)} messages')
        files.append(scan.file_record(target.name))
    shutil.rmtree(bag_dir / STAGING, ignore_errors=True)
    files.sort(key=lambda f: _split_number(pathlib.Path(f['path'])))
    # Every topic of the layout is listed (as the recorder does), then any other found.
    topic_meta = {name: {'type': meta['type'], 'offered_qos_profiles': dump_qos_v9(meta['qos']),
                         'type_description_hash': meta['hash']}
                  for name, meta in topics.items()}
    write_metadata(bag_dir, merge_metadata(files, custom_data, topic_meta))
    turns = sum(f['counts'].get(TURN_TOPIC, 0) for f in files)
    total = sum(sum(f['counts'].values()) for f in files)
    report.append(f'{bag_dir / "metadata.yaml"}: rebuilt from {len(files)} files: '
                  f'{total} messages, {turns} turns')
    return report


def main(argv=None):
    """Reindex the folders given on the command line; exit 1 on bad input."""
    return run_on_bags('reindex', "Rebuild a run bag's storage files and metadata.yaml after a "
                       'crash (like `ros2 bag reindex`).', reindex, argv)


if __name__ == '__main__':
    sys.exit(main())
