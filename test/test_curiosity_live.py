# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The curiosity nodes across processes.

The live loop against a fake bridge and perception (test/fake_peers.py), time-outs and bad
observations included, then the replay node fed with the recorded messages.
"""

import base64
import json
import re
import subprocess
import sys

from conftest import ROOT
from curiosity_msgs.msg import InterestTree, InterestTreeUpdate, Turn
from procs import stop_processes as _stop, wait_for_log as _wait_for
from rclpy.serialization import deserialize_message

PEERS = ROOT / 'test' / 'fake_peers.py'
TURNS = 10


def _recorded(path):
    out = {'turn': [], 'tree': [], 'update': []}
    kinds = {'turn': Turn, 'tree': InterestTree, 'update': InterestTreeUpdate}
    for line in path.read_text().splitlines():
        item = json.loads(line)
        out[item['kind']].append(deserialize_message(base64.b64decode(item['data']),
                                                     kinds[item['kind']]))
    return out


def test_live_loop_then_replay(ros_env, tmp_path):
    record = tmp_path / 'turns.jsonl'
    peers_log, live_log, replay_log = (tmp_path / n
                                       for n in ('peers.log', 'live.log', 'replay.log'))
    params = ['-p', 'seed:=3', '-p', 'preset:=experiment2']
    procs = []
    try:
        procs.append(subprocess.Popen(
            [sys.executable, str(PEERS), 'robot', '--record', str(record), '--drop-goal', '3',
             '--drop-seconds', '8', '--nan', '5', '--fail-perception', '7',
             '--empty-result', '9'],
            env=ros_env, stdout=peers_log.open('w'), stderr=subprocess.STDOUT))
        assert _wait_for(peers_log, 'fake robot up', 20), peers_log.read_text()
        procs.append(subprocess.Popen(
            ['ros2', 'run', 'curiosity', 'curiosity', '--ros-args', *params,
             # Only the dropped goal (8 s) may exceed the time-out.
             '-p', f'turns:={TURNS}', '-p', 'action_timeout_s:=4.0',
             '-p', 'service_timeout_s:=1.0', '-p', 'retries:=0'],
            env=ros_env, stdout=live_log.open('w'), stderr=subprocess.STDOUT))
        # A condition, not a time: 40 s ran out on a busy machine (two make tests beside a
        # benchmark) while `ros2 run` was still importing.
        assert _wait_for(live_log, rf'{TURNS} turns done \(4 failed\)', 180), \
            live_log.read_text()
        # It exits by itself after its turns (no signal while Python finalises: exit -2).
        live_codes = [procs[1].wait(timeout=60)]
        peer_codes = _stop(procs[:1])
    finally:
        _stop(procs)
    text = live_log.read_text()
    assert live_codes == [0] and peer_codes == [0], text
    assert "curiosity up, preset 'experiment2'" in text
    assert 'bridge is up: robot at (0 mm, 0 mm)' in text
    assert 'curiosity shutting down' in text
    assert 'Traceback' not in text and 'Failed to publish' not in text, text

    recorded = _recorded(record)
    turns = recorded['turn']
    assert [t.index for t in turns] == list(range(TURNS))
    statuses = {t.index: t.status for t in turns}
    # Goal 3 (turn 2) is never answered: no retry, a time-out. Perceptions are numbered over
    # the turns that moved: the 5th (turn 5) carries a NaN, the 7th (turn 7) fails.
    assert statuses[2] == Turn.STATUS_MOTION_TIMEOUT
    assert statuses[5] == Turn.STATUS_INVALID_OBSERVATION
    assert 'observed_vector: [1] is nan' in turns[5].status_message
    assert statuses[7] == Turn.STATUS_PERCEPTION_FAILED
    assert 'empty image' in turns[7].status_message
    # Goal 9 (turn 8) gets an empty result, aborted without an error: no motion, so nothing
    # goes to perception (whose answer would be 'empty image'); with no retry, a time-out.
    assert statuses[8] == Turn.STATUS_MOTION_TIMEOUT
    assert turns[8].status_message == 'no motion result within 4 s (1 tries)'
    assert 'turn 8: the bridge answered with no result (goal status aborted)' in text
    ok = [t for t in turns if t.status == Turn.STATUS_OK]
    assert len(ok) == TURNS - 4
    for turn in ok:
        assert turn.seed == 3 and len(turn.observed_vector) == len(turn.predicted_vector) == 8
        assert 0.0 < turn.competence <= 1.0
        assert -180 <= turn.goal.rotation_deg <= 180 and -80 <= turn.goal.distance_mm <= 80
    trees = recorded['tree']
    assert trees[0].turn_index == 0 and len(trees[0].regions) == 1
    last = trees[-1]
    assert last.turn_index == TURNS - 1 and last.split_rule == 'variance_cosine'
    assert last.regions[0].point_count == len(ok)          # failed turns are not learned
    assert sorted(last.regions[0].point_turn_indices) == [t.index for t in ok]

    procs = []
    try:
        procs.append(subprocess.Popen(
            ['ros2', 'run', 'curiosity', 'replay', '--ros-args', *params],
            env=ros_env, stdout=replay_log.open('w'), stderr=subprocess.STDOUT))
        assert _wait_for(replay_log, 'replay up', 20), replay_log.read_text()
        player = subprocess.run([sys.executable, str(PEERS), 'play', str(record)], env=ros_env,
                                capture_output=True, text=True, timeout=60)
        assert player.returncode == 0, player.stdout + player.stderr
        assert _wait_for(replay_log, rf'regions at turn {TURNS - 1} match', 20), \
            replay_log.read_text()
        codes = _stop(procs)
    finally:
        _stop(procs)
    text = replay_log.read_text()
    assert codes == [0] and 'differ' not in text and 'Traceback' not in text, text
    matched = re.findall(r'regions at turn (\d+) match', text)
    assert len(matched) >= 2                               # the initial tree and the last one
    assert re.search(r'replay shutting down \(replay: 10 turns, (\d+)/\1 snapshots and 10/10 '
                     r'updates match', text), text
