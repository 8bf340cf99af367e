# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Damaged bags: chunk CRCs are written and checked; reindex keeps every readable message."""

import functools
import struct
import zlib

from bag_files import chunk_records, chunks
from curiosity_bag import synthetic
from curiosity_bag.bag_reader import RunBag
from curiosity_bag.bag_writer import BagWriter, zstd
from curiosity_bag.errors import BagError
from curiosity_bag.recovery import BACKUP, reindex
import pytest

TURNS = 30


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


def _payload(data, at):
    """Return (start, size) of the (compressed) records of the chunk record at offset at."""
    name_at = at + 9 + 8 + 8 + 8 + 4
    name_size = struct.unpack_from('<I', data, name_at)[0]
    size_at = name_at + 4 + name_size
    return size_at + 8, struct.unpack_from('<Q', data, size_at)[0]


def _change_a_value(data, at, compression):
    """Change a byte of the chunk at `at` so that it still decompresses, to other records."""
    start, size = _payload(data, at)
    if not compression:
        value = data.index(struct.pack('<f', 1.0), at)    # a value of its observed vector
        data[value:value + 4] = struct.pack('<f', 4.0)
        return
    original = zstd.decompress(bytes(data[start:start + size]))
    for position in range(start + size // 2, start + size):
        changed = bytearray(data[start:start + size])
        changed[position - start] ^= 0x10
        try:
            records = zstd.decompress(bytes(changed))
        except zstd.ZstdError:
            continue
        if len(records) == len(original) and records != original:
            data[position] ^= 0x10
            return
    raise AssertionError('no byte of the chunk changes its records and still decompresses')


@pytest.fixture(params=['', 'zstd'], ids=['plain', 'zstd'])
def bag(tmp_path, request, monkeypatch):
    monkeypatch.setattr(synthetic, 'BagWriter',
                        functools.partial(BagWriter, compression=request.param))
    path = tmp_path / 'run'
    synthetic.write_run(path, TURNS, split_turns=100, frames=False)
    return path


def test_every_chunk_carries_the_crc_of_itschunk_records(bag, request):
    found = chunks(next(bag.glob('*.mcap')))
    compression = '' if request.node.callspec.id == 'plain' else 'zstd'
    assert chunks and all(c.compression == compression for c in found)
    assert all(c.uncompressed_crc == zlib.crc32(chunk_records(c)) != 0 for c in found)


def test_a_changed_byte_in_a_turn_is_found_and_named_never_used(bag):
    path = next(bag.glob('*.mcap'))
    data = bytearray(path.read_bytes())
    compression = chunks(path)[0].compression
    _change_a_value(data, _turn_chunk_offset(path, 17), compression)
    path.write_bytes(bytes(data))
    with pytest.raises(BagError, match='checksum'):
        RunBag(bag).turns()
    report = '\n'.join(reindex(bag))
    assert 'left out a /curiosity/turn message' in report and '(turn 17)' in report, report
    assert (bag / BACKUP / path.name).read_bytes() == bytes(data)     # the original is kept
    assert [t.index for t in RunBag(bag).turns()] == [i for i in range(TURNS) if i != 17]
    assert {c.compression for c in chunks(path)} == {compression}    # rewritten as it was


def test_a_chunk_that_no_longer_decompresses_is_named_and_left_out(tmp_path, monkeypatch):
    monkeypatch.setattr(synthetic, 'BagWriter', functools.partial(BagWriter, compression='zstd'))
    bag = tmp_path / 'run'
    synthetic.write_run(bag, TURNS, split_turns=100, frames=False)
    path = next(bag.glob('*.mcap'))
    data = bytearray(path.read_bytes())
    start, _ = _payload(data, _turn_chunk_offset(path, 9))
    data[start:start + 4] = b'\0\0\0\0'                   # the zstd frame's magic number
    path.write_bytes(bytes(data))
    report = '\n'.join(reindex(bag))
    assert 'left out a /curiosity/turn message logged at 1000000001 ns (its zstd data does ' \
        'not decompress' in report, report
    assert [t.index for t in RunBag(bag).turns()] == [i for i in range(TURNS) if i != 9]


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
