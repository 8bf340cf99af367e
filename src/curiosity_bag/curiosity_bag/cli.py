# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The command line of the bag tools (reindex, upgrade): one or more bags, an error per bag."""

import argparse
import sys

from curiosity_bag.errors import BagError


def run_on_bags(prog, description, work, argv=None):
    """
    Apply work(bag) -> [line] to every bag folder on the command line and print its lines.

    A bag that fails is said on stderr with the reason, the rest go on; exit code 1 if one did.
    """
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument('bag', nargs='+', help='bag folder, e.g. bags/<run-id>')
    args = parser.parse_args(argv)
    status = 0
    for bag in args.bag:
        try:
            for line in work(bag):
                print(line)
        except (BagError, OSError) as error:
            print(f'{prog}: {error}', file=sys.stderr)
            status = 1
    return status
