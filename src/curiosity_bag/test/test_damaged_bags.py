# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Damaged bags: chunk CRCs are written and checked; reindex keeps every readable message."""

import struct
import zlib

from curiosity_bag.bag_reader import RunBag
from curiosity_bag.errors import BagError
from curiosity_bag.recovery import BACKUP, reindex
from curiosity_bag.synthetic import write_run
from mcap.records import Chunk
from mcap.stream_reader import StreamReader
import pytest

TURNS = 30


def _chunks(path):
    with open(path, 'rb') as handle:
        return [r for r in StreamReader(handle, emit_chunks=True).records
                if isinstance(r, Chunk)]


def _turn_chunk_offset(path, turn):
    """Return the file offset of the chunk of turn (one message a chunk, logged as written)."""
    data, offset = path.read_bytes(), 8
    log_time = (turn + 1) * 10**8 + 1                     # as synthetic.write_run logs turns
    while offset < len(data) - 9:
        opcode, length = data[offset], struct.unpack_from('<Q', data, offset + 1)[0]
        if opcode == 0x06 and struct.unpack_from('<Q', data, offset + 9)[0] == log_time:
            return offset
        offset += 9 + length
    raise AssertionError(f'no chunk of turn {turn}')


@pytest.fixture
def bag(tmp_path):
    path = tmp_path / 'run'
    write_run(path, TURNS, split_turns=100, frames=False)
    return path


def test_every_chunk_carries_the_crc_of_its_records(bag):
    chunks = _chunks(next(bag.glob('*.mcap')))
    assert chunks and all(c.uncompressed_crc == zlib.crc32(c.data) != 0 for c in chunks)


def test_a_changed_byte_in_a_turn_is_found_and_named_never_used(bag):
    path = next(bag.glob('*.mcap'))
    data = bytearray(path.read_bytes())
    at = _turn_chunk_offset(path, 17)
    value = data.index(struct.pack('<f', 1.0), at)        # a value of its observed vector
    data[value:value + 4] = struct.pack('<f', 4.0)
    path.write_bytes(bytes(data))
    with pytest.raises(BagError, match='checksum'):
        RunBag(bag).turns()
    report = '\n'.join(reindex(bag))
    assert 'left out a /curiosity/turn message' in report and '(turn 17)' in report, report
    assert (bag / BACKUP / path.name).read_bytes() == bytes(data)     # the original is kept
    assert [t.index for t in RunBag(bag).turns()] == [i for i in range(TURNS) if i != 17]


def test_a_broken_chunk_length_loses_nothing(bag):
    # The stream reader cannot step past a record whose length is wrong; the file's summary
    # still indexes every chunk (and the chunk's own fields are intact), so reindex reads
    # every message through it.
    path = next(bag.glob('*.mcap'))
    data = bytearray(path.read_bytes())
    at = _turn_chunk_offset(path, 12)
    data[at + 1:at + 9] = struct.pack('<Q', 2**40)
    path.write_bytes(bytes(data))
    report = '\n'.join(reindex(bag))
    assert 'read again by its chunk index' in report, report
    assert [t.index for t in RunBag(bag).turns()] == list(range(TURNS))
