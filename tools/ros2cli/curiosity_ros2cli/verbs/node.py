# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 node list|info`: the nodes of the graph and their endpoints."""

import sys

from curiosity_ros2cli import graph
from curiosity_ros2cli.command import add_verbs

DUPLICATE_WARNING = ('WARNING: Be aware that there are nodes in the graph that share an exact '
                     'name, which can have unintended side effects.')


def add_command(commands):
    """Add `ros2 node` and its verbs."""
    verbs = add_verbs(commands, 'node', 'Various node related sub-commands')

    parser = verbs.add_parser('list', help='Output a list of available nodes')
    parser.add_argument('-a', '--all', action='store_true',
                        help='Display all nodes even hidden ones')
    parser.add_argument('-c', '--count-nodes', action='store_true',
                        help='Only display the number of nodes discovered')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_list)

    parser = verbs.add_parser('info', help='Output information about a node')
    parser.add_argument('node_name', help='Fully qualified node name to request information '
                        "with Node Name (e.g. '/talker')")
    parser.add_argument('--include-hidden', action='store_true',
                        help='Display hidden topics, services, and actions as well')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_info)


def full_name(name, namespace):
    """'/ns/name' from a node's name and namespace."""
    return namespace.rstrip('/') + '/' + name


def _node_names(node, include_hidden):
    names = [full_name(n, ns) for n, ns in node.get_node_names_and_namespaces()]
    return sorted(n for n in names if include_hidden or not n.rsplit('/', 1)[1].startswith('_'))


def _list(args):
    with graph.cli_node() as node:
        graph.wait_for_graph(node, args.spin_time)
        names = _node_names(node, args.all)
    if args.count_nodes:
        print(len(names))
        return 0
    if len(names) != len(set(names)):
        print(DUPLICATE_WARNING, file=sys.stderr)
    for name in names:
        print(name)
    return 0


def _print_names_and_types(names_and_types, include_hidden):
    from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden
    lines = [f"    {name}: {', '.join(types)}" for name, types in sorted(names_and_types)
             if include_hidden or not topic_or_service_is_hidden(name)]
    print(*lines, sep='\n')


def _endpoints(node, wanted):
    """Return what the graph knows of one node's endpoints (to see discovery settle)."""
    for name, namespace in node.get_node_names_and_namespaces():
        if full_name(name, namespace) == wanted:
            try:
                return (node.get_publisher_names_and_types_by_node(name, namespace),
                        node.get_subscriber_names_and_types_by_node(name, namespace),
                        node.get_service_names_and_types_by_node(name, namespace))
            except Exception:  # noqa: B902 (the node left the graph meanwhile)
                return None
    return None


def _info(args):
    from rclpy.action.graph import get_action_client_names_and_types_by_node
    from rclpy.action.graph import get_action_server_names_and_types_by_node
    wanted = args.node_name if args.node_name.startswith('/') else '/' + args.node_name
    with graph.cli_node() as node:
        graph.wait_for_graph(
            node, args.spin_time, settle=0.2,
            ready=lambda: wanted in _node_names(node, True) and graph.graph_consistent(node),
            snapshot=lambda: (graph.graph_snapshot(node), _endpoints(node, wanted)))
        matches = [(n, ns) for n, ns in node.get_node_names_and_namespaces()
                   if full_name(n, ns) == wanted]
        if not matches:
            return f"Unable to find node '{args.node_name}'"
        if len(matches) > 1:
            print(f'There are {len(matches)} nodes in the graph with the exact name "{wanted}". '
                  'You are seeing information about only one of them.', file=sys.stderr)
        name, namespace = matches[0]
        hidden = args.include_hidden
        print(wanted)
        sections = (
            ('Subscribers', node.get_subscriber_names_and_types_by_node),
            ('Publishers', node.get_publisher_names_and_types_by_node),
            ('Service Servers', node.get_service_names_and_types_by_node),
            ('Service Clients', node.get_client_names_and_types_by_node),
        )
        for title, query in sections:
            print(f'  {title}:')
            _print_names_and_types(query(name, namespace), hidden)
        for title, query in (('Action Servers', get_action_server_names_and_types_by_node),
                             ('Action Clients', get_action_client_names_and_types_by_node)):
            print(f'  {title}:')
            _print_names_and_types(query(node, name, namespace), hidden)
    return 0
