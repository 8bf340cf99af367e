# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The recorder across processes, against the fake bridge and perception (fake_peers.py).

A run of N turns is N turns in the bag (rosbags and mcap), a SIGKILL of the recorder loses no
turn it wrote (after `reindex`), the bag replays into the `replay` node with matching regions,
and a resumed run goes on as the uninterrupted one.

    python test_recording_run.py play BAG   # publish a bag's turns and trees raw, as fast as
                                            # DDS takes them (the player these tests use)
"""

import base64
import copy
import json
import pathlib
import re
import signal
import subprocess
import sys
import time

from conftest import ROOT
from procs import stop_processes as _stop, wait_for_log as _wait_for

PEERS = ROOT / 'test' / 'fake_peers.py'
TURN, TREE = '/curiosity/turn', '/curiosity/interest_tree'
UPDATE = '/curiosity/interest_tree_update'


class Graph:
    """Processes of one test, logs in tmp_path, started in tmp_path (bags/ lands there)."""

    def __init__(self, env, folder):
        self.env, self.folder, self.procs = env, folder, []

    def start(self, name, command):
        log = self.folder / f'{name}.log'
        self.procs.append(subprocess.Popen(command, env=self.env, cwd=self.folder,
                                           stdout=log.open('w'), stderr=subprocess.STDOUT))
        return self.procs[-1], log

    def peers(self, name='peers'):
        proc, log = self.start(name, [sys.executable, str(PEERS), 'robot', '--record',
                                      str(self.folder / f'{name}.jsonl')])
        assert _wait_for(log, 'fake robot up', 20), log.read_text()
        return proc

    def recorder(self, name='recorder', *params):
        proc, log = self.start(name, ['ros2', 'run', 'curiosity_bag', 'recorder',
                                      '--ros-args', *params])
        assert _wait_for(log, 'recorder up', 20), log.read_text()
        return proc, log

    def curiosity(self, name, *params, executable='curiosity'):
        return self.start(name, ['ros2', 'run', 'curiosity', executable, '--ros-args',
                                 *params])

    def stop(self):
        return _stop(self.procs)


def _bag_of(log):
    found = re.search(r'into (bags/\S+);', log.read_text())
    assert found, log.read_text()
    return found.group(1)


def _jsonl_turns(path):
    from curiosity_msgs.msg import Turn
    from rclpy.serialization import deserialize_message
    out = []
    for line in path.read_text().splitlines():
        item = json.loads(line)
        if item['kind'] == 'turn':
            out.append(deserialize_message(base64.b64decode(item['data']), Turn))
    return out


def _run(graph, name, params, turns, recorder=True, recorder_params=()):
    """Run peers (+ recorder) + curiosity for `turns` turns; return (bag path or None, peers)."""
    peers = graph.peers(f'{name}-peers')
    rec = graph.recorder(f'{name}-recorder', *recorder_params) if recorder else None
    cur, log = graph.curiosity(name, *params, '-p', f'turns:={turns}')
    # The fake peers answer ~60 turns/s here; the limit leaves room for a loaded CI machine.
    assert _wait_for(log, rf'{turns} turns done', 120), log.read_text()
    # curiosity exits by itself after its turns, and a recorder then closes its bag by itself
    # (unless close_at_run_end is false): neither gets a signal while it exits, where Python's
    # finalisation would take a SIGINT as a kill (exit code -2).
    codes = [cur.wait(timeout=60)]
    if rec and 'close_at_run_end:=false' in ' '.join(recorder_params):
        codes += _stop([rec[0]])
    elif rec:
        codes.append(rec[0].wait(timeout=60))
    _stop([peers])
    assert codes == [0] * len(codes), log.read_text()
    if rec is None:
        return None, graph.folder / f'{name}-peers.jsonl'
    text = rec[1].read_text()
    assert 'recorder shutting down' in text and 'Traceback' not in text, text
    return graph.folder / _bag_of(rec[1]), graph.folder / f'{name}-peers.jsonl'


def test_a_300_turn_run_records_300_turns_and_replays(ros_env, tmp_path):
    from curiosity_bag.bag_reader import RunBag
    from mcap.reader import make_reader
    from rosbags.rosbag2 import Reader
    graph = Graph(ros_env, tmp_path)
    try:
        bag, record = _run(graph, 'live', ['-p', 'seed:=3'], 300)
    finally:
        graph.stop()
    assert re.fullmatch(r'\d{8}T\d{6}Z_experiment2_s3', bag.name)
    with Reader(bag) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
    assert counts[TURN] == 300 and counts['/curiosity/frame'] == 300
    assert counts['/curiosity/observation'] == 300 and counts[UPDATE] == 300
    # Snapshots: the initial tree, turns 2^k - 1 (9 of them), the last turn, and one for each
    # subscriber that matched after the start (a handful at most): not one a turn.
    assert 11 <= counts[TREE] <= 20, counts[TREE]
    turns_in_mcap = 0
    for path in sorted(bag.glob('*.mcap')):
        with open(path, 'rb') as handle:
            for _, channel, _ in make_reader(handle).iter_messages(topics=[TURN]):
                turns_in_mcap += channel.topic == TURN
    assert turns_in_mcap == 300 and len(list(bag.glob('*.mcap'))) == 3     # split every 100
    run = RunBag(bag)
    assert run.info['seed'] == '3' and run.info['preset'] == 'experiment2'
    assert run.info['parameters']['turns'] == 300 and run.info['git_revision']
    assert run.info['bag_format_version'] == 3 and run.info['messages_version'] == '5'
    recorded = run.turns()
    published = _jsonl_turns(record)
    assert [t.index for t in recorded] == list(range(300))
    assert [t.goal.rotation_deg for t in recorded] == [t.goal.rotation_deg for t in published]
    # Frames and observations carry their turn's stamp.
    stamps = {(t.header.stamp.sec, t.header.stamp.nanosec) for t in recorded}
    frames = [m for _, _, m in run.messages({'/curiosity/frame'})]
    assert {(f.header.stamp.sec, f.header.stamp.nanosec) for f in frames} == stamps
    assert all(f.header.frame_id == 'cozmo_camera' for f in frames)

    replay_log = tmp_path / 'replay.log'
    graph = Graph(ros_env, tmp_path)
    try:
        graph.curiosity('replay', '-p', 'seed:=3', executable='replay')
        assert _wait_for(replay_log, 'replay up', 20), replay_log.read_text()
        started = time.monotonic()
        player = subprocess.run([sys.executable, __file__, 'play', str(bag)], env=ros_env,
                                capture_output=True, text=True, timeout=60)
        assert player.returncode == 0, player.stdout + player.stderr
        assert _wait_for(replay_log, r'regions at turn 299 match', 30), replay_log.read_text()
        print(f'replay of 300 turns: {time.monotonic() - started:.1f} s')
        codes = graph.stop()
    finally:
        graph.stop()
    text = replay_log.read_text()
    assert codes == [0] and 'differ' not in text and 'Traceback' not in text, text
    # Every update matches; a snapshot that comes after the turns past it (the topics have no
    # order between them) cannot be compared any more, and is counted as not compared.
    assert re.search(r'replay: 300 turns, (\d+)/\1 snapshots and 300/300 updates match', text), \
        text
    # The replay's own last tree has the recorded leaves and ids.
    last = run.trees()[-1]
    assert last.turn_index == 299
    # The tree after every turn comes back from the bag, and equals every recorded snapshot.
    states = [(turn, copy.deepcopy(regions)) for turn, regions in run.tree_states()]
    assert [turn for turn, _ in states] == [0] + list(range(300))
    from curiosity_common.tree_updates import region_dict
    by_points = {regions[0]['point_count']: regions for _, regions in states}
    for snapshot in run.trees():
        regions = [region_dict(r) for r in snapshot.regions]
        assert by_points[regions[0]['point_count']] == regions, snapshot.turn_index


def _run_info(log, bag_root):
    """Return the RunBag of the one bag a recorder's log names."""
    from curiosity_bag.bag_reader import RunBag
    found = re.search(r'\) into (\S+);', log.read_text())
    assert found, log.read_text()
    return RunBag(bag_root / found.group(1))


def test_a_recorder_started_long_before_or_during_the_run_records_its_identity(ros_env,
                                                                               tmp_path):
    # The run's identity comes latched on /curiosity/run_info: no query, no time limit, so an
    # early recorder waits for it however long it takes (nothing in it has a clock: seconds
    # here stand for the README's 30) and a late one, joining mid-run, gets it and the turns
    # before it (the node keeps up to 1,000 for late joiners). The node exits after a run of N
    # turns, so this run is open (turns 0) and ends by Ctrl-C once the late recorder is in;
    # both recorders then close their bags by themselves.
    graph = Graph(ros_env, tmp_path)
    try:
        graph.peers('id-peers')
        every = ('-p', 'log_every_s:=0.0')       # a progress line per message
        early, early_log = graph.recorder('early', '-p', 'bag_root:=early', *every)
        cur, log = graph.curiosity('id', '-p', 'seed:=7', '-p', 'preset:=experiment1',
                                   '-p', 'turns:=0', '-p', 'max_points_per_region:=12')
        assert _wait_for(early_log, ', 15 turns recorded', 60), early_log.read_text()
        late, late_log = graph.recorder('late', '-p', 'bag_root:=late', *every)
        assert _wait_for(late_log, r'recording run .* \d+ messages held so far', 20), \
            late_log.read_text()
        assert _stop([cur]) == [0], log.read_text()
        for proc in (early, late):               # each closes its bag by itself
            assert proc.wait(timeout=30) == 0
    finally:
        codes = graph.stop()
    assert codes == [0] * len(codes)
    turns = []
    for log in (early_log, late_log):
        assert 'ended: the curiosity node left the graph after' in log.read_text()
        run = _run_info(log, tmp_path)
        assert re.fullmatch(r'\d{8}T\d{6}Z_experiment1_s7', run.run_id), run.run_id
        assert run.info['preset'] == 'experiment1' and run.info['seed'] == '7'
        assert run.info['parameters']['max_points_per_region'] == 12
        assert run.info['parameters']['seed'] == 7
        turns.append([t.index for t in run.turns()])
    assert len(turns[0]) >= 15 and turns[0] == turns[1] == list(range(len(turns[0])))
    assert _run_info(early_log, tmp_path).run_id == _run_info(late_log, tmp_path).run_id


def test_sigkill_of_the_recorder_then_reindex_keeps_every_written_turn(ros_env, tmp_path):
    from curiosity_bag.bag_reader import RunBag
    graph = Graph(ros_env, tmp_path)
    try:
        graph.peers('kill-peers')
        rec, rec_log = graph.recorder('kill-recorder', '-p', 'split_turns:=10', '-p',
                                      'run_id:=killed')
        # The fake peers answer ~60 turns/s: 400 turns outlast the kill by seconds.
        _, log = graph.curiosity('kill', '-p', 'seed:=1', '-p', 'turns:=400')
        assert _wait_for(log, 'starting the loop', 20), log.read_text()
        deadline = time.monotonic() + 30           # two files finished: 20 turns written
        while not (tmp_path / 'bags' / 'killed' / 'killed_1.mcap').exists():
            assert time.monotonic() < deadline, rec_log.read_text()
            time.sleep(0.05)
        time.sleep(0.3)
        rec.send_signal(signal.SIGKILL)
        rec.wait()
        assert _wait_for(log, '400 turns done', 60), log.read_text()
    finally:
        graph.stop()
    bag = tmp_path / 'bags' / 'killed'
    out = subprocess.run(['ros2', 'run', 'curiosity_bag', 'reindex', str(bag)], env=ros_env,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stdout + out.stderr
    assert re.search(r'metadata.yaml: rebuilt from \d+ files', out.stdout), out.stdout
    recovered = RunBag(bag).turns()
    published = _jsonl_turns(tmp_path / 'kill-peers.jsonl')
    assert 20 <= len(recovered) < 400
    assert [t.index for t in recovered] == list(range(len(recovered)))
    for mine, theirs in zip(recovered, published):
        assert (mine.goal.rotation_deg, mine.competence) == (theirs.goal.rotation_deg,
                                                             theirs.competence)
    bad = subprocess.run(['ros2', 'run', 'curiosity_bag', 'reindex', str(tmp_path)],
                         env=ros_env, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 1 and 'holds no MCAP storage file' in bad.stderr
    assert 'Traceback' not in bad.stderr


def test_a_resumed_run_goes_on_as_the_uninterrupted_run(ros_env, tmp_path):
    from curiosity_bag.bag_reader import RunBag
    graph = Graph(ros_env, tmp_path)
    try:
        parent, _ = _run(graph, 'parent', ['-p', 'seed:=5'], 20,
                         recorder_params=('-p', 'run_id:=parent'))
        child, _ = _run(graph, 'child', ['-p', 'seed:=5', '-p', f'resume_from:={parent}'], 10,
                        recorder_params=('-p', 'run_id:=child'))
        _, whole = _run(graph, 'whole', ['-p', 'seed:=5'], 30, recorder=False)
    finally:
        graph.stop()
    assert 'resuming run parent: re-derived 20 turns' in (tmp_path / 'child.log').read_text()
    run = RunBag(child)
    assert run.info['parent_run_id'] == 'parent'
    resumed = run.turns()
    uninterrupted = _jsonl_turns(whole)
    assert [t.index for t in resumed] == list(range(20, 30))
    for mine, theirs in zip(resumed, uninterrupted[20:]):
        assert (mine.goal.rotation_deg, mine.goal.distance_mm, mine.competence) == (
            theirs.goal.rotation_deg, theirs.goal.distance_mm, theirs.competence)
    # The resumed run's tree equals the uninterrupted run's, rebuilt from what its peers heard
    # (snapshots and updates), field for field. The peers' record may stop a message short of
    # the end (they are stopped right after the last turn): compare the latest tree both hold,
    # keyed by the number of turns in it (the root's point count).
    from curiosity_common.tree_updates import TreeState
    heard, whole_trees = TreeState(), {}
    for kind, message in _jsonl_tree_messages(tmp_path / 'whole-peers.jsonl'):
        if kind == 'tree' and message.regions[0].point_count >= heard.point_count:
            heard.apply_snapshot(message.turn_index, message.regions)
        elif kind == 'update' and heard.ready:
            heard.apply_update(message.turn_index, message.base_point_count, message.regions)
        whole_trees[heard.point_count] = copy.deepcopy(heard.regions())
    resumed_trees = {regions[0]['point_count']: copy.deepcopy(regions)
                     for _, regions in run.tree_states()}
    shared = max(set(whole_trees) & set(resumed_trees))
    assert shared >= 29 and resumed_trees[shared] == whole_trees[shared]
    refused = subprocess.run(['ros2', 'run', 'curiosity', 'curiosity', '--ros-args', '-p',
                              'seed:=6', '-p', f'resume_from:={parent}'], env=ros_env,
                             capture_output=True, text=True, timeout=30, cwd=tmp_path)
    assert refused.returncode == 2 and 'was recorded with seed [5]' in refused.stderr
    assert 'Traceback' not in refused.stderr


def _jsonl_tree_messages(path):
    """Return [(kind, message)] of the snapshots and updates a fake peers' record holds."""
    from curiosity_msgs.msg import InterestTree, InterestTreeUpdate
    from rclpy.serialization import deserialize_message
    kinds = {'tree': InterestTree, 'update': InterestTreeUpdate}
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    return [(item['kind'], deserialize_message(base64.b64decode(item['data']),
                                               kinds[item['kind']]))
            for item in lines if item['kind'] in kinds]


def play(bag):
    """Publish a bag's turns and trees, raw CDR, in recorded order, as DDS takes them."""
    from curiosity_common.ros.qos import TREE_QOS, TURN_QOS
    from curiosity_msgs.msg import InterestTree, InterestTreeUpdate, Turn
    import rclpy
    from rosbags.rosbag2 import Reader
    rclpy.init()
    node = rclpy.create_node('test_bag_player')
    publishers = {TURN: node.create_publisher(Turn, TURN, TURN_QOS),
                  TREE: node.create_publisher(InterestTree, TREE, TREE_QOS),
                  UPDATE: node.create_publisher(InterestTreeUpdate, UPDATE, TURN_QOS)}
    deadline = time.monotonic() + 20
    while any(p.get_subscription_count() == 0 for p in publishers.values()) \
            and time.monotonic() < deadline:
        time.sleep(0.05)
    count = 0
    with Reader(pathlib.Path(bag)) as reader:
        wanted = [c for c in reader.connections if c.topic in publishers]
        for connection, _, data in reader.messages(connections=wanted):
            publishers[connection.topic].publish(bytes(data))
            count += 1
            if connection.topic == TREE:
                time.sleep(0.002)       # a depth-1 latched topic: let the snapshot through
    time.sleep(1.0)
    node.destroy_node()
    rclpy.try_shutdown()
    print(f'played {count} messages')
    return 0


if __name__ == '__main__':
    if len(sys.argv) == 3 and sys.argv[1] == 'play':
        sys.exit(play(sys.argv[2]))
    sys.exit('usage: test_recording_run.py play BAG')
