# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 action list|type|info|send_goal`: the graph's actions, and one goal from the shell.

    ros2 action send_goal -f /cozmo/execute_motion curiosity_msgs/action/ExecuteMotion \
        "{command: {rotation_deg: 30.0, distance_mm: 40.0}, return_to_centre: true}"

Output as Jazzy's ros2action prints it. Ctrl-C while a goal runs sends a cancel request for it,
prints the outcome and exits 130. The CLI node is spun here, in the calling thread only
(rclpy's ActionClient races when another thread spins it, rclpy issue #1123).
"""

import signal
import time

from action_msgs.msg import GoalStatus
from action_msgs.srv import CancelGoal
from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
from curiosity_ros2cli.command import add_verbs
from curiosity_ros2cli.verbs.node import full_name
import rclpy
from rclpy.action import ActionClient
from rclpy.action import get_action_names_and_types
from rclpy.action.graph import get_action_client_names_and_types_by_node
from rclpy.action.graph import get_action_server_names_and_types_by_node
from rclpy.node import NodeNameNonExistentError

INTERRUPTED_RC = 128 + signal.SIGINT
STATUS_NAMES = {getattr(GoalStatus, f'STATUS_{name}'): name for name in (
    'UNKNOWN', 'ACCEPTED', 'EXECUTING', 'CANCELING', 'SUCCEEDED', 'CANCELED', 'ABORTED')}


def add_command(commands):
    """Add `ros2 action` and its verbs."""
    verbs = add_verbs(commands, 'action', 'Various action related sub-commands')

    parser = verbs.add_parser('list', help='Output a list of action names')
    parser.add_argument('-t', '--show-types', action='store_true',
                        help='Additionally show the action type')
    parser.add_argument('-c', '--count-actions', action='store_true',
                        help='Only display the number of actions discovered')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_list)

    parser = verbs.add_parser('type', help="Print a action's type")
    parser.add_argument('action_name', help='Name of the ROS action to get type (e.g. '
                        "'/fibonacci')")
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_type)

    parser = verbs.add_parser('info', help='Print information about an action')
    parser.add_argument('action_name', help='Name of the ROS action to get info (e.g. '
                        "'/fibonacci')")
    parser.add_argument('-t', '--show-types', action='store_true',
                        help='Additionally show the action type')
    parser.add_argument('-c', '--count', action='store_true',
                        help='Only display the number of action clients and action servers')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_info)

    parser = verbs.add_parser('send_goal', help='Send an action goal')
    parser.add_argument('action_name', help="Name of the ROS action (e.g. '/fibonacci')")
    parser.add_argument('action_type', help='Type of the ROS action (e.g. '
                        "'example_interfaces/action/Fibonacci')")
    parser.add_argument('goal', help="Goal request values in YAML format (e.g. '{order: 10}')")
    parser.add_argument('-f', '--feedback', action='store_true',
                        help='Echo feedback messages for the goal')
    parser.add_argument('--timeout', type=float, default=30.0,
                        help='Seconds to wait for the action server, and for its answer to '
                             'the goal and to a cancel request (default: 30; the real ros2 '
                             'waits for ever). The result itself is awaited for as long as '
                             'the goal runs')
    parser.add_argument('--full-arrays', action='store_true',
                        help='Print feedback and result as the real ros2 does: every element '
                             'of every array, constants as bare numbers (by default arrays of '
                             'more than 64 elements show their type and length, and a field '
                             "with constants of its name, e.g. phase, shows the constant's "
                             'name)')
    parser.set_defaults(func=_send_goal)


# --- graph queries ---------------------------------------------------------------------------

def _actions(node):
    return sorted((name, list(types)) for name, types in get_action_names_and_types(node))


def _list(args):
    with graph.cli_node() as node:
        graph.wait_for_entries(node, args.spin_time, _actions)
        actions = _actions(node)
    graph.print_names_and_types(actions, args.show_types, args.count_actions)
    return 0


def _type(args):
    with graph.cli_node() as node:
        name = graph.expand(node, args.action_name)
        graph.wait_for_entries(node, args.spin_time, _actions,
                               ready=lambda: graph.types_of(_actions(node), name))
        types = graph.types_of(_actions(node), name)
    if types is None:
        return f'Unknown action: {name}'
    for action_type in types:
        print(action_type)
    return 0


def _clients_and_servers(node, name):
    """Return the (node, types) lists of the action's clients and of its servers, sorted."""
    clients, servers = [], []
    for node_name, namespace in sorted(node.get_node_names_and_namespaces()):
        for found, query in ((clients, get_action_client_names_and_types_by_node),
                             (servers, get_action_server_names_and_types_by_node)):
            try:
                entries = query(node, node_name, namespace)
            except NodeNameNonExistentError:    # it left the graph since it was listed
                continue
            for action, types in entries:
                if action == name:
                    found.append((full_name(node_name, namespace), list(types)))
    return clients, servers


def _info(args):
    with graph.cli_node() as node:
        name = graph.expand(node, args.action_name)
        graph.wait_for_entries(node, args.spin_time, _actions,
                               ready=lambda: any(_clients_and_servers(node, name)))
        clients, servers = _clients_and_servers(node, name)
    print(f'Action: {name}')
    for title, entries in (('Action clients', clients), ('Action servers', servers)):
        print(f'{title}: {len(entries)}')
        if args.count:
            continue
        for node_name, types in entries:
            print(f"    {node_name} [{', '.join(types)}]" if args.show_types
                  else f'    {node_name}')
    return 0


# --- send_goal -------------------------------------------------------------------------------

def _spin_until(node, future, interrupted=(), timeout=None):
    """Spin the node here until the future is done; False on a signal or after the timeout."""
    end = None if timeout is None else time.monotonic() + timeout
    while not future.done():
        if interrupted or (end is not None and time.monotonic() >= end):
            return False
        rclpy.spin_once(node, timeout_sec=0.05)
    return True


def _show(msg, full):
    # Ours: long arrays and constants readable unless --full-arrays (upstream prints as is).
    if full:
        return msgutil.message_to_yaml(msg)
    return msgutil.to_yaml(msgutil.readable_dict(msg))


def _print_feedback(feedback, full=False):
    print(f'Feedback:\n    {_show(feedback.feedback, full)}')


def _failure(future, what):
    exc = future.exception()
    return f'Exception while {what}: {exc!r}' if exc is not None else None


def _cancel(node, goal_handle, timeout):
    """Ask the server to cancel the goal and print the outcome; return the exit code."""
    print('Canceling goal...')
    future = goal_handle.cancel_goal_async()
    if not _spin_until(node, future, timeout=timeout):
        print(f'No answer to the cancel request within {timeout:g} s')
        return INTERRUPTED_RC
    problem = _failure(future, 'canceling goal')
    if problem:
        print(problem)
        return INTERRUPTED_RC
    response = future.result()
    canceling = [info.goal_id for info in response.goals_canceling]
    if response.return_code == CancelGoal.Response.ERROR_NONE and \
            goal_handle.goal_id in canceling:
        print('Goal canceled.')
    elif response.return_code == CancelGoal.Response.ERROR_GOAL_TERMINATED:
        print('Goal had already finished.')
    elif response.return_code == CancelGoal.Response.ERROR_REJECTED:
        print('The action server rejected the cancel request.')
    elif response.return_code == CancelGoal.Response.ERROR_UNKNOWN_GOAL_ID:
        print('The action server does not know the goal.')
    else:
        print('Failed to cancel goal')
    return INTERRUPTED_RC


def _run_goal(node, args, action_class, goal, interrupted):
    name = graph.expand(node, args.action_name)
    client = ActionClient(node, action_class, name)
    try:
        print('Waiting for an action server to become available...')
        end = time.monotonic() + args.timeout
        while not client.server_is_ready():
            if interrupted:
                return INTERRUPTED_RC
            if time.monotonic() >= end:
                return (f"action server '{name}' did not become available within "
                        f'{args.timeout:g} s')
            time.sleep(0.05)

        print(f'Sending goal:\n     {msgutil.message_to_yaml(goal)}')
        goal_future = client.send_goal_async(goal, feedback_callback=(
            (lambda f: _print_feedback(f, args.full_arrays)) if args.feedback else None))
        # Even after Ctrl-C, wait for the answer: an accepted goal is then canceled.
        if not _spin_until(node, goal_future, timeout=args.timeout):
            return f"no answer to the goal from '{name}' within {args.timeout:g} s"
        problem = _failure(goal_future, 'sending goal')
        if problem:
            return problem
        goal_handle = goal_future.result()
        if not goal_handle.accepted:
            print('Goal was rejected.')
            return 1
        print(f'Goal accepted with ID: {bytes(goal_handle.goal_id.uuid).hex()}\n')

        result_future = goal_handle.get_result_async()
        if not _spin_until(node, result_future, interrupted):
            return _cancel(node, goal_handle, args.timeout)
        problem = _failure(result_future, 'getting result')
        if problem:
            return problem
        result = result_future.result()
        print(f'Result:\n    {_show(result.result, args.full_arrays)}')
        status = STATUS_NAMES.get(result.status, f'UNKNOWN ({result.status})')
        print(f'Goal finished with status: {status}')
        return 0
    finally:
        client.destroy()


def _send_goal(args):
    try:
        action_class = msgutil.get_interface_class(args.action_type, default_kind='action')
    except ValueError:
        return 'The passed action type is invalid'
    if not all(hasattr(action_class, part) for part in ('Goal', 'Result', 'Feedback')):
        return 'The passed action type is invalid'
    goal, problem = msgutil.message_from_yaml(action_class.Goal, args.goal)
    if problem:
        return problem

    # Ctrl-C / SIGTERM only set a flag, so that no KeyboardInterrupt lands inside rclpy's
    # executor (a message taken but never handled); a second one interrupts for good.
    interrupted = []

    def on_signal(signum, frame):
        if interrupted:
            raise KeyboardInterrupt
        interrupted.append(signum)

    previous = {signum: signal.signal(signum, on_signal)
                for signum in (signal.SIGINT, signal.SIGTERM)}
    try:
        with graph.cli_node() as node:
            return _run_goal(node, args, action_class, goal, interrupted)
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
