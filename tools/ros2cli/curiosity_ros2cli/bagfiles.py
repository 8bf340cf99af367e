# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Opening a rosbag2 bag and reading its metadata.yaml, for the `ros2 bag` verbs."""

import os

import yaml

METADATA_FILE = 'metadata.yaml'
INFORMATION_KEY = 'rosbag2_bagfile_information'


def open_bag(path):
    """Open a bag with rosbags' Reader; an error string when missing, corrupt, unsupported."""
    from rosbags.rosbag2 import Reader
    if not os.path.exists(path):
        return f"ros2 bag: no bag at '{path}'"
    try:
        reader = Reader(path)
        reader.open()
    except Exception as exc:  # noqa: B902 (rosbags raises many kinds on corrupt input)
        detail = ' '.join(str(exc).split()) or type(exc).__name__
        if len(detail) > 160:
            detail = detail[:157] + '...'
        return f"ros2 bag: cannot read the bag '{path}': {detail}"
    return reader


def read_information(folder):
    """
    Return the rosbag2_bagfile_information mapping of folder/metadata.yaml.

    None when the folder has no metadata.yaml; ValueError, saying why, when the file cannot
    be read or is not rosbag2 metadata.
    """
    path = os.path.join(folder, METADATA_FILE)
    if not os.path.isfile(path):
        return None
    try:
        with open(path, encoding='utf-8') as handle:
            document = yaml.safe_load(handle)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        reason = ' '.join(str(exc).split())
        raise ValueError(f'{path}: cannot be read ({type(exc).__name__}: {reason})') from None
    information = document.get(INFORMATION_KEY) if isinstance(document, dict) else None
    if not isinstance(information, dict):
        raise ValueError(f'{path}: has no {INFORMATION_KEY} mapping')
    return information
