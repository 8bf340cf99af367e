# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A rosbag2 folder of split MCAP files in which every written message survives a SIGKILL.

Layout (rosbag2's): bags/<run-id>/metadata.yaml (version 9) and <run-id>_<n>.mcap, n from 0.
Each file is written by rosbags' Writer (version 9, MCAP storage) in a staging folder,
bags/<run-id>/.writing/<run-id>_<n>/, and moved beside metadata.yaml when it is finished
(closed, with its summary, and fsync'ed); metadata.yaml is rewritten (atomically) at the open, at
each split and at the close, so it always describes the finished files.

Chunks: one message each, zstd-compressed by default (MCAP chunk compression 'zstd', level
ZSTD_LEVEL, through rosbags' own CompressionMode.STORAGE; rosbag2's mcap plugin writes such
chunks with its zstd presets); compression='' writes them uncompressed, as bags before it were.
Readers need nothing new: rosbags, mcap and `ros2 bag` decompress chunks themselves.

Crash safety: what a SIGKILL of the writing process may lose is at most the message whose
write() had not returned. rosbags buffers a chunk of up to 1 MiB in memory; we close the chunk
after every message (compressing it) and flush the file, so a message is in the kernel's page
cache when write() returns. The unfinished file then lacks its summary (and may end in part of
a chunk: the message being written): `curiosity_bag.recovery.reindex` rewrites it from the
records it can read and rebuilds metadata.yaml. (Closing the chunk uses rosbags' McapWriter's
close_chunk, chunk, compressor and file object, which are not public API: pinned by rosbags
0.11.x; the tests read the files back.) Each chunk carries the CRC-32 of its uncompressed
records, which rosbags' writer leaves 0, so that a damaged message is found by every reader
(rosbags, mcap, our recovery) instead of being used. A power loss is another matter: only a
finished file is fsync'ed.
"""

import functools
import os
import pathlib
import shutil
import struct
import sys
import zlib

from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer
import yaml

if sys.version_info >= (3, 14):
    from compression import zstd
else:
    from backports import zstd

STAGING = '.writing'

# MCAP chunk compressions the writer takes: '' (none) or 'zstd'.
COMPRESSIONS = ('', 'zstd')
# zstd level 1 (the mcap C++ writer's "Default"): writing a 230 kB camera frame takes ~0.5 ms
# at level 1 and ~1.8 ms at level 3 (rosbags' default), for a file 2 % larger
# (`python bench/bags.py` prints both).
ZSTD_LEVEL = 1


def file_stem(run_id, number):
    """Return the stem of a bag's n-th storage file, as rosbag2 names it."""
    return f'{run_id}_{number}'


def merge_metadata(files, custom_data, topics):
    """
    Return the metadata.yaml document of a bag made of finished storage files.

    files: per-file dicts {'path', 'start_ns', 'end_ns', 'counts': {topic: n}}, in order.
    topics: {topic: {'type', 'offered_qos_profiles', 'type_description_hash'}}, every topic of
    the bag (also those without messages), serialization_format cdr.
    """
    starts = [f['start_ns'] for f in files if sum(f['counts'].values())]
    ends = [f['end_ns'] for f in files if sum(f['counts'].values())]
    start = min(starts) if starts else 0
    end = max(ends) if ends else 0
    totals = {name: sum(f['counts'].get(name, 0) for f in files) for name in topics}
    info = {
        'version': 9,
        'storage_identifier': 'mcap',
        'duration': {'nanoseconds': max(0, end - start)},
        'starting_time': {'nanoseconds_since_epoch': start},
        'message_count': sum(totals.values()),
        'topics_with_message_count': [{
            'topic_metadata': {
                'name': name,
                'type': meta['type'],
                'serialization_format': 'cdr',
                'offered_qos_profiles': meta['offered_qos_profiles'],
                'type_description_hash': meta['type_description_hash'],
            },
            'message_count': totals[name],
        } for name, meta in topics.items()],
        # rosbag2's own file or message compression (rosbag2_compression), which these bags
        # never use. MCAP chunk compression belongs to the storage plugin and each chunk record
        # names it: rosbag2's mcap plugin (and rosbags' CompressionMode.STORAGE) leave these ''.
        'compression_format': '',
        'compression_mode': '',
        'relative_file_paths': [f['path'] for f in files],
        'files': [{
            'path': f['path'],
            'starting_time': {'nanoseconds_since_epoch': f['start_ns']},
            'duration': {'nanoseconds': max(0, f['end_ns'] - f['start_ns'])},
            'message_count': sum(f['counts'].values()),
        } for f in files],
        'custom_data': dict(custom_data) or None,
        'ros_distro': 'rosbags',
    }
    return {'rosbag2_bagfile_information': info}


def write_metadata(bag_dir, document):
    """Write metadata.yaml atomically (a reader never sees half a file)."""
    path = pathlib.Path(bag_dir) / 'metadata.yaml'
    tmp = path.with_suffix('.yaml.tmp')
    with open(tmp, 'w', encoding='utf-8') as out:
        yaml.safe_dump(document, out, sort_keys=False)
        out.flush()
        os.fsync(out.fileno())
    os.replace(tmp, path)


# A Chunk record: opcode (1 byte), record length (8), message start and end time (8 + 8),
# uncompressed size (8), then the uncompressed records' CRC-32 (4), which rosbags leaves 0; the
# compression's name and the (compressed) records follow, so the offset is the same for both.
CHUNK_CRC_OFFSET = 1 + 8 + 8 + 8 + 8


def _set_chunk_crc(handle, chunk_start, checksum):
    """Write the CRC of the chunk record that starts at chunk_start; return to the end."""
    end = handle.tell()
    handle.seek(chunk_start + CHUNK_CRC_OFFSET)
    handle.write(struct.pack('<I', checksum))
    handle.seek(end)


def open_storage(folder, custom_data=None, compression='zstd'):
    """
    Return an open rosbags Writer (version 9, MCAP) at folder; write to it with write_message.

    compression: the chunks', '' or 'zstd' (at ZSTD_LEVEL).
    """
    if compression not in COMPRESSIONS:
        raise ValueError(f"compression '{compression}' is not one of {COMPRESSIONS}")
    writer = Writer(folder, version=9, storage_plugin=StoragePlugin.MCAP)
    if compression == 'zstd':
        writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
    for key, value in (custom_data or {}).items():
        writer.set_custom_data(key, value)
    writer.open()
    if compression == 'zstd':
        # rosbags compresses at zstd's default level (3); ZSTD_LEVEL costs less a message.
        writer.storage.compressor = functools.partial(zstd.compress, level=ZSTD_LEVEL)
    return writer


def write_message(writer, connection, timestamp_ns, data):
    """
    Write one message as a chunk of its own, with its CRC, and flush the file.

    When this returns the message is in the page cache. writer: from open_storage. A message
    over rosbags' 1 MiB chunk limit is right too: rosbags' write() closes that chunk itself,
    and its records are still in the buffer it leaves behind.
    """
    storage = writer.storage
    chunk_start = storage.bio.tell()          # the last chunk was closed: this one starts here
    pending = storage.chunk
    writer.write(connection, timestamp_ns, data)
    if storage.chunk is pending:
        storage.close_chunk()
    _set_chunk_crc(storage.bio, chunk_start, zlib.crc32(pending.bio.getbuffer()))
    storage.bio.flush()


def header_stamp_ns(data):
    """Return the header stamp (ns) of a CDR message whose first field is a std_msgs/Header."""
    # Bytes 0-3: the CDR encapsulation (byte 1 odd: little endian); then sec int32, nanosec
    # uint32. Reading them directly costs nothing beside deserialising a 230 KB frame.
    if len(data) < 12:
        return None
    sec, nanosec = struct.unpack_from('<iI' if data[1] & 1 else '>iI', data, 4)
    return sec * 1_000_000_000 + nanosec


class BagWriter:
    """
    Writes serialized messages of fixed topics into a split rosbag2 MCAP folder.

    topics: {topic: (msgtype, [rosbags Qos])}; typestore: a rosbags Typestore that knows every
    msgtype. A file is finished once it holds `split_turns` messages on `turn_topic` (0: never)
    and a message of a later turn arrives, or once it holds `split_bytes` bytes (0: never), as
    rosbag2's --max-bag-size. "Later" is read from the messages' own header stamps: a turn's
    frame, observation and Turn share its stamp and its tree snapshot is stamped after it, but
    they travel on four topics and may arrive in any order (a 230 KB frame often comes after
    the small tree). So a turn's messages share a file however late its frame comes, and the
    next turn's first message on one of those topics (`turn_data_topics`, `turn_topic`,
    `tree_topic`) opens the next file: messages after the last turn stay in the last file.

    compression: the MCAP chunk compression, 'zstd' (default) or '' (none). Every message is a
    chunk of its own, with the CRC-32 of its records, and is in the page cache when write()
    returns: a SIGKILL loses at most the message being written (reindex recovers the rest).
    """

    def __init__(self, bag_dir, run_id, topics, typestore, custom_data=None, *,
                 turn_topic='/curiosity/turn', tree_topic='/curiosity/interest_tree',
                 turn_data_topics=('/curiosity/frame', '/curiosity/observation'),
                 split_turns=100, split_bytes=0, compression='zstd'):
        if compression not in COMPRESSIONS:
            raise ValueError(f"compression '{compression}' is not one of {COMPRESSIONS}")
        self.compression = compression
        self.bag_dir = pathlib.Path(bag_dir)
        self.run_id = run_id
        self.typestore = typestore
        self.custom_data = {str(k): str(v) for k, v in (custom_data or {}).items()}
        self.turn_topic = turn_topic
        self.tree_topic = tree_topic
        # Only a turn's own messages open the next file; the rest (ground truth of stream
        # frames, the lexicon) goes into the file being written.
        self.turn_data_topics = frozenset(turn_data_topics) | {turn_topic, tree_topic}
        self.split_turns = split_turns
        self.split_bytes = split_bytes
        self.topics = {}
        for topic, (msgtype, qos) in topics.items():
            msgdef, _ = typestore.generate_msgdef(msgtype, ros_version=2)
            fields = typestore.fielddefs[msgtype][1]
            stamped = bool(fields) and fields[0][0] == 'header'
            self.topics[topic] = {'type': msgtype, 'qos': list(qos), 'msgdef': msgdef,
                                  'hash': typestore.hash_rihs01(msgtype), 'stamped': stamped}
        self.finished = []            # per-file records for merge_metadata
        self.counts = dict.fromkeys(self.topics, 0)
        self._writer = None
        self._connections = {}
        self._file = None             # the record of the file being written
        self._number = 0
        if self.bag_dir.exists():
            raise FileExistsError(f'{self.bag_dir} exists already; a bag is never overwritten')
        self.bag_dir.mkdir(parents=True)
        self._write_metadata()

    @property
    def message_count(self):
        """Return the number of messages written so far."""
        return sum(self.counts.values())

    def _topic_metadata(self):
        from rosbags.rosbag2.metadata import dump_qos_v9
        return {topic: {'type': meta['type'],
                        'offered_qos_profiles': dump_qos_v9(meta['qos']),
                        'type_description_hash': meta['hash']}
                for topic, meta in self.topics.items()}

    def _write_metadata(self):
        write_metadata(self.bag_dir, merge_metadata(self.finished, self.custom_data,
                                                    self._topic_metadata()))

    def _open_file(self):
        stem = file_stem(self.run_id, self._number)
        self._number += 1
        writer = open_storage(self.bag_dir / STAGING / stem, self.custom_data, self.compression)
        self._connections = {
            topic: writer.add_connection(topic, meta['type'], msgdef=meta['msgdef'],
                                         rihs01=meta['hash'], offered_qos_profiles=meta['qos'])
            for topic, meta in self.topics.items()}
        self._writer = writer
        self._file = {'path': f'{stem}.mcap', 'start_ns': 2**63 - 1, 'end_ns': 0,
                      'counts': {}, 'turns': 0, 'last_turn_ns': -1, 'snapshot_after_it': False}

    def write(self, topic, timestamp_ns, data):
        """Write one serialized (CDR) message; it is in the page cache when this returns."""
        if topic not in self.topics:
            raise KeyError(f"topic '{topic}' is not one of the bag's: {sorted(self.topics)}")
        stamp = header_stamp_ns(data) if self.topics[topic]['stamped'] else None
        if self._split_due() and self._starts_a_later_turn(topic, stamp):
            self.split()
        if self._writer is None:
            self._open_file()
        write_message(self._writer, self._connections[topic], timestamp_ns, data)
        record = self._file
        record['start_ns'] = min(record['start_ns'], timestamp_ns)
        record['end_ns'] = max(record['end_ns'], timestamp_ns)
        record['counts'][topic] = record['counts'].get(topic, 0) + 1
        self.counts[topic] += 1
        if topic == self.turn_topic:
            record['turns'] += 1
        if stamp is not None and topic == self.turn_topic and stamp > record['last_turn_ns']:
            record['last_turn_ns'], record['snapshot_after_it'] = stamp, False
        elif stamp is not None and topic == self.tree_topic and stamp > record['last_turn_ns']:
            record['snapshot_after_it'] = True
        if self.split_bytes and self._writer.storage.bio.tell() >= self.split_bytes:
            self.split()

    def _starts_a_later_turn(self, topic, stamp):
        # Stamped after the file's last turn: its snapshot (stamped after it) if none came yet,
        # else the next turn's frame, observation, Turn or snapshot.
        if topic not in self.turn_data_topics or stamp is None \
                or stamp <= self._file['last_turn_ns']:
            return False
        return topic != self.tree_topic or self._file['snapshot_after_it']

    def _split_due(self):
        return bool(self._file and self.split_turns
                    and self._file['turns'] >= self.split_turns)

    def split(self):
        """Finish the file being written (if any); the next message starts a new one."""
        if self._writer is None:
            return
        writer, record = self._writer, self._file
        self._writer, self._file = None, None
        staging = writer.path
        writer.close()
        source = staging / record['path']
        with open(source, 'rb') as handle:
            os.fsync(handle.fileno())
        os.replace(source, self.bag_dir / record['path'])
        shutil.rmtree(staging, ignore_errors=True)
        self.finished.append(record)
        self._write_metadata()

    def close(self):
        """Finish the last file and write the final metadata.yaml."""
        self.split()
        shutil.rmtree(self.bag_dir / STAGING, ignore_errors=True)
        self._write_metadata()
