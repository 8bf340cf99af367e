# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The README's node graph by hand, one process per node: it ends by itself and its bag evaluates.

The curiosity node exits 0 after its turns; the recorder closes its bag at the run's end (every
turn in metadata.yaml) and exits 0, and records no more of the bridge's ground-truth stream after
it (as a recorder kept open with close_at_run_end false does); `ros2 run grounding evaluate`
prints the running wac's evaluation as lines; computed offline from the bag, and by a wac started
on the bag after the run, it is the same; the categories list gives ids that label_category
takes. The bridge is the simulator (its 15 Hz camera and ground-truth stream on, as by hand),
perception the presence embedder (the quickest to start).
"""

import re
import subprocess
import sys

from conftest import ROOT
from procs import stop_processes, wait_for_log
import yaml

PEERS = ROOT / 'test' / 'fake_peers.py'
TURNS = 30
LIVE_STREAM = 2**40                  # the bridge numbers its live-stream frames from here


class Graph:
    """Processes of one test, started in tmp_path (bags/ lands there), logs beside."""

    def __init__(self, env, folder):
        self.env, self.folder, self.procs = env, folder, {}

    def start(self, name, argv, up=None):
        log = self.folder / f'{name}.log'
        self.procs[name] = subprocess.Popen(argv, env=self.env, cwd=self.folder,
                                            stdout=log.open('w'), stderr=subprocess.STDOUT)
        if up:
            assert wait_for_log(log, up, 60), log.read_text()
        return self.procs[name], log

    def node(self, name, package, executable, *params, up=None):
        return self.start(name, ['ros2', 'run', package, executable, '--ros-args', *params], up)

    def run(self, *argv, timeout=120):
        return subprocess.run(argv, env=self.env, cwd=self.folder, capture_output=True,
                              text=True, timeout=timeout)

    def exit_code(self, name, timeout):
        """Return the exit code of a process that is to end by itself (None: it did not)."""
        try:
            return self.procs[name].wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def stop(self, *names):
        return stop_processes([self.procs[n] for n in names or list(self.procs)])


def _bag_of(log):
    found = re.search(r'\) into (\S+);', log.read_text())
    assert found, log.read_text()
    return found.group(1)


def _end_and_stream(bag):
    """
    Return (log time of the run's end, log times of the recorded live-stream truths).

    The end is when the recorder could know it: the last turn, its snapshot and the RunInfo
    (its turns_requested) all in. On a busy machine the RunInfo's subscription was seen to
    match after the whole run (its turns then came from the publisher's history).
    """
    from curiosity_bag.bag_reader import RunBag
    last_turn, end, info, stream = None, None, None, []
    run = RunBag(bag)
    for topic, stamp, message in run.messages({'/curiosity/turn', '/curiosity/interest_tree',
                                               '/cozmo/ground_truth', '/curiosity/run_info'}):
        if topic == '/curiosity/run_info':
            info = stamp if info is None else info
        elif topic == '/curiosity/turn' and message.index == TURNS - 1:
            last_turn = stamp
        elif topic == '/curiosity/interest_tree' and message.turn_index == TURNS - 1 \
                and end is None:
            end = stamp
        elif topic == '/cozmo/ground_truth' and message.frame_index >= LIVE_STREAM:
            stream.append(stamp)
    return max(last_turn, end, info), stream


def test_the_graph_by_hand_ends_by_itself_and_its_bag_evaluates_as_the_live_wac(ros_env,
                                                                                tmp_path):
    graph = Graph(ros_env, tmp_path)
    try:
        graph.node('bridge', 'cozmo_bridge', 'bridge', up='bridge up')
        graph.node('perception', 'perception', 'perception', '-p', 'embedder:=presence',
                   up='perception up')
        _, rec_log = graph.node('recorder', 'curiosity_bag', 'recorder', up='recorder up')
        _, open_log = graph.node('open_recorder', 'curiosity_bag', 'recorder', '-p',
                                 'bag_root:=open', '-p', 'close_at_run_end:=false',
                                 up='recorder up')
        graph.node('wac', 'grounding', 'wac', up='wac up')
        params = ROOT / 'ros2_ws' / 'install' / 'curiosity' / 'share' / 'curiosity' / \
            'config' / 'experiment2.yaml'
        _, cur_log = graph.node('curiosity', 'curiosity', 'curiosity', '--params-file',
                                str(params), '-p', 'seed:=7', '-p', f'turns:={TURNS}',
                                '-p', 'max_points_per_region:=8', '-p', 'progress_window:=5',
                                # The two recorders and wac listen before the first turn (on
                                # a busy machine a volatile subscription was seen to match late).
                                '-p', 'wait_for_turn_subscribers:=3')
        # It ends by itself: exit 0, every turn logged, its subscribers served first.
        assert graph.exit_code('curiosity', 120) == 0, cur_log.read_text()
        text = cur_log.read_text()
        assert f'will run {TURNS} turns and exit' in text
        lines = re.findall(rf'turn (\d+)/{TURNS}: goal \(-?[\d.]+\u00b0, -?\d+ mm\), '
                           r'(?:object|nothing) seen, category \d+, competence [\d.]+, '
                           r'\d+ categories', text)
        assert [int(n) for n in lines] == list(range(1, TURNS + 1)), text
        assert f'curiosity shutting down ({TURNS} turns, 0 failed)' in text
        # So does the recorder, its bag closed with every turn.
        assert graph.exit_code('recorder', 30) == 0, rec_log.read_text()
        assert f'ended: its {TURNS} turns and the tree after the last (turn {TURNS - 1}) are ' \
            'recorded' in rec_log.read_text()
        bag = tmp_path / _bag_of(rec_log)
        meta = yaml.safe_load((bag / 'metadata.yaml').read_text())
        counts = {t['topic_metadata']['name']: t['message_count']
                  for t in meta['rosbag2_bagfile_information']['topics_with_message_count']}
        assert counts['/curiosity/turn'] == TURNS and counts['/curiosity/frame'] == TURNS
        # The categories to label, and the evaluation, from the running wac, as lines.
        listed = graph.run('ros2', 'run', 'grounding', 'categories')
        assert listed.returncode == 0, listed.stdout + listed.stderr
        assert listed.stdout.startswith('# '), listed.stdout
        ids = [int(i) for i in re.findall(r'^\| (\d+) \|', listed.stdout, re.MULTILINE)]
        assert len(ids) >= 2 and f'categories at turn {TURNS - 1}' in listed.stdout
        label = graph.run('ros2', 'service', 'call', '/grounding/label_category',
                          'curiosity_msgs/srv/LabelCategory',
                          f'{{category_id: {ids[-1]}, word: cat}}')
        assert label.returncode == 0 and 'success=True' in label.stdout, label.stdout
        live = graph.run('ros2', 'run', 'grounding', 'evaluate')
        assert live.returncode == 0, live.stdout + live.stderr
        assert live.stdout.startswith(f'# WAC evaluation at turn {TURNS - 1}\n')
        assert '\\n' not in live.stdout and '| tree points whose turn never arrived | 0 |' \
            in live.stdout
        assert graph.stop('open_recorder', 'wac') == [0, 0]
    finally:
        graph.stop()
    # After the run's end neither recorder took the bridge's stream, and the one kept open
    # recorded what came after: the word and the evaluation.
    open_bag = tmp_path / _bag_of(open_log)
    dropped = re.search(r"(\d+) ground truths after the run's end not recorded",
                        open_log.read_text())
    assert dropped and int(dropped.group(1)) > 0, open_log.read_text()
    for recorded in (bag, open_bag):
        end, stream = _end_and_stream(recorded)
        assert stream and max(stream) <= end, recorded
    from curiosity_bag.bag_reader import RunBag
    kept = {t: m.data for t, _, m in RunBag(open_bag).messages({'/grounding/lexicon',
                                                                '/grounding/evaluation'})}
    assert '"word": "cat"' in kept['/grounding/lexicon'] and kept['/grounding/evaluation']
    # The same evaluation offline, from the bag alone, and from a wac started on the bag.
    offline = graph.run('ros2', 'run', 'grounding', 'evaluate', str(bag))
    assert offline.returncode == 0, offline.stderr
    assert offline.stdout == live.stdout
    assert f'{TURNS} turns (0 failed or empty)' in offline.stderr
    graph.procs = {}
    try:
        graph.node('bag_wac', 'grounding', 'wac', '-p', f'bag:={bag}', up='wac up')
        again = graph.run('ros2', 'run', 'grounding', 'evaluate')
        listed_again = graph.run('ros2', 'run', 'grounding', 'categories')
        assert graph.stop('bag_wac') == [0]
    finally:
        graph.stop()
    assert again.returncode == 0 and again.stdout == live.stdout, again.stdout + again.stderr
    assert listed_again.stdout == listed.stdout
    assert 'serving the recorded run' in (tmp_path / 'bag_wac.log').read_text()


def test_the_recorder_closes_its_bag_when_the_curiosity_node_leaves(ros_env, tmp_path):
    # A run of turns 0 (until stopped) has no last turn: Ctrl-C of the curiosity node ends it.
    graph = Graph(ros_env, tmp_path)
    try:
        graph.start('peers', [sys.executable, str(PEERS), 'robot'], up='fake robot up')
        _, rec_log = graph.node('recorder', 'curiosity_bag', 'recorder', '-p',
                                'log_every_s:=0.0', up='recorder up')
        _, cur_log = graph.node('curiosity', 'curiosity', 'curiosity', '-p', 'turns:=0',
                                up='will run until stopped')
        assert wait_for_log(rec_log, r', 20 turns recorded', 60), rec_log.read_text()
        assert graph.stop('curiosity') == [0]
        assert graph.exit_code('recorder', 30) == 0, rec_log.read_text()
    finally:
        graph.stop()
    text = rec_log.read_text()
    # Every turn the node published is in the bag (a turn cut short by the stop is not one).
    done = re.search(r'recorder shutting down \((\d+) turns, \d+ snapshots; (\d+) turns in '
                     r'bags/', text)
    assert done and done.group(1) == done.group(2) and int(done.group(1)) >= 20, text
    assert f'the curiosity node left the graph after {done.group(1)} turns' in text
    assert 'curiosity shutting down' in cur_log.read_text()
