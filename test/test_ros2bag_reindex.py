# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 bag reindex`: a bag of any topics gets its metadata.yaml and a cut file back."""

from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer
from test_ros2cli import ros2

from curiosity_ros2cli import bagtypes

CHAT = '/ros2cli_test/chatter'


def _write(path, count, size=0):
    store = bagtypes.new_typestore()
    string = store.types['std_msgs/msg/String']
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connection = writer.add_connection(CHAT, 'std_msgs/msg/String', typestore=store)
        for i in range(count):
            writer.write(connection, 10**9 + i * 10**7, store.serialize_cdr(
                string(data=f'chat {i} ' + 'x' * size), 'std_msgs/msg/String'))
    return path


def test_reindex_writes_the_metadata_back_and_info_reads_it(tmp_path):
    bag = _write(tmp_path / 'chat', 40)
    (bag / 'metadata.yaml').unlink()
    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert 'whole, 40 messages' in result.stdout and 'rebuilt from 1 files' in result.stdout
    info = ros2('bag', 'info', bag)
    assert info.returncode == 0, info.stderr
    assert 'Messages:          40' in info.stdout and CHAT in info.stdout, info.stdout


def test_reindex_reads_a_cut_file_as_far_as_it_goes(tmp_path):
    # 200 messages of 20 kB: four 1 MiB chunks; a cut at 60 % leaves two whole ones.
    bag = _write(tmp_path / 'chat', 200, size=20_000)
    storage = next(bag.glob('*.mcap'))
    data = storage.read_bytes()
    storage.write_bytes(data[:len(data) * 6 // 10])
    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert 'rewrote' in result.stdout, result.stdout
    info = ros2('bag', 'info', bag)
    count = int(info.stdout.split('Messages:')[1].split()[0])
    assert 50 <= count < 200, info.stdout


def test_reindex_of_no_bag_is_an_error_not_a_traceback(tmp_path):
    result = ros2('bag', 'reindex', tmp_path / 'absent')
    assert result.returncode == 1 and 'is not a folder' in result.stderr
    assert 'Traceback' not in result.stderr
    result = ros2('bag', 'reindex', tmp_path, '-s', 'sqlite3')
    assert result.returncode == 1 and "storage 'sqlite3' is not supported" in result.stderr
