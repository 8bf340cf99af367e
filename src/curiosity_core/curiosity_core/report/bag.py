# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Read one run from its rosbag2 folder (metadata.yaml + MCAP) into plain Python records.

The bag layout (the recorder's contract): /curiosity/turn (Turn), /curiosity/interest_tree
(InterestTree, every snapshot), /curiosity/observation, /curiosity/frame, /cozmo/ground_truth
(GroundTruth), /grounding/lexicon and /grounding/evaluation (std_msgs/String JSON). Run
parameters come from metadata custom_data and from run.yaml / experiment.yaml beside it.

Messages are decoded with the definitions stored in the bag itself (rosbags' AnyReader), so a bag
recorded with older message definitions still reads; a bag without them falls back to the
definitions installed in share/curiosity_msgs/msg.
"""

from dataclasses import dataclass, field
import json
import pathlib

import yaml

TURN_TOPIC = '/curiosity/turn'
TREE_TOPIC = '/curiosity/interest_tree'
TRUTH_TOPIC = '/cozmo/ground_truth'
EVALUATION_TOPIC = '/grounding/evaluation'
LEXICON_TOPIC = '/grounding/lexicon'
SIDE_FILES = ('run.yaml', 'experiment.yaml')


class BagError(Exception):
    """The folder is not a readable run bag; the message says what is wrong."""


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
    metadata: dict = field(default_factory=dict)        # custom_data + side files, merged
    problems: list = field(default_factory=list)        # messages that could not be decoded

    @property
    def name(self):
        """Return the run id: the bag folder's name."""
        return self.path.resolve().name


def _seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def _pose(pose):
    return (float(pose.x_mm), float(pose.y_mm), float(pose.heading_deg))


def _turn(msg, log_time_ns):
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
        seed=int(msg.seed))


def _truth(msg, log_time_ns):
    return TruthRecord(
        frame_index=int(msg.frame_index), object_names=tuple(msg.object_names),
        visible_fractions=tuple(float(v) for v in msg.visible_fractions),
        image_area_fractions=tuple(float(v) for v in msg.image_area_fractions),
        pose=_pose(msg.pose), stamp_s=_seconds(msg.header.stamp),
        log_time_s=log_time_ns * 1e-9)


def _tree(msg):
    regions = []
    for r in msg.regions:
        regions.append(dict(
            id=int(r.id), parent_id=int(r.parent_id), depth=int(r.depth),
            is_leaf=bool(r.is_leaf), category_id=int(r.category_id),
            lower_bounds=[float(v) for v in r.lower_bounds],
            upper_bounds=[float(v) for v in r.upper_bounds],
            split_axis=int(r.split_axis), split_value=float(r.split_value),
            point_count=int(r.point_count),
            point_turn_indices=[int(v) for v in r.point_turn_indices],
            learning_progress=float(r.learning_progress),
            max_leaf_progress=float(r.max_leaf_progress)))
    return dict(turn_index=int(msg.turn_index), split_rule=str(msg.split_rule),
                max_points_per_region=int(msg.max_points_per_region),
                axis_names=list(msg.axis_names), regions=regions)


def installed_typestore():
    """Return a ROS 2 Jazzy typestore with the installed curiosity_msgs types registered."""
    from ament_index_python.packages import get_package_share_directory
    from rosbags.typesys import get_types_from_msg, get_typestore, Stores

    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    share = pathlib.Path(get_package_share_directory('curiosity_msgs')) / 'msg'
    for path in sorted(share.glob('*.msg')):
        types.update(get_types_from_msg(path.read_text(), f'curiosity_msgs/msg/{path.stem}'))
    store.register(types)
    return store


def _side_metadata(folder):
    merged = {}
    try:
        info = yaml.safe_load((folder / 'metadata.yaml').read_text()) or {}
        custom = info.get('rosbag2_bagfile_information', {}).get('custom_data') or {}
        merged.update({str(k): v for k, v in dict(custom).items()})
    except (yaml.YAMLError, AttributeError, TypeError, ValueError):
        pass                                    # the reader below names a broken metadata.yaml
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


def read_run(path):
    """Read the run bag at path (a rosbag2 folder); raise BagError when it cannot be read."""
    from rosbags.highlevel import AnyReader, AnyReaderError

    folder = pathlib.Path(path)
    if not folder.is_dir():
        raise BagError(f'{folder}: no such bag folder')
    if not (folder / 'metadata.yaml').is_file():
        raise BagError(f'{folder}: no metadata.yaml (not a rosbag2 folder, or the recorder was '
                       'killed before closing the bag)')
    try:
        store = installed_typestore()
    except Exception:  # noqa: B902 - without the workspace the bag's own definitions still do
        store = None
    run = Run(path=folder)
    try:
        with AnyReader([folder], default_typestore=store) as reader:
            run.metadata = _side_metadata(folder)
            for c in reader.connections:
                kind, count = run.topics.get(c.topic, (c.msgtype, 0))
                run.topics[c.topic] = (kind, count + c.msgcount)
            wanted = [c for c in reader.connections if c.topic in (
                TURN_TOPIC, TREE_TOPIC, TRUTH_TOPIC, EVALUATION_TOPIC, LEXICON_TOPIC)]
            last_tree = None
            for connection, log_time, raw in reader.messages(connections=wanted):
                try:
                    msg = reader.deserialize(raw, connection.msgtype)
                except Exception as error:  # noqa: B902 - one bad message must not end it
                    run.problems.append(f'{connection.topic} at {log_time}: cannot decode '
                                        f'({error})')
                    continue
                if connection.topic == TURN_TOPIC:
                    run.turns.append(_turn(msg, log_time))
                elif connection.topic == TREE_TOPIC:
                    run.tree_count += 1
                    if last_tree is None or msg.turn_index >= last_tree.turn_index:
                        last_tree = msg
                elif connection.topic == TRUTH_TOPIC:
                    run.truths.append(_truth(msg, log_time))
                elif connection.topic == EVALUATION_TOPIC:
                    run.evaluation = _json(msg.data, EVALUATION_TOPIC, run.problems)
                else:
                    run.lexicon = _json(msg.data, LEXICON_TOPIC, run.problems)
            if last_tree is not None:
                run.tree = _tree(last_tree)
    except (AnyReaderError, OSError, ValueError, KeyError) as error:
        raise BagError(f'{folder}: cannot read the bag ({type(error).__name__}: {error})') \
            from None
    run.turns.sort(key=lambda t: t.index)
    return run
