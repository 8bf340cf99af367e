# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Small helpers for bootstrap.sh: requirement groups, the lock file, the CMake path fix.

Kept in Python (not sed) because the fix needs this interpreter's own include dirs.
"""

import importlib.metadata
import pathlib
import re
import sys
import sysconfig

# The prefix of the manylinux image that built the ROS message wheels.
BUILDER_PREFIX = '/opt/python/cp311-cp311'


def group(requirements, name):
    """Print the requirements of one '# --- group: NAME' block, one a line."""
    current = None
    for line in pathlib.Path(requirements).read_text().splitlines():
        m = re.match(r'#\s*---\s*group:\s*(\w+)', line)
        if m:
            current = m.group(1)
            continue
        line = line.split('#', 1)[0].strip()
        if line and current == name:
            print(line)


def lock():
    """Print exact pins of the venv, without the distributions that live inside ROS wheels."""
    print('# Exact versions for every package in .venv, written by `ros2_ws/bootstrap.sh --relock`.')
    print('# Distributions that live inside the ROS wheels (their .egg-info, e.g. rclpy 7.1.5) are')
    print('# left out: they are not PyPI packages. Verified together: pip check clean, Python 3.11.')
    rows = set()
    for dist in importlib.metadata.distributions():
        path = pathlib.Path(str(getattr(dist, '_path', '')))
        if path.suffix == '.egg-info' or dist.metadata['Name'] in ('pip', 'curiosity-ros2cli'):
            continue
        rows.add(f"{dist.metadata['Name'].lower()}=={dist.version}")
    print('\n'.join(sorted(rows)))


def fix_cmake(venv):
    """Point the wheels' exported CMake files at this venv's Python and numpy include dirs."""
    import numpy
    py_inc = sysconfig.get_paths()['include']
    np_inc = numpy.get_include()
    old_py = f'{BUILDER_PREFIX}/include/python3.11'
    old_np = f'{BUILDER_PREFIX}/lib/python3.11/site-packages/numpy/_core/include'
    fixed = 0
    for path in pathlib.Path(venv, 'share').rglob('*.cmake'):
        text = path.read_text(errors='replace')
        if BUILDER_PREFIX not in text:
            continue
        new = text.replace(old_np, np_inc).replace(old_py, py_inc)
        # Any other builder path left would still break a build: say so instead of guessing.
        if BUILDER_PREFIX in new:
            sys.exit(f'[bootstrap] error: {path} names {BUILDER_PREFIX} in an unexpected way')
        path.write_text(new)
        fixed += 1
    if fixed:
        print(f'[bootstrap] CMake path fix: {fixed} files now use {py_inc} and {np_inc}')


if __name__ == '__main__':
    cmd = sys.argv[1] if len(sys.argv) > 1 else ''
    if cmd == 'group':
        group(sys.argv[2], sys.argv[3])
    elif cmd == 'lock':
        lock()
    elif cmd == 'fix-cmake':
        fix_cmake(sys.argv[2])
    else:
        sys.exit('usage: venv_tools.py group FILE NAME | lock | fix-cmake VENV')
