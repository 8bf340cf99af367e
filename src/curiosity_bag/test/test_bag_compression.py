# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
zstd chunks (the default) and plain ones: every reader reads them; a SIGKILL loses at most one.

The bound under test: a message whose BagWriter.write() returned is in the file (the page
cache) and comes back through reindex; what a SIGKILL of the writer may lose is the message it
was writing, nothing before it.
"""

import os
import pathlib
import shutil
import signal
import struct
import subprocess
import sys
import zlib

from bag_files import chunk_records, chunks, turn_indices
from curiosity_bag.bag_layout import bag_topics
from curiosity_bag.bag_reader import RunBag
from curiosity_bag.bag_writer import BagWriter, CHUNK_CRC_OFFSET, STAGING
from curiosity_bag.recovery import reindex, Scan
from curiosity_bag.synthetic import frame_cdr, info, STORE, turn_cdr
from curiosity_common.topics import FRAME_TOPIC, TURN_TOPIC
from mcap.reader import make_reader
from mcap.records import Message, Metadata
from mcap.stream_reader import StreamReader
import numpy as np
import pytest
from rosbags.rosbag2 import Reader
import yaml

FRAME_BYTES = 320 * 240 * 3


def camera_frame(index, rng):
    """Return a 230 kB rgb8 frame (CDR) with some texture: it compresses, but not to nothing."""
    cdr = bytearray(frame_cdr(index, (320, 240)))
    pixels = np.repeat(rng.integers(0, 64, FRAME_BYTES // 4, dtype=np.uint8), 4)
    cdr[-FRAME_BYTES:] = pixels.tobytes()
    return bytes(cdr)


def write_turns(path, turns, compression='zstd', split_turns=10, close=True, seed=0):
    """Write `turns` turns, a textured frame and a Turn each; return the writer."""
    rng = np.random.default_rng(seed)
    writer = BagWriter(path, path.name, bag_topics(), STORE, info(), split_turns=split_turns,
                       compression=compression)
    for index in range(turns):
        writer.write(FRAME_TOPIC, (index + 1) * 10**8, camera_frame(index, rng))
        writer.write(TURN_TOPIC, (index + 1) * 10**8 + 1, turn_cdr(index))
    if close:
        writer.close()
    return writer


def test_zstd_is_the_default_and_each_chunk_holds_one_message_with_its_crc(tmp_path):
    bag = tmp_path / 'run'
    write_turns(bag, 12)
    files = sorted(bag.glob('*.mcap'))
    assert [f.name for f in files] == ['run_0.mcap', 'run_1.mcap']
    for path in files:
        found = chunks(path)
        assert found and {c.compression for c in found} == {'zstd'}
        assert all(c.uncompressed_crc == zlib.crc32(chunk_records(c)) != 0 for c in found)
        assert all(c.message_start_time == c.message_end_time for c in found)
        assert all(len(c.data) < c.uncompressed_size for c in found)


def test_every_reader_reads_the_compressed_bag(tmp_path):
    bag = tmp_path / 'run'
    write_turns(bag, 12)
    assert turn_indices(bag) == list(range(12))                           # rosbags
    run = RunBag(bag)
    assert [t.index for t in run.turns()] == list(range(12))              # the project's reader
    frames = [m for _, _, m in run.messages({FRAME_TOPIC})]
    assert len(frames) == 12 and len(frames[0].data) == FRAME_BYTES
    count = 0
    for path in sorted(bag.glob('*.mcap')):
        with open(path, 'rb') as handle:                                  # mcap, CRCs checked
            count += sum(1 for _ in make_reader(handle, validate_crcs=True).iter_messages())
        with open(path, 'rb') as handle:
            count -= sum(isinstance(r, Message) for r in StreamReader(
                handle, validate_crcs=True).records)
        scan = Scan(path)                                                  # our recovery
        assert scan.problem is None and scan.compressions == {'zstd'}
    assert count == 0
    if shutil.which('ros2') is None:
        pytest.skip('no ros2 command (source ros2_ws/setup.bash)')
    shown = subprocess.run(['ros2', 'bag', 'info', str(bag / 'run_0.mcap')],
                           capture_output=True, text=True, timeout=60)
    assert shown.returncode == 0 and 'Messages:          20' in shown.stdout, shown


def test_the_metadata_names_no_rosbag2_compression(tmp_path):
    # rosbag2's compression_format/compression_mode are for its own file and message
    # compression; chunk compression is the MCAP storage's and each chunk record names it.
    bag = tmp_path / 'run'
    write_turns(bag, 3)
    document = yaml.safe_load((bag / 'metadata.yaml').read_text())
    information = document['rosbag2_bagfile_information']
    assert (information['compression_format'], information['compression_mode']) == ('', '')
    with open(bag / 'run_0.mcap', 'rb') as handle:
        embedded = next(r for r in StreamReader(handle).records
                        if isinstance(r, Metadata) and r.name == 'rosbag2')
    inner = yaml.safe_load(embedded.metadata['serialized_metadata'])   # rosbag2's, unwrapped
    assert (inner['compression_format'], inner['compression_mode']) == ('', '')


def test_compression_can_be_turned_off_and_anything_else_is_refused(tmp_path):
    plain, packed = tmp_path / 'plain', tmp_path / 'packed'
    write_turns(plain, 5, compression='')
    write_turns(packed, 5)
    found = chunks(plain / 'plain_0.mcap')
    assert {c.compression for c in found} == {''}
    assert all(c.uncompressed_crc == zlib.crc32(c.data) != 0 for c in found)
    assert turn_indices(plain) == turn_indices(packed) == list(range(5))
    size = {bag.name: (bag / f'{bag.name}_0.mcap').stat().st_size for bag in (plain, packed)}
    assert size['packed'] < 0.75 * size['plain'], size
    with pytest.raises(ValueError, match="compression 'lz4' is not one of"):
        BagWriter(tmp_path / 'lz4', 'lz4', bag_topics(), STORE, info(), compression='lz4')
    assert not (tmp_path / 'lz4').exists()


def test_a_message_over_the_chunk_limit_gets_its_crc_too(tmp_path):
    # rosbags closes a chunk of more than 1 MiB inside write(); write_message still sets the
    # CRC of that chunk and the next message gets a chunk of its own.
    bag = tmp_path / 'run'
    writer = BagWriter(bag, 'run', bag_topics(), STORE, info(), split_turns=0)
    writer.write(FRAME_TOPIC, 10**8, frame_cdr(0, (1024, 512)))              # 1.5 MiB
    writer.write(TURN_TOPIC, 10**8 + 1, turn_cdr(0))
    writer.close()
    found = chunks(bag / 'run_0.mcap')
    assert len(found) == 2 and found[0].uncompressed_size > 2**20
    assert all(c.uncompressed_crc == zlib.crc32(chunk_records(c)) != 0 for c in found)
    assert turn_indices(bag) == [0]


@pytest.mark.parametrize('compression', ['', 'zstd'])
def test_reindex_rewrites_a_file_as_it_was_written(tmp_path, compression):
    bag = tmp_path / 'run'
    write_turns(bag, 15, compression=compression, close=False)           # as if killed
    report = reindex(bag)
    assert any(f'{STAGING}/run_1/run_1.mcap: ends after 10 messages' in line
               and 'rewrote 10 messages' in line for line in report), report
    assert turn_indices(bag) == list(range(15)) and not (bag / STAGING).exists()
    rewritten = chunks(bag / 'run_1.mcap')
    assert {c.compression for c in rewritten} == {compression}
    assert all(c.uncompressed_crc == zlib.crc32(chunk_records(c)) != 0 for c in rewritten)
    assert len(rewritten) == 10                                          # one message a chunk


def _chunk_crc_at(data, end):
    """Return the offset of the CRC of the last chunk record that starts before end."""
    offset, last = 8, None
    while offset < end:
        opcode, length = data[offset], struct.unpack_from('<Q', data, offset + 1)[0]
        if opcode == 0x06:
            last = offset
        offset += 9 + length
    return last + CHUNK_CRC_OFFSET


def test_a_file_cut_anywhere_in_its_last_message_keeps_every_message_before_it(tmp_path):
    # What a SIGKILL can leave of the file being written: any prefix of it (the kernel has
    # what write() calls gave it), or the whole last chunk before its CRC was set (0: none).
    bag = tmp_path / 'run'
    writer = BagWriter(bag, 'run', bag_topics(), STORE, info(), split_turns=0)
    staged = bag / STAGING / 'run_0' / 'run_0.mcap'
    sizes, messages = [], [(FRAME_TOPIC, frame_cdr(i)) if k == 0 else (TURN_TOPIC, turn_cdr(i))
                           for i in range(3) for k in range(2)]
    for number, (topic, data) in enumerate(messages):
        writer.write(topic, 10**8 + number, data)
        sizes.append(staged.stat().st_size)              # on disk (page cache) on return
    whole = staged.read_bytes()
    cut = tmp_path / 'cut.mcap'
    for written in (len(messages) - 1, len(messages)):  # while writing the last two messages
        before = sizes[written - 2]
        for end in range(before, sizes[written - 1] + 1):
            cut.write_bytes(whole[:end])
            read = len(Scan(cut).messages)
            assert read == written - 1 or (read == written and end > before), (end, read)
        assert read == written
        unset = bytearray(whole[:sizes[written - 1]])
        at = _chunk_crc_at(unset, len(unset))
        unset[at:at + 4] = bytes(4)
        cut.write_bytes(bytes(unset))
        assert len(Scan(cut).messages) == written
    writer.close()


CHILD = r"""
import pathlib
import sys

import numpy as np
from curiosity_bag.bag_layout import bag_topics
from curiosity_bag.bag_writer import BagWriter
from curiosity_bag.synthetic import info, STORE, turn_cdr
from curiosity_common.topics import FRAME_TOPIC, TURN_TOPIC
sys.path.insert(0, sys.argv[2])
from test_bag_compression import camera_frame

path = pathlib.Path(sys.argv[1])
writer = BagWriter(path, path.name, bag_topics(), STORE, info(), split_turns=7)
rng = np.random.default_rng(1)
index = 0
while True:
    writer.write(FRAME_TOPIC, (index + 1) * 10**8, camera_frame(index, rng))
    print('frame', index, flush=True)
    writer.write(TURN_TOPIC, (index + 1) * 10**8 + 1, turn_cdr(index))
    print('turn', index, flush=True)
    index += 1
"""


@pytest.mark.parametrize('after', [1, 9, 16, 31])
def test_sigkill_after_n_acknowledged_writes_loses_none_of_them(tmp_path, after):
    # A separate process writes 230 kB zstd frames and Turns and says so after each write()
    # returned; it is killed (SIGKILL) once `after` writes were acknowledged, most often in
    # the middle of the next one, sometimes at a split.
    bag = tmp_path / 'run'
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    errors = tmp_path / 'child.err'
    with errors.open('wb') as stderr:
        child = subprocess.Popen([sys.executable, '-c', CHILD, str(bag),
                                  str(pathlib.Path(__file__).parent)],
                                 stdout=subprocess.PIPE, stderr=stderr, env=env)
    acknowledged = []
    try:
        while len(acknowledged) < after:
            line = child.stdout.readline()
            assert line, errors.read_text()
            acknowledged.append(line.split())
    finally:
        child.send_signal(signal.SIGKILL)
        # Through the same buffered reader: readline() may have read lines ahead, which
        # communicate() (reading the pipe itself) would skip.
        rest = child.stdout.read()
        child.wait(timeout=30)
    acknowledged += [line.split() for line in rest.splitlines()]    # written before the kill
    assert child.returncode == -signal.SIGKILL
    reindex(bag)
    recovered = []
    with Reader(bag) as reader:
        for connection, stamp, data in reader.messages():
            kind = b'frame' if connection.topic == FRAME_TOPIC else b'turn'
            recovered.append([kind, str((stamp - 10**8) // 10**8).encode()])
            if kind == b'frame':
                assert len(STORE.deserialize_cdr(data, connection.msgtype).data) == FRAME_BYTES
    # Every acknowledged write is back, in order; at most the one being written is extra.
    assert recovered[:len(acknowledged)] == acknowledged
    assert len(recovered) - len(acknowledged) <= 1
    assert all(c.compression == 'zstd' for path in bag.glob('*.mcap') for c in chunks(path))
