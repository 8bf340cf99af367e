# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
One run's bag as the report's plain records: a thin conversion over curiosity_bag's RunBag.

RunBag checks the folder (metadata, bag format version, storage files) and decodes the
messages with the definitions stored in the bag; this module only flattens the topics the
report reads (curiosity_common.topics: turns, interest-tree snapshots, ground truth, the WAC
lexicon and evaluation, the frames) into TurnRecord / TruthRecord / Run. The run's parameters
are RunBag.info, with run.yaml / experiment.yaml beside the bag merged over them; the arena is
RunBag.arena (None for a bag recorded before /cozmo/arena).

Frames pair with their turn by header stamp (the curiosity node stamps each /curiosity/frame with
its Turn's stamp) and are kept only as small thumbnails, for the contact sheet: one read of the
bag, and a few MB of memory for a 300-turn run.
"""

from dataclasses import dataclass, field
import json
import pathlib

from curiosity_bag.bag_reader import RunBag
from curiosity_bag.errors import BagError
from curiosity_common.topics import (EVALUATION_TOPIC, FRAME_TOPIC, GROUND_TRUTH_TOPIC,
                                     LEXICON_TOPIC, TREE_TOPIC, TREE_UPDATE_TOPIC, TURN_TOPIC)
from curiosity_common.tree_updates import tree_states
import cv2
import numpy as np
import yaml


SIDE_FILES = ('run.yaml', 'experiment.yaml')
READ_TOPICS = (TURN_TOPIC, TREE_TOPIC, TREE_UPDATE_TOPIC, GROUND_TRUTH_TOPIC, EVALUATION_TOPIC,
               LEXICON_TOPIC, FRAME_TOPIC)
THUMBNAIL_WIDTH = 160           # px at most: a 320 x 240 frame is kept at half size
CHANNELS = {'rgb8': (3, False), 'bgr8': (3, True), 'rgba8': (4, False), 'bgra8': (4, True),
            'mono8': (1, False)}


@dataclass
class TurnRecord:
    """One recorded Turn, flattened."""

    index: int
    goal: tuple                 # (rotation_deg, distance_mm) the interest model chose
    executed: tuple             # what the robot reports it did
    goal_was_random: bool
    object_present: bool        # perception's verdict
    competence: float
    learning_progress: float
    region_id: int
    category_id: int
    region_count: int
    frame_index: int
    capture_pose: tuple         # (x_mm, y_mm, heading_deg)
    times: tuple                # (motion_time_s, perception_time_s, model_time_s)
    status: int
    stamp_s: float              # header stamp: when the turn completed
    log_time_s: float           # when the recorder received it
    encoder_name: str = ''
    seed: int = 0
    status_message: str = ''    # why it failed; on an OK turn, what happened before it


@dataclass
class TruthRecord:
    """One recorded GroundTruth: the objects in view of one frame."""

    frame_index: int
    object_names: tuple
    visible_fractions: tuple
    image_area_fractions: tuple
    pose: tuple                 # (x_mm, y_mm, heading_deg)
    stamp_s: float
    log_time_s: float


@dataclass
class Run:
    """Everything the report needs from one bag."""

    path: pathlib.Path
    turns: list = field(default_factory=list)           # TurnRecord, by index
    tree: object = None                                  # the last snapshot, as a dict
    tree_count: int = 0
    truths: list = field(default_factory=list)          # TruthRecord, in log order
    evaluation: object = None                            # the last /grounding/evaluation JSON
    lexicon: object = None                               # the last /grounding/lexicon JSON
    topics: dict = field(default_factory=dict)          # topic -> (type, message count)
    metadata: dict = field(default_factory=dict)        # RunBag.info + side files, merged
    problems: list = field(default_factory=list)        # what could not be used, said
    arena: object = None                                 # RunBag.arena: a dict, or None
    frames: dict = field(default_factory=dict)          # turn index -> RGB thumbnail (uint8)

    @property
    def name(self):
        """Return the run id: the bag folder's name."""
        return self.path.resolve().name


def _seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def _pose(pose):
    return (float(pose.x_mm), float(pose.y_mm), float(pose.heading_deg))


def _turn(msg, log_time_ns):
    # getattr/hasattr: a bag keeps the Turn definition it was recorded with, older ones lack
    # the frame index, the capture pose and the stage times.
    return TurnRecord(
        index=int(msg.index), goal=(float(msg.goal.rotation_deg), float(msg.goal.distance_mm)),
        executed=(float(msg.executed.rotation_deg), float(msg.executed.distance_mm)),
        goal_was_random=bool(msg.goal_was_random), object_present=bool(msg.object_present),
        competence=float(msg.competence), learning_progress=float(msg.learning_progress),
        region_id=int(msg.region_id), category_id=int(msg.category_id),
        region_count=int(msg.region_count), frame_index=int(getattr(msg, 'frame_index', 0)),
        capture_pose=_pose(msg.capture_pose) if hasattr(msg, 'capture_pose') else None,
        times=tuple(float(getattr(msg, name, 0.0)) for name in
                    ('motion_time_s', 'perception_time_s', 'model_time_s')),
        status=int(msg.status), stamp_s=_seconds(msg.header.stamp),
        log_time_s=log_time_ns * 1e-9, encoder_name=str(msg.encoder_name),
        seed=int(msg.seed), status_message=str(getattr(msg, 'status_message', '')))


def _truth(msg, log_time_ns):
    return TruthRecord(
        frame_index=int(msg.frame_index), object_names=tuple(msg.object_names),
        visible_fractions=tuple(float(v) for v in msg.visible_fractions),
        image_area_fractions=tuple(float(v) for v in msg.image_area_fractions),
        pose=_pose(msg.pose), stamp_s=_seconds(msg.header.stamp),
        log_time_s=log_time_ns * 1e-9)


def _tree(snapshots, updates, problems):
    # The tree after the last turn (the snapshots and the updates after them), with the
    # settings of the latest snapshot.
    faults = []
    final = None
    for final in tree_states(snapshots, updates, faults):
        pass
    if faults:
        problems.append(f'{len(faults)} interest-tree updates do not follow on ({faults[0]}); '
                        'the next snapshot was taken instead')
    keys = ('id', 'parent_id', 'depth', 'is_leaf', 'category_id', 'lower_bounds',
            'upper_bounds', 'split_axis', 'split_value', 'point_count', 'point_turn_indices',
            'learning_progress', 'max_leaf_progress')
    settings = max(snapshots, key=lambda t: int(t.turn_index))
    return {'turn_index': int(final[0]), 'split_rule': str(settings.split_rule),
            'max_points_per_region': int(settings.max_points_per_region),
            'axis_names': list(settings.axis_names),
            'regions': [{key: region[key] for key in keys} for region in final[1]]}


def _topic_counts(folder):
    # The page's table of the bag's topics: metadata.yaml's counts (RunBag has checked the
    # file), so the frames need not be read to be counted.
    document = yaml.safe_load((folder / 'metadata.yaml').read_text(encoding='utf-8'))
    topics = {}
    for entry in document['rosbag2_bagfile_information'].get('topics_with_message_count') or []:
        meta = entry.get('topic_metadata') or {}
        kind, count = topics.get(meta.get('name'), (meta.get('type'), 0))
        topics[meta.get('name')] = (kind, count + int(entry.get('message_count') or 0))
    return topics


def _side_metadata(folder, info):
    merged = dict(info)
    for name in SIDE_FILES:
        path = folder / name
        if path.is_file():
            try:
                loaded = yaml.safe_load(path.read_text())
            except yaml.YAMLError as error:
                merged[f'{name} error'] = str(error).splitlines()[0]
                continue
            if isinstance(loaded, dict):
                merged.update(loaded)
    return merged


def _json(text, what, problems):
    try:
        return json.loads(text)
    except ValueError as error:
        problems.append(f'{what}: not JSON ({error})')
        return None


def thumbnail(image, width=THUMBNAIL_WIDTH):
    """
    Return a sensor_msgs/Image (rosbags message) as a small RGB uint8 array.

    Raises ValueError naming what is wrong for an encoding or a size it cannot read.
    """
    encoding = str(image.encoding)
    if encoding not in CHANNELS:
        raise ValueError(f'encoding {encoding!r} is not one of {sorted(CHANNELS)}')
    channels, reverse = CHANNELS[encoding]
    height, cols, step = int(image.height), int(image.width), int(image.step)
    data = np.asarray(image.data, np.uint8)
    if height < 1 or cols < 1 or step < cols * channels or data.size < height * step:
        raise ValueError(f'{cols} x {height} px, step {step}: {data.size} bytes do not fit')
    pixels = data[:height * step].reshape(height, step)[:, :cols * channels]
    pixels = pixels.reshape(height, cols, channels)
    if channels == 1:
        pixels = np.repeat(pixels, 3, axis=2)
    pixels = pixels[:, :, 2::-1] if reverse else pixels[:, :, :3]
    # An integer factor: INTER_AREA then averages whole blocks of pixels (no aliasing, less
    # sensor noise) on OpenCV's fast path, about 0.1 ms a frame.
    factor = max(1, -(-cols // width))
    size = (max(1, cols // factor), max(1, height // factor))
    return cv2.resize(np.ascontiguousarray(pixels), size, interpolation=cv2.INTER_AREA)


def _stamp_key(stamp):
    return (int(stamp.sec), int(stamp.nanosec))


def _arena(bag, problems):
    # getattr: a curiosity_bag older than /cozmo/arena has no RunBag.arena.
    try:
        arena = getattr(bag, 'arena', None)
        arena = arena() if callable(arena) else arena
    except (BagError, ValueError, KeyError, TypeError) as error:
        problems.append(f'/cozmo/arena: cannot be read ({error}); the chance level is '
                        "estimated from the run's turns")
        return None
    if arena is not None and not isinstance(arena, dict):
        problems.append(f'/cozmo/arena: a {type(arena).__name__}, not a dict; left out')
        return None
    return arena


def read_run(path):
    """Read the run bag at path (a rosbag2 folder); raise BagError when it cannot be read."""
    bag = RunBag(path)
    run = Run(path=bag.path, topics=_topic_counts(bag.path),
              metadata=_side_metadata(bag.path, bag.info))
    snapshots, updates = [], []
    turn_stamps, frames, bad_frames = {}, {}, []
    for topic, log_time, msg in bag.messages(READ_TOPICS):
        if topic == TURN_TOPIC:
            run.turns.append(_turn(msg, log_time))
            turn_stamps.setdefault(_stamp_key(msg.header.stamp), int(msg.index))
        elif topic == FRAME_TOPIC:
            try:
                frames.setdefault(_stamp_key(msg.header.stamp), thumbnail(msg))
            except ValueError as error:
                bad_frames.append(str(error))
        elif topic == TREE_TOPIC:
            run.tree_count += 1
            snapshots.append(msg)
        elif topic == TREE_UPDATE_TOPIC:
            updates.append(msg)
        elif topic == GROUND_TRUTH_TOPIC:
            run.truths.append(_truth(msg, log_time))
        elif topic == EVALUATION_TOPIC:
            run.evaluation = _json(msg.data, EVALUATION_TOPIC, run.problems)
        else:
            run.lexicon = _json(msg.data, LEXICON_TOPIC, run.problems)
    if snapshots:
        run.tree = _tree(snapshots, updates, run.problems)
    run.turns.sort(key=lambda t: t.index)
    run.frames = {turn_stamps[key]: image for key, image in frames.items()
                  if key in turn_stamps}
    if bad_frames:
        run.problems.append(f'{len(bad_frames)} {FRAME_TOPIC} frames cannot be shown '
                            f'({bad_frames[0]}); the contact sheet leaves them out')
    if frames and not run.frames:
        run.problems.append(f'no {FRAME_TOPIC} frame carries the stamp of a turn: the contact '
                            'sheet is empty')
    run.arena = _arena(bag, run.problems)
    return run
