# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What a run's bag says about the run: its id and, in metadata.yaml's custom_data, its origin.

custom_data holds strings only (rosbag2's rule); the keys (plain names, as the run report
reads them):

    bag_format     'curiosity-cozmo-run/<version>' -- marks a bag of this project and says which
                   version of this layout it follows (FORMAT_VERSION; see below)
    run_id         e.g. 20261214T041500Z_experiment2_s0 (curiosity_common.run_id)
    started        UTC time the recording began, ISO 8601
    preset, seed   of the curiosity node
    turns_requested  its 'turns' parameter (for a resumed run: the extra turns)
    parameters     JSON of every parameter of the curiosity node
    recorder       JSON of the recorder's parameters
    versions       JSON {distribution: version} of the packages a run depends on
    git_revision   `git rev-parse HEAD` of the source tree (+ '-dirty' with local changes)
    parent_run_id  the run a resumed run continues ('' for a fresh run)
    parent_path    where the parent bag was found when the run started
    messages_version  curiosity_msgs' RunInfo.MESSAGES_VERSION of the recording node
    arena_source   the bridge's layout file (its /cozmo/arena message; '' when none came)
    arena_sha256   SHA-256 of the layout file's content
    arena_object_in_view_share  the arena's chance level, repr of a float ('nan' on the robot)

The arena keys are optional in format 2 (a bag recorded before them, or without a bridge, reads
them as ''): they add to the format, they change nothing a reader relied on.

Versions: 1 had no messages_version and no /curiosity/run_info topic (the recorder asked the
curiosity node's parameter service for the run's description); 2 adds both; 3 records the
interest tree as full snapshots now and then plus an InterestTreeUpdate after every turn
(/curiosity/interest_tree_update) instead of a snapshot after every turn. A reader takes
every version up to FORMAT_VERSION (an older one is read as if upgraded: decode_run_info fills
what it lacks) and refuses a newer one with a message; `ros2 run curiosity_bag upgrade BAG`
rewrites an older bag's metadata.yaml to the current version.
"""

import importlib.metadata
import json
import pathlib
import re
import subprocess

FORMAT_NAME = 'curiosity-cozmo-run'
FORMAT_VERSION = 3
FORMAT = f'{FORMAT_NAME}/{FORMAT_VERSION}'
FORMAT_KEY = 'bag_format'
KEYS = ('run_id', 'started', 'preset', 'seed', 'turns_requested', 'parameters', 'recorder',
        'versions', 'git_revision', 'parent_run_id', 'parent_path', 'messages_version',
        'arena_source', 'arena_sha256', 'arena_object_in_view_share')
ARENA_KEYS = ('arena_source', 'arena_sha256', 'arena_object_in_view_share')
# What a key missing from an older version reads as.
OLDER_DEFAULTS = {1: {'messages_version': '1'}}
JSON_KEYS = ('parameters', 'recorder', 'versions')
DISTRIBUTIONS = ('rclpy', 'rosbags', 'mcap', 'numpy', 'scipy', 'scikit-learn', 'onnxruntime',
                 'torch',
                 'opencv-python-headless')
WORKSPACE_PACKAGES = ('curiosity_msgs', 'curiosity_common', 'curiosity_core', 'curiosity',
                      'curiosity_bag', 'curiosity_report', 'curiosity_bringup', 'cozmo_bridge',
                      'perception', 'grounding')


def package_versions():
    """Return {name: version} of the run's Python distributions and workspace packages."""
    versions = {}
    for name in DISTRIBUTIONS:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            pass
    try:
        from ament_index_python.packages import get_package_share_directory
    except ImportError:                        # pragma: no cover - the workspace has it
        return versions
    for name in WORKSPACE_PACKAGES:
        try:
            xml = pathlib.Path(get_package_share_directory(name), 'package.xml').read_text()
        except Exception:  # noqa: B902 - a package that is not installed is just left out
            continue
        found = re.search(r'<version>\s*([^<\s]+)\s*</version>', xml)
        if found:
            versions[name] = found.group(1)
    return versions


def git_revision(where=None):
    """Return the source tree's commit ('-dirty' with local changes), or 'unknown'."""
    where = str(where or pathlib.Path(__file__).resolve().parent)
    try:
        head = subprocess.run(['git', '-C', where, 'rev-parse', 'HEAD'], capture_output=True,
                              text=True, timeout=5)
        if head.returncode != 0:
            return 'unknown'
        dirty = subprocess.run(['git', '-C', where, 'status', '--porcelain',
                                '--untracked-files=no'], capture_output=True, text=True,
                               timeout=5)
        return head.stdout.strip() + ('-dirty' if dirty.stdout.strip() else '')
    except (OSError, subprocess.SubprocessError):
        return 'unknown'


def encode_run_info(info):
    """Return custom_data (string values, prefixed keys) for a run-info dict."""
    out = {FORMAT_KEY: FORMAT}
    for key in KEYS:
        value = info.get(key, '')
        if key in JSON_KEYS:
            value = json.dumps(value if value != '' else {}, sort_keys=True)
        out[key] = str(value)
    return out


def format_version(custom_data, where='metadata.yaml'):
    """
    Return the layout version of a bag's custom_data (1 .. FORMAT_VERSION).

    Raises ValueError naming `where` when it is not a bag of this project, or one of a newer
    version than this reader knows.
    """
    marker = str((custom_data or {}).get(FORMAT_KEY) or '')
    name, _, number = marker.partition('/')
    if name != FORMAT_NAME or not number.isdigit() or int(number) < 1:
        found = f"its {FORMAT_KEY} is '{marker}'" if marker else f'no {FORMAT_KEY} entry'
        raise ValueError(f'{where}: not a Curious Cozmo run bag ({found} in custom_data; '
                         f"expected {FORMAT_KEY} '{FORMAT}')")
    if int(number) > FORMAT_VERSION:
        raise ValueError(f'{where}: recorded in bag format {number}, newer than this '
                         f'installation reads (formats 1 to {FORMAT_VERSION}): update Curious '
                         'Cozmo to read it')
    return int(number)


def decode_run_info(custom_data, where='metadata.yaml'):
    """
    Return the run-info dict of a bag's custom_data, of any version up to FORMAT_VERSION.

    Keys an older version lacks read as OLDER_DEFAULTS gives; info['bag_format_version'] is the
    version the bag was written in. Raises ValueError as format_version does.
    """
    custom_data = custom_data or {}
    version = format_version(custom_data, where)
    defaults = OLDER_DEFAULTS.get(version, {})
    info = {'bag_format_version': version}
    for key in KEYS:
        value = custom_data.get(key, defaults.get(key, ''))
        if key in JSON_KEYS:
            try:
                value = json.loads(value) if value else {}
            except json.JSONDecodeError as error:
                raise ValueError(f'{where}: custom_data {key} is not JSON ({error})') from None
        info[key] = value
    return info


def arena_custom_data(arena):
    """Return the custom_data entries (strings) of an Arena message (rclpy or rosbags)."""
    return {'arena_source': str(arena.source), 'arena_sha256': str(arena.sha256),
            'arena_object_in_view_share': repr(float(arena.object_in_view_share))}
