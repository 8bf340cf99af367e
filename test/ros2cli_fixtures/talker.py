# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A tiny publisher for the ros2 command's tests: std_msgs/String or curiosity MotorCommand."""

import argparse
import sys

import fixture_node
from rclpy.qos import qos_profile_sensor_data


def main(argv=None):
    """Publish at a fixed rate until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--topic', default='/chatter')
    parser.add_argument('--kind', choices=('string', 'motor'), default='string')
    parser.add_argument('--rate', type=float, default=20.0)
    parser.add_argument('--name', default='talker')
    parser.add_argument('--best-effort', action='store_true')
    args = parser.parse_args(argv)

    node, stop = fixture_node.start(args.name)
    if args.kind == 'motor':
        from curiosity_msgs.msg import MotorCommand as Msg
    else:
        from std_msgs.msg import String as Msg
    qos = qos_profile_sensor_data if args.best_effort else 10
    publisher = node.create_publisher(Msg, args.topic, qos)
    count = [0]

    def tick():
        count[0] += 1
        if args.kind == 'motor':
            msg = Msg(rotation_deg=float(count[0]), distance_mm=-12.5)
        else:
            msg = Msg(data=f'hello {count[0]}')
        publisher.publish(msg)

    node.create_timer(1.0 / args.rate, tick)
    return fixture_node.serve(node, stop)


if __name__ == '__main__':
    sys.exit(main())
