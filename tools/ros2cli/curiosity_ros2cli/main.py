# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Entry point of `ros2`: run, pkg, topic, node, service, action, param, interface, bag."""

import argparse
import os
import re
import signal
import sys

from curiosity_ros2cli.command import COMMAND_GROUP
from curiosity_ros2cli.command import load_commands
from curiosity_ros2cli.defer import defer_if_real

DESCRIPTION = ('ros2 is an extensible command-line tool for ROS 2.\n'
               "(The curious-cozmo venv's own ros2: a real ROS 2 ros2 on PATH takes over.)")


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose error for an unknown command or verb reads plainly."""

    def error(self, message):
        """Print usage and the error, exit 2 (argparse's convention, like the real ros2)."""
        match = re.match(r'argument Call `[^`]*` for more detailed usage\.: invalid choice: '
                         r'(.*)', message)
        if match:
            message = f'unknown command {match.group(1)}'
        super().error(message)


def build_parser(found=None):
    """
    Build the argparse parser of `ros2` with every command and verb.

    found: [(name, add_command)] as load_commands returns it (the entry points of the group
    curiosity_ros2cli.command, declared in the package's pyproject.toml); loaded when None.
    """
    parser = Parser(
        prog='ros2', description=DESCRIPTION, allow_abbrev=False,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument(
        '--use-python-default-buffering', action='store_true',
        help='Do not force line buffering in stdout and instead use the python default '
             'buffering, which might be affected by PYTHONUNBUFFERED/-u and depends on '
             'whether stdout is interactive or not')
    commands = parser.add_subparsers(
        title='Commands', dest='_command', metavar='Call `ros2 <command> -h` for more '
        'detailed usage.')
    for _, add_command in load_commands() if found is None else found:
        add_command(commands)
    return parser


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def main(argv=None):
    """Run the ros2 command line; return its exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    defer_if_real(argv)
    found = load_commands()
    if not found:
        print(f"ros2: no command found in the entry point group '{COMMAND_GROUP}'; is the "
              'curiosity-ros2cli package installed (pip install -e tools/ros2cli)?',
              file=sys.stderr)
        return 1
    parser = build_parser(found)
    args = parser.parse_args(argv)
    if not args.use_python_default_buffering:
        sys.stdout.reconfigure(line_buffering=True)
    func = getattr(args, 'func', None)
    if func is None:
        parser.print_help()
        return 0
    if args._command != 'run':
        # Like rclpy's own handlers: Ctrl-C / SIGTERM end a command even where a shell had
        # SIGINT ignored (background jobs of a script). `ros2 run` execs with them untouched.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGTERM, _interrupt)
    try:
        rc = func(args)
    except KeyboardInterrupt:
        rc = signal.SIGINT
    except BrokenPipeError:
        # The reader went away (`ros2 topic echo /x | head`): leave quietly.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        rc = 0
    if isinstance(rc, str):
        print(rc, file=sys.stderr)
        rc = 1
    return rc or 0


if __name__ == '__main__':
    sys.exit(main())
