# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Small run bags in the recorder's layout, written with rosbags, for the report's tests.

`message(store, type, **fields)` builds a rosbags message with every field not given at its
zero value, so a test names only what it checks.
"""

import json

import numpy as np
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys.base import Nodetype

NUMPY = {'bool': np.bool_, 'byte': np.uint8, 'char': np.uint8, 'int8': np.int8,
         'uint8': np.uint8, 'int16': np.int16, 'uint16': np.uint16, 'int32': np.int32,
         'uint32': np.uint32, 'int64': np.int64, 'uint64': np.uint64, 'float32': np.float32,
         'float64': np.float64}
TOPICS = {'/curiosity/turn': 'curiosity_msgs/msg/Turn',
          '/curiosity/interest_tree': 'curiosity_msgs/msg/InterestTree',
          '/cozmo/ground_truth': 'curiosity_msgs/msg/GroundTruth',
          '/grounding/evaluation': 'std_msgs/msg/String',
          '/grounding/lexicon': 'std_msgs/msg/String'}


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
