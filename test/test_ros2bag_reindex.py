# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 bag reindex`: any MCAP rosbag2 bag gets its metadata.yaml back from its storage files.

The bags are written here with rosbags (std_msgs and geometry_msgs topics, nothing of the
project): one whose metadata.yaml was deleted, one whose metadata.yaml is stale, and one whose
last file was cut mid-way, as when the recorder is killed. The .mcap files must come out of a
reindex byte for byte as they went in.
"""

import json

from mcap.reader import make_reader
from rosbags.interfaces import Qos
from rosbags.interfaces import QosDurability
from rosbags.interfaces import QosHistory
from rosbags.interfaces import QosLiveliness
from rosbags.interfaces import QosReliability
from rosbags.interfaces import QosTime
from rosbags.rosbag2 import Reader
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer
from rosbags.typesys import get_typestore
from rosbags.typesys import Stores
from test_ros2cli import ros2
from test_ros2cli import shim_imports_of
import yaml

CHAT = '/reindex_test/chatter'
POSE = '/reindex_test/pose'
STEP_NS = 10**7
T0 = 1_700_000_000 * 10**9
LATCHED = Qos(QosHistory.KEEP_LAST, 1, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL,
              QosTime(0, 0), QosTime(0, 0), QosLiveliness.AUTOMATIC, QosTime(0, 0), False)
STORE = get_typestore(Stores.ROS2_JAZZY)


def _pose(i):
    """Return a geometry_msgs/msg/PoseStamped (nested types: its hash needs them all)."""
    types = STORE.types
    header = types['std_msgs/msg/Header'](
        stamp=types['builtin_interfaces/msg/Time'](sec=i, nanosec=0), frame_id='map')
    pose = types['geometry_msgs/msg/Pose'](
        position=types['geometry_msgs/msg/Point'](x=float(i), y=0.0, z=0.0),
        orientation=types['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.0, w=1.0))
    return types['geometry_msgs/msg/PoseStamped'](header=header, pose=pose)


def _write_part(path, first, count, size=0, custom=None):
    """Write one single-file bag: `count` String messages from index `first`, some poses."""
    string = STORE.types['std_msgs/msg/String']
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for key, value in (custom or {}).items():
            writer.set_custom_data(key, value)
        chat = writer.add_connection(CHAT, 'std_msgs/msg/String', typestore=STORE)
        poses = writer.add_connection(POSE, 'geometry_msgs/msg/PoseStamped', typestore=STORE,
                                      offered_qos_profiles=[LATCHED])
        for i in range(first, first + count):
            writer.write(chat, T0 + i * STEP_NS, STORE.serialize_cdr(
                string(data=f'chat {i} ' + 'x' * size), 'std_msgs/msg/String'))
            if i % 10 == 0:
                writer.write(poses, T0 + i * STEP_NS + 1, STORE.serialize_cdr(
                    _pose(i), 'geometry_msgs/msg/PoseStamped'))
    return path / f'{path.name}.mcap'


def _split_bag(tmp_path, counts, size=0, custom=None):
    """Make a bag folder of several files, bag_9.mcap, bag_10.mcap, ... (a split recording)."""
    bag = tmp_path / 'bag'
    bag.mkdir()
    first = 0
    for number, count in enumerate(counts, start=9):
        part = _write_part(tmp_path / f'part{number}', first, count, size, custom)
        part.rename(bag / f'bag_{number}.mcap')
        first += count
    return bag


def _information(bag):
    return yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']


def _topics(information):
    return {t['topic_metadata']['name']: (t['topic_metadata'], t['message_count'])
            for t in information['topics_with_message_count']}


def _storage_bytes(bag):
    return {p.name: p.read_bytes() for p in bag.glob('*.mcap')}


def test_reindex_rebuilds_a_deleted_metadata_yaml(tmp_path):
    reference = _write_part(tmp_path / 'reference', 0, 40, custom={'run': 'r7'}).parent
    expected = _information(reference)
    bag = tmp_path / 'bag'
    reference.rename(bag)
    (bag / 'metadata.yaml').unlink()
    (bag / 'reference.mcap').rename(bag / 'bag_0.mcap')
    before = _storage_bytes(bag)

    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert f'{bag / "bag_0.mcap"}: whole, 44 messages' in result.stdout, result.stdout
    information = _information(bag)
    assert _storage_bytes(bag) == before
    assert information['version'] == 9 and information['storage_identifier'] == 'mcap'
    for key in ('duration', 'starting_time', 'message_count', 'custom_data'):
        assert information[key] == expected[key], key
    assert information['relative_file_paths'] == ['bag_0.mcap']
    assert information['files'] == [dict(expected['files'][0], path='bag_0.mcap')]
    # Type, CDR, QoS and the type hash (computed from the stored definition) as written.
    assert _topics(information) == _topics(expected)
    assert _topics(information)[POSE][0]['offered_qos_profiles'][0]['durability'] == \
        'transient_local'

    reader = Reader(bag)
    reader.open()
    try:
        assert reader.message_count == 44
        assert sum(1 for _ in reader.messages()) == 44
    finally:
        reader.close()
    info = ros2('bag', 'info', bag)
    assert 'Messages:          44' in info.stdout and CHAT in info.stdout, info.stdout


def test_reindex_orders_split_files_and_keeps_what_it_cannot_rebuild(tmp_path):
    bag = _split_bag(tmp_path, [30, 25])
    (bag / 'metadata.yaml').write_text(yaml.safe_dump({'rosbag2_bagfile_information': {
        'version': 9, 'storage_identifier': 'mcap', 'message_count': 3,
        'relative_file_paths': ['bag_9.mcap'], 'custom_data': {'operator': 'tester'},
        'ros_distro': 'jazzy', 'site_note': 'kept as it is'}}))

    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert 'custom_data and ros_distro kept' in result.stdout, result.stdout
    information = _information(bag)
    assert information['relative_file_paths'] == ['bag_9.mcap', 'bag_10.mcap']
    assert [f['message_count'] for f in information['files']] == [33, 28]
    assert information['message_count'] == 61
    assert information['starting_time']['nanoseconds_since_epoch'] == T0
    assert information['duration']['nanoseconds'] == 54 * STEP_NS
    assert {name: count for name, (_, count) in _topics(information).items()} == {
        CHAT: 55, POSE: 6}
    assert information['custom_data'] == {'operator': 'tester'}
    assert information['ros_distro'] == 'jazzy' and information['site_note'] == 'kept as it is'


def _readable_messages(storage, first, count, cut):
    """Count the messages of a whole file in its chunks that end before byte `cut`."""
    with open(storage, 'rb') as handle:
        chunks = make_reader(handle).get_summary().chunk_indexes
    ends = [c.message_end_time for c in chunks if c.chunk_start_offset + c.chunk_length <= cut]
    end = max(ends, default=T0 - 1)
    stamps = [T0 + i * STEP_NS for i in range(first, first + count)]
    stamps += [T0 + i * STEP_NS + 1 for i in range(first, first + count) if i % 10 == 0]
    return sum(1 for stamp in stamps if stamp <= end)


def test_reindex_reads_a_truncated_last_file_as_far_as_it_goes(tmp_path):
    # 20 kB messages: rosbags closes a chunk each MiB; a cut at 60 % leaves whole chunks before.
    bag = _split_bag(tmp_path, [40, 200], size=20_000)
    last = bag / 'bag_10.mcap'
    data = last.read_bytes()
    cut = len(data) * 6 // 10
    readable = _readable_messages(last, 40, 200, cut)
    assert 0 < readable < 220
    last.write_bytes(data[:cut])
    before = _storage_bytes(bag)

    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert f'{bag / "bag_9.mcap"}: whole, 44 messages' in result.stdout, result.stdout
    line = next(x for x in result.stdout.splitlines() if x.startswith(str(last)))
    assert 'truncated' in line and f'read {readable} messages' in line, (line, readable)
    information = _information(bag)
    assert _storage_bytes(bag) == before
    assert [f['message_count'] for f in information['files']] == [44, readable]
    assert information['message_count'] == 44 + readable
    assert information['relative_file_paths'] == ['bag_9.mcap', 'bag_10.mcap']
    info = ros2('bag', 'info', bag)
    assert f'Messages:          {44 + readable}' in info.stdout, info.stdout


def test_reindex_leaves_out_a_file_with_nothing_readable(tmp_path):
    bag = _split_bag(tmp_path, [12])
    (bag / 'bag_10.mcap').write_bytes(b'')
    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert 'bag_10.mcap: the file is empty' in result.stdout and 'left out' in result.stdout
    assert _information(bag)['relative_file_paths'] == ['bag_9.mcap']
    assert (bag / 'bag_10.mcap').exists()


def test_an_unreadable_metadata_yaml_is_set_aside_not_lost(tmp_path):
    bag = _split_bag(tmp_path, [12], custom={'run': 'from the file'})
    broken = 'rosbag2_bagfile_information: {version: 9\n'
    (bag / 'metadata.yaml').write_text(broken)
    result = ros2('bag', 'reindex', bag)
    assert result.returncode == 0, result.stderr
    assert 'kept as metadata.yaml.bak' in result.stdout, result.stdout
    assert (bag / 'metadata.yaml.bak').read_text() == broken
    information = _information(bag)
    # custom_data then comes from the copy a closed file carries.
    assert information['custom_data'] == {'run': 'from the file'}
    assert information['message_count'] == 14


def test_bad_input_is_one_line_naming_the_path(tmp_path):
    empty = tmp_path / 'empty'
    empty.mkdir()
    not_mcap = tmp_path / 'not_mcap'
    not_mcap.mkdir()
    (not_mcap / 'bag_0.mcap').write_bytes(b'SQLite format 3\0' + b'\0' * 100)
    whole = _split_bag(tmp_path, [5])
    cases = [((tmp_path / 'absent',), f'{tmp_path / "absent"}: no such bag folder'),
             ((whole / 'bag_9.mcap',), f'{whole / "bag_9.mcap"}: is not a folder'),
             ((empty,), f'{empty}: holds no MCAP storage file'),
             ((not_mcap,), f'{not_mcap / "bag_0.mcap"}: is not an MCAP file'),
             ((whole, '-s', 'sqlite3'), "storage 'sqlite3' is not supported")]
    for args, message in cases:
        result = ros2('bag', 'reindex', *args)
        assert result.returncode == 1, (args, result.stdout)
        assert message in result.stderr, (args, result.stderr)
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
        assert 'Traceback' not in result.stderr
    assert not (not_mcap / 'metadata.yaml').exists() and not (empty / 'metadata.yaml').exists()


def test_reindex_imports_nothing_of_the_project(tmp_path):
    bag = _split_bag(tmp_path, [3])
    code = ('import sys\nfrom curiosity_ros2cli.main import main\n'
            f'assert main(["bag", "reindex", {json.dumps(str(bag))}]) == 0\n')
    assert shim_imports_of(code) == []
    assert _information(bag)['message_count'] == 4
