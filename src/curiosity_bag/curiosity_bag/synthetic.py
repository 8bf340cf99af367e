# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Small run bags in the recorder's layout, written with rosbags, for tests (no ROS needed).

`message(store, type, **fields)` builds a rosbags message with every field not given at its
zero value, so a test names only what it checks; `write_bag` writes such messages into a plain
rosbag2 folder, `write_run` a run through the project's own BagWriter (turns and frames, split
into files), and `turn_cdr`/`frame_cdr`/`arena_cdr` serialise one Turn, Image or Arena.
"""

import hashlib
import json

from curiosity_bag.bag_layout import bag_topics, curiosity_typestore, TOPICS as LAYOUT
from curiosity_bag.bag_writer import BagWriter
from curiosity_bag.run_metadata import encode_run_info
from curiosity_common.topics import (EVALUATION_TOPIC, FRAME_TOPIC, GROUND_TRUTH_TOPIC,
                                     LEXICON_TOPIC, TREE_TOPIC, TURN_TOPIC)
import numpy as np
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys.base import Nodetype

NUMPY = {'bool': np.bool_, 'byte': np.uint8, 'char': np.uint8, 'int8': np.int8,
         'uint8': np.uint8, 'int16': np.int16, 'uint16': np.uint16, 'int32': np.int32,
         'uint32': np.uint32, 'int64': np.int64, 'uint64': np.uint64, 'float32': np.float32,
         'float64': np.float64}
# The topics a report reads, with their types from the bag layout.
TOPICS = {topic: LAYOUT[topic][0] for topic in (TURN_TOPIC, TREE_TOPIC, GROUND_TRUTH_TOPIC,
                                                EVALUATION_TOPIC, LEXICON_TOPIC)}


def _zero(store, desc):
    kind, payload = desc
    if kind == Nodetype.BASE:
        name = payload[0]
        return '' if name == 'string' else (False if name == 'bool' else NUMPY[name](0).item())
    if kind == Nodetype.NAME:
        return message(store, payload)
    inner = payload[0]
    if inner[0] == Nodetype.BASE and inner[1][0] != 'string':
        return np.zeros(payload[1] if kind == Nodetype.ARRAY else 0, NUMPY[inner[1][0]])
    return [_zero(store, inner) for _ in range(payload[1] if kind == Nodetype.ARRAY else 0)]


def _value(store, desc, value):
    kind, payload = desc
    if kind in (Nodetype.SEQUENCE, Nodetype.ARRAY):
        inner = payload[0]
        if inner[0] == Nodetype.BASE and inner[1][0] != 'string':
            return np.asarray(value, NUMPY[inner[1][0]])
        return [_value(store, inner, v) for v in value]
    if kind == Nodetype.NAME and isinstance(value, dict):
        return message(store, payload, **value)
    return value


def message(store, typename, **values):
    """Return a rosbags message of typename; fields not given are zero."""
    _, fields = store.fielddefs[typename]
    args = {}
    for name, desc in fields:
        args[name] = _value(store, desc, values.pop(name)) if name in values else \
            _zero(store, desc)
    if values:
        raise TypeError(f'{typename} has no field(s) {sorted(values)}')
    return store.types[typename](**args)


def stamp(seconds):
    """Return a header dict stamped at seconds."""
    return {'stamp': {'sec': int(seconds), 'nanosec': int(round((seconds % 1) * 1e9))}}


def write_bag(path, store, messages, custom_data=None):
    """
    Write a rosbag2 MCAP folder at path.

    messages: [(topic, log time in s, fields dict or, for String topics, a JSON-able value)].
    """
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connections = {topic: writer.add_connection(topic, kind, typestore=store)
                       for topic, kind in TOPICS.items()}
        for key, value in (custom_data or {}).items():
            writer.set_custom_data(key, str(value))
        for topic, seconds, fields in sorted(messages, key=lambda m: m[1]):
            kind = TOPICS[topic]
            if kind == 'std_msgs/msg/String':
                msg = message(store, kind, data=json.dumps(fields))
            else:
                msg = message(store, kind, **fields)
            writer.write(connections[topic], int(seconds * 1e9),
                         store.serialize_cdr(msg, kind))
    return path


STORE = curiosity_typestore()
T = STORE.types


def _time(ns):
    return T['builtin_interfaces/msg/Time'](sec=ns // 10**9, nanosec=ns % 10**9)


def _header(ns, frame_id=''):
    return T['std_msgs/msg/Header'](stamp=_time(ns), frame_id=frame_id)


def turn_cdr(index, seed=0, goal=(10.0, 5.0), observed=None, status=0, competence=0.5):
    """Return a serialized curiosity_msgs/Turn."""
    motor = T['curiosity_msgs/msg/MotorCommand']
    pose = T['curiosity_msgs/msg/RobotPose'](x_mm=0.0, y_mm=0.0, heading_deg=0.0)
    observed = np.asarray(observed if observed is not None else np.ones(4), np.float32)
    turn = T['curiosity_msgs/msg/Turn'](
        header=_header((index + 1) * 10**8), index=index, seed=seed,
        goal=motor(rotation_deg=float(goal[0]), distance_mm=float(goal[1])),
        goal_was_random=False, executed=motor(rotation_deg=float(goal[0]),
                                              distance_mm=float(goal[1])),
        capture_pose=pose, final_pose=pose, frame_index=index,
        predicted_vector=np.zeros(observed.size, np.float32),
        observed_vector=observed, object_present=True, encoder_name='fake', competence=competence,
        region_id=0, category_id=0, learning_progress=0.0, region_count=1, motion_time_s=0.0,
        perception_time_s=0.0, model_time_s=0.0, status=status, status_message='')
    return bytes(STORE.serialize_cdr(turn, 'curiosity_msgs/msg/Turn'))


def frame_cdr(index, size=(32, 24)):
    """Return a serialized sensor_msgs/Image."""
    width, height = size
    image = T['sensor_msgs/msg/Image'](
        header=_header((index + 1) * 10**8, 'cozmo_camera'), height=height, width=width,
        encoding='rgb8', is_bigendian=0, step=3 * width,
        data=np.full(3 * width * height, index % 256, np.uint8))
    return bytes(STORE.serialize_cdr(image, 'sensor_msgs/msg/Image'))


def arena_cdr(layout_yaml='objects: []\n', source='arena.yaml', object_in_view_share=0.25,
              object_shares=None, grid=(5.0, 20.0, 576)):
    """Return a serialized curiosity_msgs/Arena (object_shares: {name: share})."""
    shares = dict(object_shares or {})
    arena = T['curiosity_msgs/msg/Arena'](
        header=_header(10**7), source=source, layout_yaml=layout_yaml,
        sha256=hashlib.sha256(layout_yaml.encode('utf-8')).hexdigest(),
        object_in_view_share=float(object_in_view_share), object_names=list(shares),
        object_shares=np.asarray(list(shares.values()), np.float64),
        grid_rotation_step_deg=float(grid[0]), grid_distance_step_mm=float(grid[1]),
        grid_commands=int(grid[2]), grid_refused_commands=0)
    return bytes(STORE.serialize_cdr(arena, 'curiosity_msgs/msg/Arena'))


def info(seed=0, parent=''):
    """Return custom_data of a test run."""
    return encode_run_info({'run_id': 'run', 'preset': 'experiment2', 'seed': seed,
                            'parameters': {'seed': seed}, 'parent_run_id': parent})


def write_run(path, turns, split_turns=10, close=True, frames=True, custom_data=None):
    """Write a run of `turns` turns (and frames) into path; return the writer."""
    writer = BagWriter(path, path.name, bag_topics(), STORE, custom_data or info(),
                       split_turns=split_turns)
    for index in range(turns):
        if frames:
            writer.write(FRAME_TOPIC, (index + 1) * 10**8, frame_cdr(index))
        writer.write(TURN_TOPIC, (index + 1) * 10**8 + 1, turn_cdr(index))
    if close:
        writer.close()
    return writer
