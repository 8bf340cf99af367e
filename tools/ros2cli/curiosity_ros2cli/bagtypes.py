# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A rosbags typestore that also knows the workspace's own messages (from share/*.msg)."""

import os

from ament_index_python.packages import get_package_share_directory
from ament_index_python.packages import PackageNotFoundError
from rosbags.typesys import get_types_from_msg
from rosbags.typesys import get_typestore
from rosbags.typesys import Stores
from rosbags.typesys.base import Nodetype


def new_typestore():
    """Return the ROS 2 Jazzy typestore of rosbags (custom types get added on demand)."""
    return get_typestore(Stores.ROS2_JAZZY)


def _referenced(desc):
    """Type names a rosbags field description refers to (nested in arrays/sequences too)."""
    kind, payload = desc
    if kind == Nodetype.NAME:
        yield payload
    elif kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
        yield from _referenced(payload[0])


def ensure_type(store, type_name, _seen=None):
    """
    Register a 'pkg/msg/Name' type and its dependencies from their .msg files.

    Raises LookupError when a definition cannot be found.
    """
    if type_name in store.fielddefs:
        return
    seen = set() if _seen is None else _seen
    if type_name in seen:
        return
    seen.add(type_name)
    parts = type_name.split('/')
    if len(parts) != 3 or parts[1] != 'msg':
        raise LookupError(f"cannot record type '{type_name}' (only messages)")
    pkg, _, name = parts
    try:
        path = os.path.join(get_package_share_directory(pkg), 'msg', f'{name}.msg')
        with open(path, encoding='utf-8') as handle:
            text = handle.read()
    except (PackageNotFoundError, ValueError, OSError):
        raise LookupError(f"no definition of '{type_name}' found (is the workspace "
                          'sourced?)') from None
    types = get_types_from_msg(text, type_name)
    for _, fields in types.values():
        for _, desc in fields:
            for dep in _referenced(desc):
                ensure_type(store, dep, seen)
    store.register(types)
