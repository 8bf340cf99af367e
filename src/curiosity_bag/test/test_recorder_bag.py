# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The bag writer, the reindex command and the bag checks, without ROS (rosbags and mcap)."""

import multiprocessing
import os
import signal

from bag_files import turn_indices
from curiosity_bag.bag_layout import bag_topics
from curiosity_bag.bag_reader import RunBag
from curiosity_bag.bag_writer import BagWriter, STAGING
from curiosity_bag.recovery import BagError, main as reindex_main, reindex
from curiosity_bag.synthetic import frame_cdr, info, message, STORE, T, turn_cdr, write_run
from curiosity_common.topics import FRAME_TOPIC, GROUND_TRUTH_TOPIC, TREE_TOPIC, TURN_TOPIC
from mcap.reader import make_reader
import pytest
from rosbags.rosbag2 import Reader, StoragePlugin, Writer


def test_a_late_frame_stays_with_its_turn_and_a_later_turn_opens_the_next_file(tmp_path):
    # Four topics arrive in any order: here each turn's frame comes after its tree snapshot.
    writer = BagWriter(tmp_path / 'run', 'run', bag_topics(), STORE, info(), split_turns=2)
    for index in range(5):
        stamp = (index + 1) * 10**8
        tree = message(STORE, 'curiosity_msgs/msg/InterestTree', turn_index=index,
                       header={'stamp': {'sec': 0, 'nanosec': stamp + 1000}})
        writer.write(TURN_TOPIC, stamp + 1, turn_cdr(index))
        writer.write(TREE_TOPIC, stamp + 2, bytes(STORE.serialize_cdr(
            tree, 'curiosity_msgs/msg/InterestTree')))
        writer.write(FRAME_TOPIC, stamp + 3, frame_cdr(index))
    # The bridge's ground truth goes on after the last turn: it opens no file of its own.
    truth = message(STORE, 'curiosity_msgs/msg/GroundTruth',
                    header={'stamp': {'sec': 9, 'nanosec': 0}})
    writer.write(GROUND_TRUTH_TOPIC, 10**10, bytes(STORE.serialize_cdr(
        truth, 'curiosity_msgs/msg/GroundTruth')))
    writer.close()
    files = sorted((tmp_path / 'run').glob('*.mcap'))
    assert [f.name for f in files] == ['run_0.mcap', 'run_1.mcap', 'run_2.mcap']
    for number, path in enumerate(files):
        with open(path, 'rb') as handle:
            topics = [channel.topic for _, channel, _ in make_reader(handle).iter_messages()]
        expected = [TURN_TOPIC, TREE_TOPIC, FRAME_TOPIC] * (1 if number == 2 else 2)
        assert topics == expected + ([GROUND_TRUTH_TOPIC] if number == 2 else []), topics


def test_a_split_bag_reads_back_with_rosbags_and_mcap(tmp_path):
    bag = tmp_path / 'run'
    write_run(bag, 25, split_turns=10)
    names = sorted(p.name for p in bag.iterdir())
    assert names == ['metadata.yaml', 'run_0.mcap', 'run_1.mcap', 'run_2.mcap']
    assert turn_indices(bag) == list(range(25))
    with Reader(bag) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        assert counts[TURN_TOPIC] == 25 and counts[FRAME_TOPIC] == 25
        assert reader.message_count == 50
    turns = 0
    for name in names[1:]:
        with open(bag / name, 'rb') as handle:
            mcap = make_reader(handle)
            summary = mcap.get_summary()
            channel = next(i for i, c in summary.channels.items() if c.topic == TURN_TOPIC)
            turns += summary.statistics.channel_message_counts[channel]
            assert summary.schemas[summary.channels[channel].schema_id].name == \
                'curiosity_msgs/msg/Turn'
    assert turns == 25
    run = RunBag(bag)
    assert run.info['seed'] == '0' and run.info['preset'] == 'experiment2'
    assert [t.index for t in run.turns()] == list(range(25))


def test_qos_of_the_layout_matches_the_publishers():
    from curiosity_bag.bag_layout import TOPICS
    from curiosity_common.ros import qos
    for topic, profile in (('/curiosity/run_info', qos.RUN_INFO_QOS),
                           ('/curiosity/turn', qos.TURN_PUBLISHER_QOS),
                           ('/curiosity/interest_tree', qos.TREE_PUBLISHER_QOS),
                           ('/curiosity/observation', qos.TURN_DATA_QOS),
                           ('/curiosity/frame', qos.TURN_DATA_QOS)):
        depth, latched = TOPICS[topic][1]
        assert profile.depth == depth, topic
        assert (profile.durability.name == 'TRANSIENT_LOCAL') == latched, topic
        assert profile.reliability.name == 'RELIABLE'


def _writer_child(path, pipe):
    """Write turns forever, reporting each one after write() returned."""
    writer = BagWriter(path, path.name, bag_topics(), STORE, info(), split_turns=7)
    index = 0
    while True:
        writer.write(FRAME_TOPIC, (index + 1) * 10**8, frame_cdr(index, (160, 120)))
        writer.write(TURN_TOPIC, (index + 1) * 10**8 + 1, turn_cdr(index))
        os.write(pipe, f'{index}\n'.encode())
        index += 1


@pytest.mark.parametrize('after', [3, 18])
def test_sigkill_mid_run_then_reindex_gets_every_written_turn_back(tmp_path, after):
    bag = tmp_path / 'run'
    read_end, write_end = os.pipe()
    context = multiprocessing.get_context('fork')
    child = context.Process(target=_writer_child, args=(bag, write_end))
    child.start()
    seen, buffer = 0, b''
    while seen < after:
        buffer += os.read(read_end, 4096)
        seen = buffer.count(b'\n')
    os.kill(child.pid, signal.SIGKILL)
    child.join()
    os.close(write_end)
    while True:
        chunk = os.read(read_end, 4096)
        if not chunk:
            break
        buffer += chunk
    os.close(read_end)
    written = [int(line) for line in buffer.split()]
    report = reindex(bag)
    assert not (bag / STAGING).exists()
    indices = turn_indices(bag)
    # Every turn reported written is back; at most the one being written when killed is extra.
    assert indices[:len(written)] == written and len(indices) - len(written) <= 1, report
    assert RunBag(bag).info['run_id'] == 'run'


@pytest.mark.parametrize('cut', [0.3, 0.6, 0.97])
def test_reindex_reads_a_truncated_file_as_far_as_it_goes(tmp_path, cut):
    bag = tmp_path / 'run'
    write_run(bag, 30, split_turns=10)
    last = bag / 'run_2.mcap'
    data = last.read_bytes()
    last.write_bytes(data[:int(len(data) * cut)])
    with pytest.raises(BagError, match='run_2.mcap: is truncated'):
        RunBag(bag)
    report = reindex(bag)
    assert any('run_2.mcap' in line and 'rewrote' in line for line in report), report
    indices = turn_indices(bag)
    assert indices == list(range(len(indices))) and 20 <= len(indices) <= 30
    assert RunBag(bag).turns()[-1].index == len(indices) - 1


def test_reindex_leaves_out_an_empty_file_the_recorder_had_just_opened(tmp_path):
    # SIGKILL right after the recorder opened the next split: a 0-byte file in the staging
    # folder. It holds nothing, so reindex drops it and keeps the rest.
    bag = tmp_path / 'run'
    write_run(bag, 20, split_turns=10)
    opened = bag / STAGING / 'run_2' / 'run_2.mcap'
    opened.parent.mkdir(parents=True)
    opened.write_bytes(b'')
    report = reindex(bag)
    assert any('run_2.mcap: no message could be read (is empty); left out' in line
               for line in report), report
    assert turn_indices(bag) == list(range(20)) and not (bag / STAGING).exists()
    assert not (bag / 'run_2.mcap').exists()


def test_reindex_of_a_whole_bag_changes_nothing_it_counts(tmp_path):
    bag = tmp_path / 'run'
    write_run(bag, 12, split_turns=5)
    before = turn_indices(bag)
    (bag / 'metadata.yaml').unlink()
    report = reindex(bag)
    assert turn_indices(bag) == before and report[-1].endswith('24 messages, 12 turns')
    assert RunBag(bag).info['preset'] == 'experiment2'     # custom_data from the files


def test_bad_input_is_an_error_naming_the_file(tmp_path, capsys):
    with pytest.raises(BagError, match='is not a folder'):
        reindex(tmp_path / 'nothing')
    empty = tmp_path / 'empty'
    empty.mkdir()
    with pytest.raises(BagError, match='holds no MCAP storage file'):
        reindex(empty)
    with pytest.raises(BagError, match='metadata.yaml: is missing'):
        RunBag(empty)
    junk = tmp_path / 'junk'
    junk.mkdir()
    (junk / 'junk_0.mcap').write_bytes(b'this is not an mcap file at all')
    with pytest.raises(BagError, match=r'junk_0.mcap: is not an MCAP file \(bad magic\)'):
        reindex(junk)
    other = tmp_path / 'other'
    with Writer(other, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connection = writer.add_connection('/chatter', 'std_msgs/msg/String', typestore=STORE)
        writer.write(connection, 1, bytes(STORE.serialize_cdr(
            T['std_msgs/msg/String'](data='hi'), 'std_msgs/msg/String')))
    with pytest.raises(BagError, match=r'other.mcap: not a Curious Cozmo run bag .*/chatter'):
        reindex(other)
    with pytest.raises(BagError, match='metadata.yaml: not a Curious Cozmo run bag'):
        RunBag(other)
    assert reindex_main([str(junk), str(tmp_path / 'nothing')]) == 1
    err = capsys.readouterr().err
    assert 'junk_0.mcap: is not an MCAP file' in err and 'nothing: is not a folder' in err
    assert 'Traceback' not in err
