# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The layout of a run's bag (the contract the run report is made from) and its typestore.

One rosbag2 folder per run, bags/<run-id>/, metadata.yaml version 9 + MCAP storage. Topics,
their types and the QoS their publishers offer (curiosity_common.ros.qos, the bridge's and the
wac node's profiles, restated here without rclpy; the recorder subscribes with the same
durability and a deep queue):

    /curiosity/run_info        curiosity_msgs/msg/RunInfo       the run's identity, once
    /curiosity/turn            curiosity_msgs/msg/Turn          every turn, failed ones too
    /curiosity/interest_tree   curiosity_msgs/msg/InterestTree  every full snapshot (turns 2^k - 1,
                                                                the last, and on a late match)
    /curiosity/interest_tree_update
                               curiosity_msgs/msg/InterestTreeUpdate  what each turn changed
    /curiosity/observation     curiosity_msgs/msg/Observation   each turn's (frame not attached)
    /curiosity/frame           sensor_msgs/msg/Image            the frame captured at each turn
    /cozmo/ground_truth        curiosity_msgs/msg/GroundTruth   every one the bridge publishes
    /cozmo/arena               curiosity_msgs/msg/Arena         the layout and its chance, once
    /grounding/lexicon         std_msgs/msg/String              JSON, latched
    /grounding/evaluation      std_msgs/msg/String              JSON, latched

Observation, frame and tree update carry header.stamp = the stamp of their Turn (and
Turn.frame_index pairs a turn with its GroundTruth). The tree at any turn is the latest snapshot
with the updates after it applied (curiosity_common.tree_updates; RunBag.tree_states()). A bag
of format 2 has a snapshot after every turn and no updates; it reads the same way.
"""

import os

from curiosity_common.topics import (ARENA_TOPIC, EVALUATION_TOPIC, FRAME_TOPIC,
                                     GROUND_TRUTH_TOPIC, LEXICON_TOPIC, OBSERVATION_TOPIC,
                                     RUN_INFO_TOPIC, TREE_TOPIC, TREE_UPDATE_TOPIC, TURN_TOPIC)
from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness, QosReliability,
                                QosTime)
from rosbags.typesys import get_types_from_msg, get_typestore, Stores
from rosbags.typesys.base import Nodetype


def _qos(depth, transient_local=False):
    zero = QosTime(sec=0, nsec=0)
    return Qos(history=QosHistory.KEEP_LAST, depth=depth, reliability=QosReliability.RELIABLE,
               durability=(QosDurability.TRANSIENT_LOCAL if transient_local
                           else QosDurability.VOLATILE),
               deadline=zero, lifespan=zero, liveliness=QosLiveliness.AUTOMATIC,
               liveliness_lease_duration=zero, avoid_ros_namespace_conventions=False)


# topic: (type, (depth, transient_local)) -- the publishers' profiles, all reliable keep-last.
TOPICS = {
    RUN_INFO_TOPIC: ('curiosity_msgs/msg/RunInfo', (1, True)),
    TURN_TOPIC: ('curiosity_msgs/msg/Turn', (1000, True)),
    TREE_TOPIC: ('curiosity_msgs/msg/InterestTree', (1000, True)),
    TREE_UPDATE_TOPIC: ('curiosity_msgs/msg/InterestTreeUpdate', (1000, True)),
    OBSERVATION_TOPIC: ('curiosity_msgs/msg/Observation', (100, True)),
    FRAME_TOPIC: ('sensor_msgs/msg/Image', (100, True)),
    GROUND_TRUTH_TOPIC: ('curiosity_msgs/msg/GroundTruth', (50, False)),
    ARENA_TOPIC: ('curiosity_msgs/msg/Arena', (1, True)),
    LEXICON_TOPIC: ('std_msgs/msg/String', (1, True)),
    EVALUATION_TOPIC: ('std_msgs/msg/String', (1, True)),
}


def bag_topics():
    """Return {topic: (msgtype, [rosbags Qos])} of a run's bag, for BagWriter."""
    return {topic: (msgtype, [_qos(*profile)]) for topic, (msgtype, profile) in TOPICS.items()}


def _referenced(desc):
    kind, payload = desc
    if kind == Nodetype.NAME:
        yield payload
    elif kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
        yield from _referenced(payload[0])


def _share_msg(type_name):
    from ament_index_python.packages import get_package_share_directory, PackageNotFoundError
    package, _, name = type_name.split('/')
    try:
        path = os.path.join(get_package_share_directory(package), 'msg', f'{name}.msg')
        with open(path, encoding='utf-8') as handle:
            return handle.read()
    except (PackageNotFoundError, ValueError, OSError):
        raise LookupError(f"no definition of '{type_name}' in share/{package}/msg (is the "
                          'workspace sourced?)') from None


def register_from_share(store, type_name, _seen=None):
    """Register a 'pkg/msg/Name' type and what it uses from the installed .msg files."""
    seen = set() if _seen is None else _seen
    if type_name in store.fielddefs or type_name in seen:
        return
    seen.add(type_name)
    types = get_types_from_msg(_share_msg(type_name), type_name)
    for _, fields in types.values():
        for _, desc in fields:
            for dependency in _referenced(desc):
                register_from_share(store, dependency, seen)
    store.register(types)


def curiosity_typestore():
    """Return rosbags' Jazzy typestore with every type of the bag layout registered."""
    store = get_typestore(Stores.ROS2_JAZZY)
    for msgtype, _ in TOPICS.values():
        register_from_share(store, msgtype)
    return store


def typestore_from_bag(connections, store=None):
    """Register the types of a bag's connections from the schemas stored in it."""
    store = store or get_typestore(Stores.ROS2_JAZZY)
    for connection in connections:
        if connection.msgtype not in store.fielddefs and connection.msgdef.data:
            store.register(get_types_from_msg(connection.msgdef.data, connection.msgtype))
    return store
