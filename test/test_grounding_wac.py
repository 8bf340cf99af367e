# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `wac` node across process boundaries: `ros2 run grounding wac`, fed and asked over DDS.

This process plays the curiosity node and the bridge: it publishes a synthetic interest tree
(latched, as the curiosity node does), the turns whose observed vectors are the exemplars, and
the simulator's ground truth of their frames; then it calls /grounding/classify,
/grounding/label_category and /grounding/evaluate, bad requests included, and reads the latched
/grounding/lexicon and /grounding/evaluation.
"""

import array
import json
import pathlib
import re
import signal
import subprocess
import time

from curiosity_msgs.msg import GroundTruth, InterestTree, Observation, Region, Turn
from curiosity_msgs.srv import Classify, LabelCategory
from grounding.synthetic import synthetic_run
import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future
from std_msgs.msg import String
from std_srvs.srv import Trigger

READY_TIMEOUT_S = 30.0      # `ros2 run` + rclpy + scikit-learn imports + discovery
CALL_TIMEOUT_S = 10.0       # one request (the first classify trains)
TURN_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST)
LATCHED_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL,
                         history=HistoryPolicy.KEEP_LAST)
# Four separable categories (leaves 3..6 of a two-level tree), 15 exemplars each, 8-d.
RUN = synthetic_run(n_categories=4, per_category=15, dim=8, separation=4.0,
                    objects=('cat', 'elephant'), seed=4)


def _vector(x):
    return array.array('f', [float(v) for v in x])


def _exemplar_of(category):
    return RUN['X'][list(RUN['y']).index(category)]


def _tree_msg(regions, turn_index):
    msg = InterestTree(turn_index=turn_index, split_rule='variance_cosine',
                       axis_names=['rotation_deg', 'distance_mm'])
    for r in regions:
        msg.regions.append(Region(
            id=r['id'], parent_id=r['parent_id'], is_leaf=r['is_leaf'],
            category_id=r['category_id'], lower_child_id=r.get('lower_child_id', -1),
            upper_child_id=r.get('upper_child_id', -1),
            point_count=len(r['point_turn_indices']),
            point_turn_indices=array.array('I', r['point_turn_indices'])))
    return msg


class Ros:
    """The test's side: a context, a node with the publishers and clients, an executor."""

    def __init__(self, context):
        """Create the node, the curiosity / bridge publishers and the wac clients."""
        self.context = context
        self.node = rclpy.create_node('grounding_test', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.tree_pub = self.node.create_publisher(InterestTree, '/curiosity/interest_tree',
                                                   LATCHED_QOS)
        self.turn_pub = self.node.create_publisher(Turn, '/curiosity/turn', TURN_QOS)
        self.truth_pub = self.node.create_publisher(GroundTruth, '/cozmo/ground_truth',
                                                    QoSProfile(depth=100))
        self.classify = self.node.create_client(Classify, '/grounding/classify')
        self.label = self.node.create_client(LabelCategory, '/grounding/label_category')
        self.evaluate = self.node.create_client(Trigger, '/grounding/evaluate')

    def call(self, client, request, timeout_s=CALL_TIMEOUT_S):
        """Call a wac service and return its response."""
        future = client.call_async(request)
        self.executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        assert future.done(), f'{client.srv_name} did not answer in {timeout_s} s'
        return future.result()

    def latched(self, topic, timeout_s=CALL_TIMEOUT_S):
        """Return the latest latched std_msgs/String on topic, as parsed JSON."""
        future = Future()
        sub = self.node.create_subscription(
            String, topic, lambda m: future.done() or future.set_result(m), LATCHED_QOS)
        try:
            self.executor.spin_until_future_complete(future, timeout_sec=timeout_s)
            assert future.done(), f'nothing latched on {topic} in {timeout_s} s'
            return json.loads(future.result().data)
        finally:
            self.node.destroy_subscription(sub)

    def wait_for_subscribers(self, publisher, timeout_s=READY_TIMEOUT_S):
        """Spin until the wac's subscription matched publisher."""
        deadline = time.monotonic() + timeout_s
        while publisher.get_subscription_count() < 1:
            assert time.monotonic() < deadline, f'no subscriber on {publisher.topic_name}'
            self.executor.spin_once(timeout_sec=0.05)

    def close(self):
        """Shut the executor, the node and the context down."""
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.context.try_shutdown()


class Wac:
    """One `ros2 run grounding wac` child process and its log."""

    def __init__(self, env, log_path, *parameters):
        """Start the node with parameters (name:=value strings)."""
        self.log_path = log_path
        self.log = open(log_path, 'w')
        args = ['ros2', 'run', 'grounding', 'wac']
        if parameters:
            args += ['--ros-args'] + [a for p in parameters for a in ('-p', p)]
        self.proc = subprocess.Popen(args, env=env, stdin=subprocess.DEVNULL,
                                     stdout=self.log, stderr=subprocess.STDOUT)

    def text(self):
        """Return the log so far."""
        return pathlib.Path(self.log_path).read_text(errors='replace')

    def wait_for_log(self, pattern, timeout_s=READY_TIMEOUT_S):
        """Wait until the log matches pattern; fail with the log if it does not."""
        deadline = time.monotonic() + timeout_s
        while not re.search(pattern, self.text()):
            assert self.proc.poll() is None, f'wac exited {self.proc.returncode}:\n{self.text()}'
            assert time.monotonic() < deadline, f'{pattern!r} not logged:\n{self.text()}'
            time.sleep(0.05)

    def stop(self):
        """Ctrl-C, then return the exit code (killing it if it hangs)."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        return self.proc.returncode


@pytest.fixture(scope='module')
def ros(_localhost_dds):
    """Give this module's rclpy context and node, shut down at the end."""
    context = Context()
    rclpy.init(args=[], context=context, signal_handler_options=SignalHandlerOptions.NO)
    side = Ros(context)
    try:
        yield side
    finally:
        side.close()


@pytest.fixture(scope='module')
def words_file(tmp_path_factory):
    return tmp_path_factory.mktemp('grounding') / 'words.json'


class WacSlot:
    """The module's one wac process; started by the first test that needs it."""

    node = None
    error = None


@pytest.fixture(scope='module')
def _wac_slot():
    slot = WacSlot()
    try:
        yield slot
    finally:
        if slot.node is not None:
            rc = slot.node.stop()
            text = slot.node.text()
            assert rc == 0, f'wac exited {rc} on Ctrl-C:\n{text}'
            assert 'wac shutting down' in text and 'Traceback' not in text, text


@pytest.fixture
def wac(_wac_slot, ros, ros_env, words_file, tmp_path_factory):
    """Return the running wac node, started once per module with ``ros_env``, ready."""
    slot = _wac_slot
    if slot.node is None:
        slot.node = Wac(ros_env, tmp_path_factory.mktemp('wac') / 'wac.log', 'seed:=3',
                        'negative_ratio:=3.0', f'lexicon_file:={words_file}')
        try:
            slot.node.wait_for_log(r'wac up')
            for client in (ros.classify, ros.label, ros.evaluate):
                deadline = time.monotonic() + READY_TIMEOUT_S
                while not client.wait_for_service(timeout_sec=0.25):
                    assert slot.node.proc.poll() is None, slot.node.text()
                    assert time.monotonic() < deadline, f'{client.srv_name} not seen'
        except AssertionError as error:
            slot.error = str(error)
    if slot.error:
        pytest.fail(slot.error)
    return slot.node


class FedSlot:
    """What feeding the wac node gave, once per module."""

    result = None


@pytest.fixture(scope='module')
def _fed_slot():
    return FedSlot()


@pytest.fixture
def fed(_fed_slot, ros, wac):
    """Return what feeding the wac node once gave (see :func:`_feed`)."""
    if _fed_slot.result is None:
        _fed_slot.result = _feed(ros, wac)
    return _fed_slot.result


def _feed(ros, wac):
    """Feed the run: the root-only tree at turn 0, then turns, ground truth, the full tree."""
    ros.wait_for_subscribers(ros.tree_pub)
    root = [{'id': 0, 'parent_id': -1, 'is_leaf': True, 'category_id': 0,
             'point_turn_indices': []}]
    ros.tree_pub.publish(_tree_msg(root, 0))
    wac.wait_for_log(r'categories at turn 0: \[0\]')
    untrained = ros.call(ros.classify, Classify.Request(
        observation=Observation(sensory_vector=_vector(RUN['X'][0]))))
    ros.wait_for_subscribers(ros.turn_pub)
    ros.wait_for_subscribers(ros.truth_pub)
    for turn, x in zip(RUN['turns'], RUN['X']):
        ros.turn_pub.publish(Turn(index=int(turn), observed_vector=_vector(x),
                                  frame_index=RUN['frames'][turn], status=Turn.STATUS_OK))
    # A failed turn and a turn of another length: neither becomes an exemplar.
    ros.turn_pub.publish(Turn(index=900, observed_vector=_vector([0.0] * 8),
                              status=Turn.STATUS_PERCEPTION_FAILED))
    ros.turn_pub.publish(Turn(index=901, observed_vector=_vector([0.0] * 3),
                              status=Turn.STATUS_OK))
    for turn, name in zip(RUN['turns'], RUN['objects']):
        ros.truth_pub.publish(GroundTruth(frame_index=RUN['frames'][turn],
                                          object_names=[name, 'wall'],
                                          image_area_fractions=[0.3, 0.05]))
    last = int(max(RUN['turns']))
    ros.tree_pub.publish(_tree_msg(RUN['regions'], last))
    wac.wait_for_log(rf'categories at turn {last}: \[3, 4, 5, 6\]')
    # Turns and ground truth travel on topics of their own: wait until the evaluation sees
    # every exemplar and the truth of every one (DDS promises no order between topics).
    deadline = time.monotonic() + CALL_TIMEOUT_S
    while True:
        report = ros.call(ros.evaluate, Trigger.Request())
        if report.success and '| exemplars | 60 |' in report.message and \
                '| exemplars without ground truth | 0 |' in report.message:
            break
        assert time.monotonic() < deadline, report.message
        ros.executor.spin_once(timeout_sec=0.1)
    return {'untrained': untrained, 'report': report.message}


def _classify(ros, x):
    return ros.call(ros.classify, Classify.Request(observation=Observation(
        sensory_vector=_vector(x))))


def test_before_training_classify_says_why(fed):
    response = fed['untrained']
    assert not response.success
    assert 'no category classifier is trained yet' in response.message
    assert response.prediction.category_id == -1


def test_classify_answers_the_category_with_its_ranking(ros, fed):
    for category in (3, 4, 5, 6):
        response = _classify(ros, _exemplar_of(category))
        assert response.success, response.message
        p = response.prediction
        assert p.category_id == category and p.confidence > 0.5
        assert sorted(p.ranked_category_ids) == [3, 4, 5, 6]
        assert p.ranked_category_ids[0] == category
        assert list(p.ranked_confidences) == sorted(p.ranked_confidences, reverse=True)


def test_label_by_id_and_by_observation_are_kept_and_published(ros, fed, words_file):
    response = ros.call(ros.label, LabelCategory.Request(word='toy cat', category_id=3))
    assert response.success and response.category_id == 3, response.message
    pointed = Observation(sensory_vector=_vector(_exemplar_of(4)))
    response = ros.call(ros.label, LabelCategory.Request(word='elephant', category_id=-1,
                                                         observation=pointed))
    assert response.success and response.category_id == 4, response.message
    assert _classify(ros, _exemplar_of(3)).prediction.word == 'toy cat'
    assert _classify(ros, _exemplar_of(4)).prediction.word == 'elephant'
    assert _classify(ros, _exemplar_of(5)).prediction.word == ''
    published = ros.latched('/grounding/lexicon')
    expected = [{'category_id': 3, 'word': 'toy cat'}, {'category_id': 4, 'word': 'elephant'}]
    assert published['words'] == expected
    assert json.loads(words_file.read_text())['words'] == expected


@pytest.mark.parametrize('word,category,vector,reason', [
    ('', 5, None, 'word is empty'),
    ('x' * 65, 5, None, 'word is 65 characters long; at most 64'),
    ('ca\tt', 5, None, 'non-printable character'),
    ('dog', 42, None, r'unknown category id 42; the categories now are \[3, 4, 5, 6\]'),
    ('dog', 0, None, 'unknown category id 0'),
    ('dog', -1, [1.0, 2.0, 3.0], 'vectors of 3 values; the classifiers were trained on 8'),
    ('dog', -1, [], 'observation has no sensory_vector'),
])
def test_bad_label_requests_get_a_clear_error_and_change_nothing(
        ros, fed, words_file, word, category, vector, reason):
    before = ros.latched('/grounding/lexicon')
    file_before = words_file.read_text() if words_file.exists() else None
    request = LabelCategory.Request(word=word, category_id=category)
    if vector is not None:
        request.observation.sensory_vector = _vector(vector)
    response = ros.call(ros.label, request)
    assert not response.success and re.search(reason, response.message), response.message
    assert response.category_id == -1
    assert ros.latched('/grounding/lexicon') == before
    assert (words_file.read_text() if words_file.exists() else None) == file_before


@pytest.mark.parametrize('vector,reason', [
    ([1.0] * 5, 'vectors of 5 values; the classifiers were trained on 8'),
    ([], 'expected vectors of at least one value'),
    ([float('nan')] * 8, 'NaN or infinite'),
])
def test_bad_classify_requests_get_a_clear_error(ros, fed, vector, reason):
    response = _classify(ros, vector)
    assert not response.success and reason in response.message, response.message
    assert response.prediction.category_id == -1


def test_evaluate_returns_the_report_and_publishes_its_json(ros, fed):
    report = fed['report']
    assert '## Paper table (one held-out exemplar per category)' in report
    assert '| random baseline (1 / categories evaluated) | 1/4 = 25.0 % |' in report
    assert '| category purity | 100.0 % |' in report
    data = ros.latched('/grounding/evaluation')
    assert data['markdown'] == report
    assert data['evaluated_categories'] == [3, 4, 5, 6]
    assert data['exact_accuracy'] > 0.9 and data['seed'] == 3
    assert {c['object'] for c in data['categories']} == {'cat', 'elephant'}
    # Same seed, same data: the same evaluation.
    again = ros.call(ros.evaluate, Trigger.Request())
    assert again.success and again.message == report


def test_the_node_logged_what_it_ignored(wac, fed):
    wac.wait_for_log(r'turn ignored: turn 901: vectors of 3 values')


def test_each_refused_turn_and_a_malformed_tree_get_their_own_line(ros, wac, fed):
    first = int(RUN['turns'][0])
    for turn in (Turn(index=910, observed_vector=_vector([0.0] * 3), status=Turn.STATUS_OK),
                 Turn(index=911, observed_vector=_vector([1.0] * 5), status=Turn.STATUS_OK),
                 Turn(index=912, observed_vector=_vector([float('nan')] * 8),
                      status=Turn.STATUS_OK),
                 Turn(index=first, observed_vector=_vector(RUN['X'][0] + 1.0),
                      frame_index=RUN['frames'][first], status=Turn.STATUS_OK)):
        ros.turn_pub.publish(turn)
    wac.wait_for_log(r"turn ignored: turn 910: vectors of 3 values; the run's vectors have 8")
    wac.wait_for_log(r'turn ignored: turn 911: vectors of 5 values')
    wac.wait_for_log(r'turn ignored: turn 912: vectors hold NaN')
    wac.wait_for_log(rf'turn ignored: turn {first} arrived twice with a different vector; the '
                     'first one is kept')
    regions = [dict(r) for r in RUN['regions']]
    regions[4]['point_turn_indices'] = (list(regions[4]['point_turn_indices'])
                                        + [regions[3]['point_turn_indices'][0]])
    ros.tree_pub.publish(_tree_msg(regions, 7777))
    wac.wait_for_log(r'interest tree at turn 7777 ignored \(the tree of turn \d+ stays in '
                     r'use\): turn \d+ is a point of two leaves')
    ros.tree_pub.publish(_tree_msg(RUN['regions'], int(max(RUN['turns']))))
    response = _classify(ros, _exemplar_of(5))
    assert response.success and response.prediction.category_id == 5, response.message
    assert sorted(response.prediction.ranked_category_ids) == [3, 4, 5, 6]


def test_a_restarted_node_loads_the_words_of_the_run(ros_env, fed, words_file, tmp_path):
    assert json.loads(words_file.read_text())['words'], 'the labelling test runs first'
    # A second wac beside the first: it is only asked to start, load the file and stop.
    other = Wac(ros_env, tmp_path / 'wac2.log', f'lexicon_file:={words_file}',
                'negative_ratio:=2.0')
    try:
        other.wait_for_log(r'2 words loaded from ')
        other.wait_for_log(r'wac up; .*2 words')
    finally:
        assert other.stop() == 0, other.text()
