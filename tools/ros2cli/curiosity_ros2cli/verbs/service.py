# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 service list|type|find|call`: the graph's services, and one request from the shell.

    ros2 service call /grounding/label_category curiosity_msgs/srv/LabelCategory \
        "{category_id: 3, word: cat}"

Output as Jazzy's ros2service prints it: the request and the response as Python reprs.
"""

import time

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
from curiosity_ros2cli.command import add_verbs
from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden


def add_command(commands):
    """Add `ros2 service` and its verbs."""
    verbs = add_verbs(commands, 'service', 'Various service related sub-commands')

    parser = verbs.add_parser('list', help='Output a list of available services')
    parser.add_argument('-t', '--show-types', action='store_true',
                        help='Additionally show the service type')
    parser.add_argument('-c', '--count-services', action='store_true',
                        help='Only display the number of services discovered')
    parser.add_argument('--include-hidden-services', action='store_true',
                        help='Consider hidden services as well')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_list)

    parser = verbs.add_parser('type', help="Output a service's type")
    parser.add_argument('service_name', help='Name of the ROS service to get type (e.g. '
                        "'/add_two_ints')")
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_type)

    parser = verbs.add_parser('find', help='Output a list of available services of a given type')
    parser.add_argument('service_type', help='Name of the ROS service type to filter for (e.g. '
                        "'std_srvs/srv/Trigger')")
    parser.add_argument('-c', '--count-services', action='store_true',
                        help='Only display the number of services discovered')
    parser.add_argument('--include-hidden-services', action='store_true',
                        help='Consider hidden services as well')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_find)

    parser = verbs.add_parser('call', help='Call a service')
    parser.add_argument('service_name', help='Name of the ROS service to call to (e.g. '
                        "'/add_two_ints')")
    parser.add_argument('service_type', help='Type of the ROS service (e.g. '
                        "'std_srvs/srv/Empty')")
    parser.add_argument('values', nargs='?', default='{}',
                        help='Values to fill the service request with in YAML format (e.g. '
                             '"{a: 1, b: 2}"), otherwise the service request will be '
                             'published with default values')
    parser.add_argument('-r', '--rate', metavar='N', type=float, default=None,
                        help='Repeat the call at a specific rate in Hz')
    parser.add_argument('--timeout', type=float, default=30.0,
                        help='Seconds to wait for the service and for each response '
                             '(default: 30; the real ros2 waits for ever)')
    parser.set_defaults(func=_call)


def _services(node, include_hidden):
    return sorted((name, list(types)) for name, types in node.get_service_names_and_types()
                  if include_hidden or not topic_or_service_is_hidden(name))


def _list(args):
    with graph.cli_node() as node:
        graph.wait_for_entries(node, args.spin_time, lambda n: _services(n, True))
        services = _services(node, args.include_hidden_services)
    graph.print_names_and_types(services, args.show_types, args.count_services)
    return 0


def _type(args):
    with graph.cli_node() as node:
        name = graph.expand(node, args.service_name)
        graph.wait_for_entries(node, args.spin_time, lambda n: _services(n, True),
                               ready=lambda: graph.types_of(_services(node, True), name))
        types = graph.types_of(_services(node, True), name)
    if types is None:
        return f'Unknown service: {name}'
    for service_type in types:
        print(service_type)
    return 0


def _normalised(service_type):
    try:
        return '/'.join(msgutil.split_type(service_type, default_kind='srv'))
    except ValueError:
        return service_type


def _find(args):
    wanted = _normalised(args.service_type)
    with graph.cli_node() as node:
        graph.wait_for_entries(node, args.spin_time, lambda n: _services(n, True))
        names = [name for name, types in _services(node, args.include_hidden_services)
                 if wanted in types]
    if args.count_services:
        print(len(names))
        return 0
    for name in names:
        print(name)
    return 0


def _wait(node, future, timeout):
    end = time.monotonic() + timeout
    while not future.done() and time.monotonic() < end:
        graph.spin_for(node, 0.05)
    return future.done()


def _call(args):
    if args.rate is not None and args.rate <= 0:
        return 'rate must be greater than zero'
    try:
        service_class = msgutil.get_interface_class(args.service_type, default_kind='srv')
    except ValueError:
        return 'The passed service type is invalid'
    if not hasattr(service_class, 'Request'):
        return 'The passed service type is invalid'
    request, problem = msgutil.message_from_yaml(service_class.Request, args.values)
    if problem:
        return problem
    with graph.cli_node() as node:
        name = graph.expand(node, args.service_name)
        client = node.create_client(service_class, name)
        try:
            if not client.service_is_ready():
                print('waiting for service to become available...')
                if not client.wait_for_service(timeout_sec=args.timeout):
                    return f"service '{name}' did not become available within {args.timeout:g} s"
            while True:
                print(f'requester: making request: {request!r}\n')
                started = time.monotonic()
                future = client.call_async(request)
                if not _wait(node, future, args.timeout):
                    return f"no response from '{name}' within {args.timeout:g} s"
                print(f'response:\n{future.result()!r}\n')
                if args.rate is None:
                    return 0
                graph.spin_for(node, max(0.0, 1.0 / args.rate - (time.monotonic() - started)))
        except KeyboardInterrupt:
            return 0
        finally:
            node.destroy_client(client)
