# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Entry point of `ros2`: run, pkg, topic, node, service, action, param, interface, bag."""

import argparse
import os
import re
import signal
import sys

from curiosity_ros2cli.defer import defer_if_real

DESCRIPTION = ('ros2 is an extensible command-line tool for ROS 2.\n'
               "(The curious-cozmo venv's own ros2: a real ROS 2 ros2 on PATH takes over.)")


def _commands():
    from curiosity_ros2cli.verbs import (action, bag, interface, node, param, pkg, run, service,
                                         topic)
    return (action, bag, interface, node, param, pkg, run, service, topic)


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose error for an unknown command or verb reads plainly."""

    def error(self, message):
        """Print usage and the error, exit 2 (argparse's convention, like the real ros2)."""
        match = re.match(r'argument Call `[^`]*` for more detailed usage\.: invalid choice: '
                         r'(.*)', message)
        if match:
            message = f'unknown command {match.group(1)}'
        super().error(message)


def build_parser():
    """Build the argparse parser of `ros2` with every command and verb."""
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
    for module in _commands():
        module.add_command(commands)
    return parser


def add_verbs(commands, name, help_text):
    """Add a command parser whose verbs are subcommands; without a verb it prints its help."""
    parser = commands.add_parser(name, help=help_text, description=help_text,
                                 allow_abbrev=False)
    parser.set_defaults(func=lambda args: (parser.print_help(), 0)[1])
    verbs = parser.add_subparsers(
        title='Commands', dest='_verb',
        metavar=f'Call `ros2 {name} <command> -h` for more detailed usage.')
    return verbs


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def main(argv=None):
    """Run the ros2 command line; return its exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    defer_if_real(argv)
    parser = build_parser()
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
