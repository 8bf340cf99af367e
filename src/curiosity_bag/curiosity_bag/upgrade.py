# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 run curiosity_bag upgrade BAG [BAG ...]`: bring older run bags to the current format.

Readers take every older format as it is (curiosity_bag.run_metadata.decode_run_info); this
rewrites metadata.yaml's custom_data in the current version, so that tools that read
metadata.yaml alone see it too. The storage files are left as they are (their messages are
decoded with the definitions stored in them), and the old metadata.yaml is kept beside it as
metadata.yaml.v<old version>.
"""

import pathlib
import shutil
import sys

from curiosity_bag.bag_writer import write_metadata
from curiosity_bag.cli import run_on_bags
from curiosity_bag.errors import BagError
from curiosity_bag.run_metadata import decode_run_info, encode_run_info, FORMAT_VERSION
import yaml


def upgrade(bag_dir):
    """Rewrite bag_dir's metadata.yaml in the current format; return a line saying what it did."""
    meta_path = pathlib.Path(bag_dir) / 'metadata.yaml'
    try:
        document = yaml.safe_load(meta_path.read_text(encoding='utf-8'))
        info = document['rosbag2_bagfile_information']
        custom_data = info.get('custom_data') or {}
    except OSError as error:
        raise BagError(f'{meta_path}: cannot be read ({error.strerror})') from None
    except (yaml.YAMLError, UnicodeDecodeError, KeyError, TypeError, AttributeError) as error:
        raise BagError(f'{meta_path}: is not rosbag2 metadata ({type(error).__name__})') \
            from None
    try:
        run = decode_run_info(custom_data, str(meta_path))
    except ValueError as error:
        raise BagError(str(error)) from None
    old = run.pop('bag_format_version')
    if old == FORMAT_VERSION:
        return f'{bag_dir}: already in bag format {FORMAT_VERSION}; nothing to do'
    backup = meta_path.with_name(f'metadata.yaml.v{old}')
    if not backup.exists():
        shutil.copy2(meta_path, backup)
    info['custom_data'] = encode_run_info(run)
    write_metadata(meta_path.parent, document)
    return f'{bag_dir}: bag format {old} -> {FORMAT_VERSION} (the old metadata kept as {backup})'


def main(argv=None):
    """Upgrade the bags given on the command line; exit 1 if one could not be."""
    return run_on_bags('upgrade', 'Rewrite older Curious Cozmo run bags in the current bag '
                       f'format ({FORMAT_VERSION}).', lambda bag: [upgrade(bag)], argv)


if __name__ == '__main__':
    sys.exit(main())
