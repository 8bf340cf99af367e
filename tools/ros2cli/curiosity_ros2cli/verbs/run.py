# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 run [--prefix PREFIX] PKG EXE [args...]`: exec an executable of a package."""

import argparse
import os
import shlex

from curiosity_ros2cli.verbs.pkg import executable_paths


def add_command(commands):
    """Add `ros2 run`."""
    parser = commands.add_parser(
        'run', help='Run a package specific executable',
        description='Run a package specific executable', allow_abbrev=False)
    parser.add_argument('--prefix', metavar='PREFIX',
                        help='Prefix command, which should go before the executable. Command '
                             'must be wrapped in quotes if it contains spaces '
                             "(e.g. --prefix 'gdb -ex run --args').")
    parser.add_argument('package_name', help='Name of the ROS package')
    parser.add_argument('executable_name', help='Name of the executable')
    parser.add_argument('argv', nargs=argparse.REMAINDER,
                        help='Pass arbitrary arguments to the executable')
    parser.set_defaults(func=_run)


def _run(args):
    paths = executable_paths(args.package_name)
    if paths is None:
        return f"Package '{args.package_name}' not found"
    matches = [p for p in paths if os.path.basename(p) == args.executable_name]
    if not matches:
        return 'No executable found'
    if len(matches) > 1:
        return 'Multiple executables found:\n' + '\n'.join(f'- {p}' for p in matches)
    cmd = [matches[0]] + list(args.argv)
    if args.prefix is not None:
        cmd = shlex.split(args.prefix) + cmd
    try:
        os.execvp(cmd[0], cmd)
    except OSError as exc:
        return f"Failed to run '{cmd[0]}': {exc.strerror}"
