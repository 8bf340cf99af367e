# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Read a run's bag back (rosbags, no rclpy): its run info, turns and tree snapshots.

    run = RunBag('bags/20261214T041500Z_experiment2_s0')
    run.info['seed'], run.turns(), run.trees()
    for turn_index, regions in run.tree_states(): ...   # the tree after every turn
    run.arena['layout'], run.arena['object_in_view_share']   # None for a bag without the arena
    lineage('bags/<child>')      # [root run, ..., child]: a resumed run's ancestors first

The storage files are checked before rosbags opens them, so a truncated or corrupt file, a
folder without metadata.yaml or a bag of another project raises BagError naming the file and
what is wrong (and, where it helps, the reindex command).
"""

import pathlib

from curiosity_bag.bag_layout import (ARENA_TOPIC, TREE_TOPIC, TREE_UPDATE_TOPIC, TURN_TOPIC,
                                      typestore_from_bag)
from curiosity_bag.bag_writer import zstd
from curiosity_bag.errors import BagError
from curiosity_bag.recovery import storage_problem
from curiosity_bag.run_metadata import decode_run_info
from curiosity_common.tree_updates import tree_states
from rosbags.rosbag2 import Reader, ReaderError
from rosbags.typesys import get_typestore, Stores
import yaml


def _reindex_hint(bag_dir):
    return f'`ros2 run curiosity_bag reindex {bag_dir}` recovers what it can'


class RunBag:
    """One run's bag folder, checked at construction."""

    def __init__(self, bag_dir):
        self.path = pathlib.Path(bag_dir)
        if not self.path.is_dir():
            raise BagError(f'{self.path}: is not a folder (expected a bag folder, '
                           'bags/<run-id>)')
        meta_path = self.path / 'metadata.yaml'
        if not meta_path.is_file():
            raise BagError(f'{meta_path}: is missing; {_reindex_hint(self.path)}')
        try:
            document = yaml.safe_load(meta_path.read_text(encoding='utf-8'))
            info = document['rosbag2_bagfile_information']
            files = list(info.get('relative_file_paths') or [])
            custom_data = info.get('custom_data') or {}
        except (yaml.YAMLError, UnicodeDecodeError, KeyError, TypeError,
                AttributeError) as error:
            raise BagError(f'{meta_path}: is not rosbag2 metadata ({type(error).__name__}: '
                           f'{error})') from None
        try:
            self.info = decode_run_info(custom_data, str(meta_path))
        except ValueError as error:
            raise BagError(str(error)) from None
        if not files:
            raise BagError(f'{meta_path}: lists no storage file (the recorder was stopped '
                           f'before its first split); {_reindex_hint(self.path)}')
        for name in files:
            problem = storage_problem(self.path / name)
            if problem:
                raise BagError(f'{self.path / name}: {problem}; {_reindex_hint(self.path)}')
        self.run_id = self.info['run_id'] or self.path.name
        self._store = None
        self._arena = False             # not read yet (None: the bag has none)

    def _reader(self):
        try:
            reader = Reader(self.path)
            reader.open()
        except ReaderError as error:
            raise BagError(f'{self.path}: cannot be read ({error}); '
                           f'{_reindex_hint(self.path)}') from None
        return reader

    def messages(self, topics):
        """Yield (topic, log time ns, deserialized message) of the given topics, in time order."""
        reader = self._reader()
        try:
            if self._store is None:
                self._store = typestore_from_bag(reader.connections,
                                                 get_typestore(Stores.ROS2_JAZZY))
            wanted = [c for c in reader.connections if c.topic in topics]
            for connection, stamp, data in reader.messages(connections=wanted):
                try:
                    message = self._store.deserialize_cdr(data, connection.msgtype)
                except Exception as error:  # noqa: B902 - rosbags raises several kinds
                    raise BagError(f'{self.path}: a {connection.topic} message at {stamp} ns '
                                   f'cannot be decoded ({error})') from None
                yield connection.topic, stamp, message
        except (ReaderError, zstd.ZstdError) as error:
            # ZstdError: a compressed chunk whose bytes changed no longer decompresses.
            raise BagError(f'{self.path}: cannot be read ({type(error).__name__}: {error}); '
                           f'{_reindex_hint(self.path)}') from None
        finally:
            reader.close()

    def turns(self):
        """Return the recorded Turn messages, by index (a duplicate index is kept once)."""
        by_index = {}
        for _, _, turn in self.messages({TURN_TOPIC}):
            by_index.setdefault(int(turn.index), turn)
        return [by_index[i] for i in sorted(by_index)]

    def trees(self):
        """Return the recorded InterestTree snapshots, in the order they were recorded."""
        return [tree for _, _, tree in self.messages({TREE_TOPIC})]

    def tree_states(self, problems=None):
        """
        Yield (turn index, region dicts) of the tree after every turn the bag holds a tree of.

        The first snapshot, then each update (or, in a bag of format 2, each snapshot) applied
        in turn order (curiosity_common.tree_updates.tree_states): the regions equal the
        snapshot the node would have published then. The list is the reader's own state,
        changed in place by the next step: deep-copy what you keep. An update that does not
        follow on (a message lost to a crash or left out by reindex) is named in ``problems``
        (a list) and the next snapshot resynchronises.
        """
        snapshots, updates = [], []
        for topic, _, message in self.messages({TREE_TOPIC, TREE_UPDATE_TOPIC}):
            (snapshots if topic == TREE_TOPIC else updates).append(message)
        yield from tree_states(snapshots, updates, problems)

    def final_tree(self, problems=None):
        """Return (turn index, region dicts) of the tree after the last turn, or None."""
        final = None
        for final in self.tree_states(problems):
            pass
        return final

    @property
    def arena(self):
        """
        Return the arena of the run (the bridge's /cozmo/arena), or None for a bag without one.

        A dict: source, layout_yaml, layout (its yaml.safe_load), sha256, object_in_view_share
        (NaN on the real robot), object_shares {name: share}, grid {rotation_step_deg,
        distance_step_mm, commands, refused_commands}. The first message counts.
        """
        if self._arena is False:
            self._arena = None
            for _, _, message in self.messages({ARENA_TOPIC}):
                self._arena = _arena_dict(message, self.path)
                break
        return self._arena

    def parent(self):
        """Return the bag of the run this one resumed (None for a fresh run)."""
        parent_id = self.info.get('parent_run_id') or ''
        if not parent_id:
            return None
        candidates = [self.path.parent / parent_id]
        if self.info.get('parent_path'):
            candidates.append(pathlib.Path(self.info['parent_path']))
        for candidate in candidates:
            if (candidate / 'metadata.yaml').is_file():
                return RunBag(candidate)
        raise BagError(f'{self.path}: its parent run {parent_id} is not found (looked in '
                       + ', '.join(str(c) for c in candidates) + ')')


def _arena_dict(message, where):
    try:
        layout = yaml.safe_load(message.layout_yaml) if message.layout_yaml else None
    except yaml.YAMLError as error:
        raise BagError(f'{where}: the {ARENA_TOPIC} layout is not YAML ({error})') from None
    return {
        'source': message.source, 'layout_yaml': message.layout_yaml, 'layout': layout,
        'sha256': message.sha256,
        'object_in_view_share': float(message.object_in_view_share),
        'object_shares': {name: float(share) for name, share in
                          zip(message.object_names, message.object_shares)},
        'grid': {'rotation_step_deg': float(message.grid_rotation_step_deg),
                 'distance_step_mm': float(message.grid_distance_step_mm),
                 'commands': int(message.grid_commands),
                 'refused_commands': int(message.grid_refused_commands)},
    }


def lineage(bag_dir):
    """Return [RunBag] from the first run of a chain of resumes to bag_dir's."""
    chain = [RunBag(bag_dir)]
    seen = {chain[0].path.resolve()}
    while True:
        parent = chain[0].parent()
        if parent is None:
            return chain
        if parent.path.resolve() in seen:
            raise BagError(f'{parent.path}: its parents form a loop')
        seen.add(parent.path.resolve())
        chain.insert(0, parent)
