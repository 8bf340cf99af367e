# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""What the bag tests read back from storage files: chunks, their records, the turn indices."""

from curiosity_bag.bag_writer import zstd
from curiosity_bag.synthetic import STORE
from curiosity_common.topics import TURN_TOPIC
from mcap.records import Chunk
from mcap.stream_reader import StreamReader
from rosbags.rosbag2 import Reader


def chunks(path):
    """Return the Chunk records of one MCAP file, in file order."""
    with open(path, 'rb') as handle:
        return [r for r in StreamReader(handle, emit_chunks=True).records
                if isinstance(r, Chunk)]


def chunk_records(chunk):
    """Return the uncompressed records of a chunk."""
    return zstd.decompress(chunk.data) if chunk.compression == 'zstd' else chunk.data


def turn_indices(bag):
    """Return the index of every Turn in a bag folder, read by rosbags, in log order."""
    with Reader(bag) as reader:
        wanted = [c for c in reader.connections if c.topic == TURN_TOPIC]
        return [STORE.deserialize_cdr(data, c.msgtype).index
                for c, _, data in reader.messages(connections=wanted)]
