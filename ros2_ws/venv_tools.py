# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Small helpers for bootstrap.sh: groups, lock files, the CMake path fix, ROS packages needed.

Kept in Python (not sed) because the fix needs this interpreter's own include dirs. Everything but
fix-cmake uses the standard library only: the bootstrap runs it before .venv exists.
"""

import importlib.metadata
import json
import os
import pathlib
import re
import sys
import sysconfig
import xml.etree.ElementTree as ET

# The prefix of the manylinux image that built the ROS message wheels.
BUILDER_PREFIX = '/opt/python/cp311-cp311'


def group(requirements, name):
    """Print the requirements of one '# --- group: NAME' block, one a line."""
    for line in _group_lines(requirements, name):
        print(line)


SYSTEM_LOCK_HEADER = """\
# Exact versions for the system mode (CURIOSITY_ROS=system: a ROS 2 Jazzy install, its Python
# 3.12, .venv made with --system-site-packages), written by `ros2_ws/bootstrap.sh --relock` in
# that mode. Only what pip installs into .venv: numpy is left out on purpose, since the install's
# message packages are compiled against the system's numpy (Ubuntu 24.04: 1.26.4), and the
# bootstrap pins it to the version found there. Hence opencv-python-headless 4.11 (later ones
# need numpy 2) and ml_dtypes 0.5.4."""


def lock(venv_only=False):
    """
    Print exact pins of the venv, without the distributions that live inside ROS wheels.

    With venv_only (the system mode) only what is installed in this venv itself counts: the
    system's site-packages are the ROS install's and Ubuntu's, not ours to pin.
    """
    if venv_only:
        print(SYSTEM_LOCK_HEADER)
    else:
        print('# Exact versions for every package in .venv, written by '
              '`ros2_ws/bootstrap.sh --relock`.')
        print('# Distributions that live inside the ROS wheels (their .egg-info, e.g. rclpy '
              '7.1.5) are')
        print('# left out: they are not PyPI packages. Verified together: pip check clean, '
              'Python 3.11.')
    prefix = pathlib.Path(sys.prefix).resolve()
    rows = set()
    for dist in importlib.metadata.distributions():
        path = pathlib.Path(str(getattr(dist, '_path', '')))
        if path.suffix == '.egg-info' or dist.metadata['Name'] in ('pip', 'curiosity-ros2cli'):
            continue
        if venv_only and prefix not in path.resolve().parents:
            continue
        rows.add(f"{dist.metadata['Name'].lower()}=={dist.version}")
    print('\n'.join(sorted(rows)))


def lock_from_report(report, constraints):
    """
    Print the system lock from a pip `--report` (a resolution for a Python not at hand).

    The report lacks the groups installed with --no-deps: their pins come from constraints.
    """
    print(SYSTEM_LOCK_HEADER)
    print('# Made with `venv_tools.py lock-report` from a pip resolution for CPython 3.12 on')
    print('# manylinux x86_64 (`pip install --dry-run --report`, see docs/workspace.md).')
    rows = {f"{item['metadata']['name'].lower()}=={item['metadata']['version']}"
            for item in json.loads(pathlib.Path(report).read_text())['install']
            if item['metadata']['name'].lower() != 'numpy'}
    requirements = pathlib.Path(constraints).with_name('requirements.txt')
    nodeps = {line.lower() for name in ('nodeps', 'models_nodeps')
              for line in _group_lines(requirements, name)}
    rows.update(line for line in pathlib.Path(constraints).read_text().splitlines()
                if line.split('==')[0] in nodeps)
    print('\n'.join(sorted(rows)))


def _group_lines(requirements, name):
    current, lines = None, []
    for line in pathlib.Path(requirements).read_text().splitlines():
        m = re.match(r'#\s*---\s*group:\s*(\w+)', line)
        if m:
            current = m.group(1)
            continue
        line = line.split('#', 1)[0].strip()
        if line and current == name:
            lines.append(line)
    return lines


# A ROS package name (REP 144); rosdep system keys have dashes (python3-numpy, *-pip).
ROS_PACKAGE = re.compile(r'[a-z][a-z0-9_]*')
DEPEND_TAGS = ('depend', 'build_depend', 'buildtool_depend', 'build_export_depend',
               'exec_depend', 'test_depend')


def ros_dependencies(src):
    """Return the ROS packages that the packages under src depend on and do not provide."""
    ours, needed = set(), set()
    for xml in sorted(pathlib.Path(src).glob('*/package.xml')):
        root = ET.parse(xml).getroot()
        ours.add(root.findtext('name').strip())
        for tag in DEPEND_TAGS:
            needed.update(e.text.strip() for e in root.iter(tag) if e.text)
    return sorted(n for n in needed - ours if ROS_PACKAGE.fullmatch(n))


def missing_ros_packages(src, skip_root):
    """
    Print the ROS packages of src's package.xml files that no sourced prefix holds.

    A prefix holds a package when its ament index lists it. Prefixes under skip_root (this
    repository: .venv, ros2_ws/install) do not count: the system install must hold them.
    """
    skip = pathlib.Path(skip_root).resolve()
    prefixes = []
    for entry in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if entry and pathlib.Path(entry).is_dir():
            path = pathlib.Path(entry).resolve()
            if path != skip and skip not in path.parents:
                prefixes.append(path)
    index = 'share/ament_index/resource_index/packages'
    for name in ros_dependencies(src):
        if not any((prefix / index / name).exists() for prefix in prefixes):
            print(name)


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
        lock(venv_only='--venv-only' in sys.argv[2:])
    elif cmd == 'lock-report':
        lock_from_report(sys.argv[2], sys.argv[3])
    elif cmd == 'fix-cmake':
        fix_cmake(sys.argv[2])
    elif cmd == 'missing-ros-packages':
        missing_ros_packages(sys.argv[2], sys.argv[3])
    else:
        sys.exit('usage: venv_tools.py group FILE NAME | lock [--venv-only] | '
                 'lock-report REPORT CONSTRAINTS | fix-cmake VENV | '
                 'missing-ros-packages SRC SKIP_ROOT')
