# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What the command modules share, and how `ros2` finds them.

A command module (curiosity_ros2cli.verbs.*) exposes `add_command(commands)` and is declared in
the entry point group COMMAND_GROUP of pyproject.toml. Command modules import from here and from
the helper modules below them, never from curiosity_ros2cli.main: registration goes one way.
"""

from importlib import metadata
import sys

COMMAND_GROUP = 'curiosity_ros2cli.command'


def add_verbs(commands, name, help_text):
    """Add a command parser whose verbs are subcommands; without a verb it prints its help."""
    parser = commands.add_parser(name, help=help_text, description=help_text,
                                 allow_abbrev=False)
    parser.set_defaults(func=lambda args: (parser.print_help(), 0)[1])
    return parser.add_subparsers(
        title='Commands', dest='_verb',
        metavar=f'Call `ros2 {name} <command> -h` for more detailed usage.')


def command_entry_points():
    """Return the entry points of COMMAND_GROUP, one per command name, sorted by name."""
    found = {}
    for entry in metadata.entry_points(group=COMMAND_GROUP):
        found.setdefault(entry.name, entry)
    return [found[name] for name in sorted(found)]


def load_commands():
    """
    Return [(name, add_command)] of every declared command that loads.

    A command whose module fails to import is left out with a warning on stderr, so that one
    broken dependency does not take the other commands with it.
    """
    loaded = []
    for entry in command_entry_points():
        try:
            loaded.append((entry.name, entry.load()))
        except Exception as exc:  # noqa: B902 (any import error of a command module)
            print(f"ros2: command '{entry.name}' ({entry.value}) failed to load: "
                  f'{type(exc).__name__}: {exc}', file=sys.stderr)
    return loaded
