# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 topic list|info|type|find` here; bw, echo, hz and pub live in topic_<verb>.py."""

from curiosity_ros2cli import graph
from curiosity_ros2cli.command import add_verbs
from curiosity_ros2cli.verbs import topic_bw
from curiosity_ros2cli.verbs import topic_echo
from curiosity_ros2cli.verbs import topic_hz
from curiosity_ros2cli.verbs import topic_pub


def add_command(commands):
    """Add `ros2 topic` and its verbs."""
    verbs = add_verbs(commands, 'topic', 'Various topic related sub-commands')

    parser = verbs.add_parser('list', help='Output a list of available topics')
    parser.add_argument('-t', '--show-types', action='store_true',
                        help='Additionally show the topic type')
    parser.add_argument('-c', '--count-topics', action='store_true',
                        help='Only display the number of topics discovered')
    parser.add_argument('--include-hidden-topics', action='store_true',
                        help='Consider hidden topics as well')
    parser.add_argument('-v', '--verbose', action='store_true',
                        help='List full details about each topic')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_list)

    parser = verbs.add_parser('info', help='Print information about a topic')
    parser.add_argument('topic_name', help="Name of the ROS topic to get info (e.g. '/chatter')")
    parser.add_argument('-v', '--verbose', action='store_true',
                        help='Prints detailed information like the node name, node namespace, '
                             'topic type, GUID and QoS Profile of the publishers and '
                             'subscribers to this topic')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_info)

    parser = verbs.add_parser('type', help="Print a topic's type")
    parser.add_argument('topic_name', help="Name of the ROS topic to get type (e.g. '/chatter')")
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_type)

    parser = verbs.add_parser('find', help='Output a list of available topics of a given type')
    parser.add_argument('topic_type',
                        help="Name of the ROS topic type (e.g. 'std_msgs/msg/String')")
    parser.add_argument('-c', '--count-topics', action='store_true',
                        help='Only display the number of topics discovered')
    parser.add_argument('--include-hidden-topics', action='store_true',
                        help='Consider hidden topics as well')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_find)

    topic_bw.add_verb(verbs)
    topic_echo.add_verb(verbs)
    topic_hz.add_verb(verbs)
    topic_pub.add_verb(verbs)


def _plural(count, word):
    return f'{count} {word}' + ('' if count == 1 else 's')


def _list(args):
    with graph.cli_node() as node:
        graph.wait_for_graph(node, args.spin_time)
        topics = graph.visible_topics(node, args.include_hidden_topics)
        if args.count_topics:
            print(len(topics))
        elif args.verbose:
            for title, count, word in (('Published topics:', node.count_publishers, 'publisher'),
                                       ('Subscribed topics:', node.count_subscribers,
                                        'subscriber')):
                print(title)
                for name, types in topics:
                    n = count(name)
                    if n:
                        print(f" * {name} [{', '.join(types)}] {_plural(n, word)}")
                print()
        else:
            for name, types in topics:
                print(f"{name} [{', '.join(types)}]" if args.show_types else name)
    return 0


def _wait_for_topic(node, topic, spin_time):
    """Wait until the topic is discovered and its endpoint counts settle; its types."""
    graph.wait_for_graph(
        node, spin_time,
        ready=lambda: bool(graph.topic_types(node, topic)) and graph.endpoints_named(node, topic),
        snapshot=lambda: (graph.topic_types(node, topic), node.count_publishers(topic),
                          node.count_subscribers(topic)))
    return graph.topic_types(node, topic)


def _info(args):
    with graph.cli_node() as node:
        topic = graph.expand(node, args.topic_name)
        types = _wait_for_topic(node, topic, args.spin_time)
        if not types:
            return f"Unknown topic '{topic}'"
        line_end = '\n\n' if args.verbose else '\n'
        print(f'Type: {types[0] if len(types) == 1 else types}', end=line_end)
        print(f'Publisher count: {node.count_publishers(topic)}', end=line_end)
        if args.verbose:
            for info in node.get_publishers_info_by_topic(topic):
                print(info, end=line_end)
        print(f'Subscription count: {node.count_subscribers(topic)}', end=line_end)
        if args.verbose:
            for info in node.get_subscriptions_info_by_topic(topic):
                print(info, end=line_end)
    return 0


def _type(args):
    with graph.cli_node() as node:
        topic = graph.expand(node, args.topic_name)
        types = _wait_for_topic(node, topic, args.spin_time)
        if not types:
            return f"Unknown topic '{topic}'"
        for name in types:
            print(name)
    return 0


def _find(args):
    wanted = args.topic_type
    if wanted.count('/') == 1:
        wanted = wanted.replace('/', '/msg/')
    with graph.cli_node() as node:
        graph.wait_for_graph(node, args.spin_time)
        names = [n for n, types in graph.visible_topics(node, args.include_hidden_topics)
                 if wanted in types]
    if args.count_topics:
        print(len(names))
    else:
        for name in names:
            print(name)
    return 0
