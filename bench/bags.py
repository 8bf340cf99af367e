# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Benchmark of run bags: the cost of recording per turn and the speed of replay and resume.

    python bench/bags.py [--turns 300] [--dim 519] [--bag bags/<run-id> | --bag '']

A 300-turn experiment-2 run (a toy world of dim-d vectors, the agent's own turns and trees) is
recorded with the recorder's BagWriter: per turn a Turn, an InterestTree snapshot, an
Observation, a 320x240 rgb8 frame and a GroundTruth, each flushed to disk as the recorder does.
Its frame is uniform noise, which no compressor shrinks: the recorded bag's figures are the
ones to read for compression. Printed (one JSON line each):

- record: the writer's time per turn (serialized messages in, on disk out; the recorder's own
  process pays it, not the loop) and the bytes per turn, with each chunk compression (none,
  zstd at the writer's level and at level 3): also bytes per turn with the frames aside and the
  median time per message of a frame and of a Turn;
- recorded: the same for the messages of a recorded bag (`--bag`, by default the newest bag
  under bags/ if there is one) written again, as recorded, by the BagWriter;
- publish: what the curiosity node pays per turn for recording (publishing the frame and the
  observation through rclpy, no subscriber);
- replay: reading the bag's turns and snapshots and rebuilding the interest tree with the
  ReplayChecker, every snapshot compared (what the `replay` node does, minus DDS);
- resume: re-deriving the agent, RNG included, from the bag (curiosity_core.resume).
"""

import argparse
import json
import pathlib
import struct
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
for package in ('curiosity_core', 'curiosity_common', 'curiosity_bag'):
    sys.path.insert(0, str(ROOT / 'src' / package))

from curiosity_bag import bag_writer  # noqa: E402
from curiosity_bag.bag_layout import bag_topics, curiosity_typestore  # noqa: E402
from curiosity_bag.bag_reader import RunBag  # noqa: E402
from curiosity_bag.bag_writer import BagWriter  # noqa: E402
from curiosity_bag.run_metadata import encode_run_info  # noqa: E402
from curiosity_common.topics import (FRAME_TOPIC, GROUND_TRUTH_TOPIC,  # noqa: E402
                                     OBSERVATION_TOPIC, TREE_TOPIC, TURN_TOPIC)
from curiosity_common.tree_updates import region_dict  # noqa: E402
from curiosity_core.agent import CuriosityAgent  # noqa: E402
from curiosity_core.presets import preset_config  # noqa: E402
from curiosity_core.replay import ReplayChecker  # noqa: E402
from curiosity_core.resume import rederive  # noqa: E402

STORE = curiosity_typestore()
T = STORE.types


def _header(ns, frame_id='cozmo_camera'):
    stamp = T['builtin_interfaces/msg/Time'](sec=ns // 10**9, nanosec=ns % 10**9)
    return T['std_msgs/msg/Header'](stamp=stamp, frame_id=frame_id)


def simulate(turns, dim, seed=0):
    """Return [(per-turn messages as (topic, rosbags message))] of a toy experiment-2 run."""
    config = preset_config('experiment2')
    agent = CuriosityAgent(config, seed)
    rng = np.random.default_rng(seed)
    prototypes = rng.normal(size=(2, dim))
    motor = T['curiosity_msgs/msg/MotorCommand']
    pose = T['curiosity_msgs/msg/RobotPose'](x_mm=0.0, y_mm=0.0, heading_deg=0.0)
    image = rng.integers(0, 255, 320 * 240 * 3, dtype=np.uint8)
    out = []
    for _ in range(turns):
        proposal = agent.propose()
        angle = proposal.goal[0]
        seen = 0 if abs(angle - 55) < 40 else 1 if abs(abs(angle) - 180) < 30 else None
        observed = (-np.ones(dim) if seen is None
                    else prototypes[seen] + rng.normal(0, .1, dim)).astype(np.float32)
        outcome = agent.observe(proposal, observed)
        ns = (proposal.turn_index + 1) * 10**8
        goal = motor(rotation_deg=float(proposal.goal[0]), distance_mm=float(proposal.goal[1]))
        turn = T['curiosity_msgs/msg/Turn'](
            header=_header(ns, ''), index=proposal.turn_index, seed=seed, goal=goal,
            goal_was_random=proposal.was_random, executed=goal, capture_pose=pose, final_pose=pose,
            frame_index=proposal.turn_index, predicted_vector=outcome.prediction,
            observed_vector=observed, object_present=seen is not None, encoder_name='toy',
            competence=outcome.competence, region_id=proposal.region_id,
            category_id=proposal.category_id, learning_progress=outcome.learning_progress,
            region_count=outcome.region_count, motion_time_s=0.0, perception_time_s=0.0,
            model_time_s=0.0, status=0, status_message='')
        regions = [T['curiosity_msgs/msg/Region'](**{
            k: (np.asarray(v, np.float64) if k.endswith('bounds') else
                np.asarray(v, np.uint32) if k == 'point_turn_indices' else v)
            for k, v in r.items()}) for r in agent.regions()]
        tree = T['curiosity_msgs/msg/InterestTree'](
            header=_header(ns, ''), turn_index=proposal.turn_index,
            split_rule=config.split_rule, max_points_per_region=config.max_points_per_region,
            max_depth=config.max_depth, progress_window=config.progress_window,
            axis_names=list(config.axis_names), regions=regions)
        roi = T['sensor_msgs/msg/RegionOfInterest'](x_offset=0, y_offset=0, height=0, width=0,
                                                    do_rectify=False)
        frame = T['sensor_msgs/msg/Image'](header=_header(ns), height=240, width=320,
                                           encoding='rgb8', is_bigendian=0, step=960,
                                           data=image)
        empty = T['sensor_msgs/msg/Image'](header=_header(0, ''), height=0, width=0,
                                           encoding='', is_bigendian=0, step=0,
                                           data=np.zeros(0, np.uint8))
        observation = T['curiosity_msgs/msg/Observation'](
            header=_header(ns), object_present=seen is not None, sensory_vector=observed,
            encoder_name='toy', detector_name='toy', box=roi, detection_confidence=1.0,
            mask_area_fraction=0.1, mask_mean_pixel_value=200.0,
            frame_index=proposal.turn_index, frame=empty)
        truth = T['curiosity_msgs/msg/GroundTruth'](
            header=_header(ns), frame_index=proposal.turn_index, object_names=['cat'],
            visible_fractions=np.ones(1, np.float32),
            image_area_fractions=np.full(1, .1, np.float32), pose=pose)
        out.append([(FRAME_TOPIC, frame), (GROUND_TRUTH_TOPIC, truth),
                    (OBSERVATION_TOPIC, observation), (TURN_TOPIC, turn), (TREE_TOPIC, tree)])
    return config, out


def bytes_by_topic(folder):
    """Return {topic: bytes on disk} of a bag's files: its chunks and their message indexes."""
    from mcap.reader import make_reader
    sizes = {None: 0}                       # None: headers, metadata, the summary
    for path in folder.glob('*.mcap'):
        data = path.read_bytes()
        with open(path, 'rb') as handle:
            channels = make_reader(handle).get_summary().channels
        offset, pending = 8, 0
        while offset + 9 <= len(data) - 8:
            opcode, length = data[offset], struct.unpack_from('<Q', data, offset + 1)[0]
            size = 9 + length
            if opcode == 0x06:              # a chunk: its message index, next, names its topic
                pending += size
            elif opcode == 0x07:
                topic = channels[struct.unpack_from('<H', data, offset + 9)[0]].topic
                sizes[topic] = sizes.get(topic, 0) + pending + size
                pending = 0
            else:
                sizes[None] += size
            offset += size
        sizes[None] += len(data) - offset + pending
    return sizes


def write_bag(folder, turns, compression, level=None):
    """
    Write serialized turns [[(topic, log time, data)]] with a BagWriter, timing each message.

    Return {'ms_per_turn', 'bytes_per_turn', 'bytes_per_turn_without_frames', 'ms_frame',
    'ms_turn'} (the last two: median ms per message on that topic).
    """
    info = encode_run_info({'run_id': 'bench', 'preset': 'experiment2', 'seed': 0})
    saved = bag_writer.ZSTD_LEVEL
    bag_writer.ZSTD_LEVEL = saved if level is None else level
    per_topic = {FRAME_TOPIC: [], TURN_TOPIC: []}
    try:
        clock = time.perf_counter
        start = clock()
        writer = BagWriter(folder, folder.name, bag_topics(), STORE, info, split_turns=100,
                           compression=compression)
        for turn in turns:
            for topic, stamp, data in turn:
                before = clock()
                writer.write(topic, stamp, data)
                if topic in per_topic:
                    per_topic[topic].append(clock() - before)
        writer.close()
        elapsed = clock() - start
    finally:
        bag_writer.ZSTD_LEVEL = saved
    size = sum(p.stat().st_size for p in folder.glob('*.mcap'))
    frames = bytes_by_topic(folder).get(FRAME_TOPIC, 0)
    return {'ms_per_turn': round(elapsed / len(turns) * 1e3, 3),
            'kib_per_turn': round(size / len(turns) / 1024, 1),
            'bytes_per_turn_without_frames': round((size - frames) / len(turns)),
            'ms_frame': round(float(np.median(per_topic[FRAME_TOPIC] or [0])) * 1e3, 3),
            'ms_turn': round(float(np.median(per_topic[TURN_TOPIC] or [0])) * 1e3, 3)}


CASES = (('', None), ('zstd', None), ('zstd', 3))      # none, the writer's level, rosbags'


def bench_record(folder, run):
    """Write the run as the recorder does, once per case; return [(case, figures)]."""
    types = {topic: msgtype for topic, (msgtype, _) in bag_topics().items()}
    turns = [[(topic, (index + 1) * 10**8 + offset, bytes(STORE.serialize_cdr(m, types[topic])))
              for offset, (topic, m) in enumerate(turn)] for index, turn in enumerate(run)]
    return [((compression, _level(compression, level)),
             write_bag(folder / f'case{number}', turns, compression, level))
            for number, (compression, level) in enumerate(CASES)]


def _level(compression, level):
    """Return the zstd level a case writes at (None: no compression)."""
    if not compression:
        return None
    return bag_writer.ZSTD_LEVEL if level is None else level


def recorded_turns(bag):
    """Return a recorded bag's messages as [[(topic, log time, data)]] a turn, and the count."""
    from mcap.reader import make_reader
    known = bag_topics()
    messages = []
    for path in sorted(bag.glob('*.mcap'), key=lambda p: int(p.stem.rsplit('_', 1)[1])):
        with open(path, 'rb') as handle:
            messages += [(channel.topic, message.log_time, message.data)
                         for _, channel, message in make_reader(handle).iter_messages()
                         if channel.topic in known]
    turns, current = [], []
    for message in messages:
        current.append(message)
        if message[0] == TURN_TOPIC:
            turns.append(current)
            current = []
    if current:
        turns.append(current)
    return turns, sum(1 for m in messages if m[0] == TURN_TOPIC)


def newest_bag():
    """Return the newest bag folder under bags/ (or None)."""
    found = sorted((p for p in (ROOT / 'bags').glob('*/metadata.yaml')),
                   key=lambda p: p.stat().st_mtime)
    return found[-1].parent if found else None


def bench_publish(turns):
    """Return the curiosity node's ms per turn to publish a frame and an observation."""
    from curiosity_common.ros.qos import TURN_DATA_QOS
    from curiosity_msgs.msg import Observation
    import rclpy
    from sensor_msgs.msg import Image
    rclpy.init()
    try:
        node = rclpy.create_node('bench_bags')
        frames = node.create_publisher(Image, '/bench/frame', TURN_DATA_QOS)
        observations = node.create_publisher(Observation, '/bench/observation', TURN_DATA_QOS)
        image = Image(height=240, width=320, encoding='rgb8', step=960,
                      data=bytes(320 * 240 * 3))
        observation = Observation(sensory_vector=[0.5] * 519)
        start = time.perf_counter()
        for _ in range(turns):
            frames.publish(image)
            observations.publish(observation)
        elapsed = time.perf_counter() - start
        node.destroy_node()
    finally:
        rclpy.try_shutdown()
    return elapsed / turns * 1e3


def bench_replay(folder, config):
    """Return (seconds to read + rebuild + compare every snapshot, checks, matches)."""
    start = time.perf_counter()
    bag = RunBag(folder)
    checker = ReplayChecker(config)
    for topic, _, message in bag.messages({TURN_TOPIC, TREE_TOPIC}):
        if topic == TURN_TOPIC:
            checker.on_turn(int(message.index), message.status == 0,
                            [message.goal.rotation_deg, message.goal.distance_mm],
                            message.predicted_vector, message.observed_vector,
                            message.competence)
        else:
            checker.on_snapshot(int(message.turn_index),
                                [region_dict(r) for r in message.regions])
    elapsed = time.perf_counter() - start
    return elapsed, len(checker.checks), sum(c.matches for c in checker.checks)


def bench_resume(folder, config):
    """Return seconds to re-derive the agent from the bag."""
    start = time.perf_counter()
    agent = rederive(config, 0, RunBag(folder).turns())
    return time.perf_counter() - start, agent.turns


def main():
    """Print the figures, one JSON line each."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('--turns', type=int, default=300)
    parser.add_argument('--dim', type=int, default=519)
    parser.add_argument('--bag', default=None,
                        help="a recorded bag to write again ('' for none; default: the newest "
                        'under bags/)')
    args = parser.parse_args()
    config, run = simulate(args.turns, args.dim)
    with tempfile.TemporaryDirectory() as tmp:
        for (compression, level), figures in bench_record(pathlib.Path(tmp) / 'toy', run):
            print(json.dumps({'case': 'record', 'turns': args.turns, 'dim': args.dim,
                              'compression': compression, 'zstd_level': level, **figures,
                              'target_ms': 2.0, 'frame': 'uniform noise (incompressible)'}))
        bag = newest_bag() if args.bag is None else pathlib.Path(args.bag) if args.bag else None
        if bag is not None:
            turns, count = recorded_turns(bag)
            for number, (compression, level) in enumerate(CASES):
                figures = write_bag(pathlib.Path(tmp) / f'recorded{number}', turns, compression,
                                    level)
                print(json.dumps({'case': 'recorded', 'bag': str(bag), 'turns': count,
                                  'compression': compression,
                                  'zstd_level': _level(compression, level), **figures}))
        folder = pathlib.Path(tmp) / 'toy' / 'case1'          # the default: zstd
        print(json.dumps({'case': 'publish', 'ms_per_turn': round(bench_publish(args.turns), 3),
                          'what': 'frame 320x240 rgb8 + 519-d observation, rclpy'}))
        seconds, checks, matches = bench_replay(folder, config)
        print(json.dumps({'case': 'replay', 'turns': args.turns, 'seconds': round(seconds, 3),
                          'snapshots_compared': checks, 'matching': matches,
                          'target_s': 3.0}))
        seconds, turns = bench_resume(folder, config)
        print(json.dumps({'case': 'resume', 'turns': turns, 'seconds': round(seconds, 3)}))
    return 0


if __name__ == '__main__':
    sys.exit(main())
