# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A std_srvs/SetBool server for the ros2 command's tests: answers 'got <data> (#<n>)'."""

import argparse
import sys

import fixture_node
from std_srvs.srv import SetBool


def main(argv=None):
    """Serve until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--service', default='/ros2cli_test/set_bool')
    parser.add_argument('--name', default='ros2cli_test_server')
    args = parser.parse_args(argv)

    node, stop = fixture_node.start(args.name)
    calls = [0]

    def answer(request, response):
        calls[0] += 1
        response.success = request.data
        response.message = f'got {request.data} (#{calls[0]})'
        return response

    node.create_service(SetBool, args.service, answer)
    return fixture_node.serve(node, stop)


if __name__ == '__main__':
    sys.exit(main())
