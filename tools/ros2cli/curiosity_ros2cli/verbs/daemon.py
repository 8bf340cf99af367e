# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 daemon start|stop|status`: this ros2 has no daemon, so each says so and exits 0.

Every graph query of this ros2 starts its own hidden node and waits for discovery, so there is
nothing to start or stop; the verbs exist so that a reflex `ros2 daemon stop` (after changing
ROS_DOMAIN_ID, say) works in scripts written for a real ROS 2.
"""

from curiosity_ros2cli.command import add_verbs

NOT_RUNNING = 'The daemon is not running'
NO_DAEMON = ('This ros2 has no daemon (each command discovers the graph itself), so none '
             'was started')


def add_command(commands):
    """Add `ros2 daemon` and its verbs."""
    verbs = add_verbs(commands, 'daemon', 'Various daemon related sub-commands')
    parser = verbs.add_parser('start', help="Start the daemon if it isn't running (this ros2 "
                              'has none: it says so)')
    parser.add_argument('-d', '--debug', action='store_true', help='Print debug messages '
                        '(accepted for compatibility)')
    parser.set_defaults(func=lambda args: _say(NO_DAEMON))
    parser = verbs.add_parser('stop', help='Stop the daemon if it is running')
    parser.set_defaults(func=lambda args: _say(NOT_RUNNING))
    parser = verbs.add_parser('status', help='Output the status of the daemon')
    parser.set_defaults(func=lambda args: _say(NOT_RUNNING))


def _say(text):
    print(text)
    return 0
