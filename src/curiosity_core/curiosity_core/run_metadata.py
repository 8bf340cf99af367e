# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What a run's bag says about the run: its id and, in metadata.yaml's custom_data, its origin.

custom_data holds strings only (rosbag2's rule); the keys (plain names, as the run report
reads them):

    bag_format     'curiosity-cozmo-run/1' -- marks a bag of this project
    run_id         e.g. 20261214T041500Z_experiment2_s0
    started        UTC time the recording began, ISO 8601
    preset, seed   of the curiosity node
    turns_requested  its 'turns' parameter (for a resumed run: the extra turns)
    parameters     JSON of every parameter of the curiosity node
    recorder       JSON of the recorder's parameters
    versions       JSON {distribution: version} of the packages a run depends on
    git_revision   `git rev-parse HEAD` of the source tree (+ '-dirty' with local changes)
    parent_run_id  the run a resumed run continues ('' for a fresh run)
    parent_path    where the parent bag was found when the run started
"""

import datetime
import importlib.metadata
import json
import pathlib
import re
import subprocess

FORMAT = 'curiosity-cozmo-run/1'
FORMAT_KEY = 'bag_format'
KEYS = ('run_id', 'started', 'preset', 'seed', 'turns_requested', 'parameters', 'recorder',
        'versions', 'git_revision', 'parent_run_id', 'parent_path')
JSON_KEYS = ('parameters', 'recorder', 'versions')
DISTRIBUTIONS = ('rclpy', 'rosbags', 'mcap', 'numpy', 'scipy', 'scikit-learn', 'torch',
                 'opencv-python-headless')
WORKSPACE_PACKAGES = ('curiosity_core', 'curiosity_msgs', 'cozmo_bridge', 'perception',
                      'grounding')
_SAFE = re.compile(r'[^A-Za-z0-9_.-]+')


def utc_now():
    """Return the current UTC time (timezone-aware)."""
    return datetime.datetime.now(datetime.timezone.utc)


def make_run_id(preset, seed, when=None):
    """Return '<UTC time>_<preset>_s<seed>', e.g. 20261214T041500Z_experiment2_s0."""
    when = when or utc_now()
    stamp = when.astimezone(datetime.timezone.utc).strftime('%Y%m%dT%H%M%SZ')
    return f'{stamp}_{_SAFE.sub("-", str(preset))}_s{int(seed)}'


def check_run_id(run_id):
    """Return run_id if it can name a bag folder; raise ValueError naming the problem."""
    if not run_id or run_id in ('.', '..') or _SAFE.search(run_id):
        raise ValueError(f"run id '{run_id}' may hold only letters, digits, '_', '.' and '-'")
    return run_id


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


def decode_run_info(custom_data, where='metadata.yaml'):
    """
    Return the run-info dict of a bag's custom_data.

    Raises ValueError naming `where` when it is not a bag of this project.
    """
    custom_data = custom_data or {}
    marker = custom_data.get(FORMAT_KEY)
    if marker != FORMAT:
        found = f"its {FORMAT_KEY} is '{marker}'" if marker else f'no {FORMAT_KEY} entry'
        raise ValueError(f'{where}: not a Curious Cozmo run bag ({found} in custom_data; '
                         f"expected {FORMAT_KEY} '{FORMAT}')")
    info = {}
    for key in KEYS:
        value = custom_data.get(key, '')
        if key in JSON_KEYS:
            try:
                value = json.loads(value) if value else {}
            except json.JSONDecodeError as error:
                raise ValueError(f'{where}: custom_data {key} is not JSON ({error})') from None
        info[key] = value
    return info
