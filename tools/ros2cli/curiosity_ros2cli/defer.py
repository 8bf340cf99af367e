# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Defer to a real ROS 2 `ros2` where one is installed, so this shim never shadows it."""

import os
import shutil
import sys

MARKER = b'curiosity_ros2cli'


def _is_shim(path):
    """Whether an executable is this package's console script (of any venv)."""
    try:
        with open(path, 'rb') as handle:
            head = handle.read(4096)
    except OSError:
        return True
    if MARKER in head:
        return True
    here = os.path.realpath(sys.argv[0]) if sys.argv and sys.argv[0] else None
    return os.path.realpath(path) == here


def _inside_prefix(path):
    prefix = os.path.realpath(sys.prefix) + os.sep
    return os.path.realpath(path).startswith(prefix) or os.path.abspath(path).startswith(
        os.path.abspath(sys.prefix) + os.sep)


def _executable(path):
    return os.path.isfile(path) and os.access(path, os.X_OK)


def find_real_ros2(environ=None):
    """
    Return the path of a real `ros2` to run instead of this one, or None.

    CURIOSITY_REAL_ROS2 names one explicitly; otherwise the first `ros2` on PATH outside
    this venv that is not this shim. CURIOSITY_ROS2_NO_DEFER=1 turns deference off.
    """
    environ = os.environ if environ is None else environ
    if environ.get('CURIOSITY_ROS2_NO_DEFER', '') not in ('', '0'):
        return None
    explicit = environ.get('CURIOSITY_REAL_ROS2', '')
    if explicit:
        path = explicit if os.sep in explicit else shutil.which(explicit, path=environ.get(
            'PATH', os.defpath))
        if path and _executable(path) and not _is_shim(path):
            return path
        return None
    for folder in environ.get('PATH', os.defpath).split(os.pathsep):
        path = os.path.join(folder or '.', 'ros2')
        if _executable(path) and not _inside_prefix(path) and not _is_shim(path):
            return path
    return None


def defer_if_real(argv):
    """Exec a real `ros2` with the same arguments when there is one; return otherwise."""
    path = find_real_ros2()
    if path is None:
        return
    try:
        os.execv(path, [path] + list(argv))
    except OSError as exc:
        print(f"ros2: could not run the real ros2 '{path}': {exc}; using the venv's one",
              file=sys.stderr)
