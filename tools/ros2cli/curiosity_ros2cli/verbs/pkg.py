# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 pkg list|executables|prefix`: packages of the ament index."""

import os

from ament_index_python.packages import get_package_prefix
from ament_index_python.packages import get_packages_with_prefixes
from ament_index_python.packages import PackageNotFoundError

from curiosity_ros2cli.command import add_verbs


def package_prefix(name):
    """Return the install prefix of a package, or None when the ament index lacks it."""
    try:
        return get_package_prefix(name)
    except (PackageNotFoundError, ValueError):
        return None


def executable_paths(package_name):
    """List the executables under <prefix>/lib/<pkg>, sorted; None for an unknown package."""
    prefix = package_prefix(package_name)
    if prefix is None:
        return None
    paths = []
    for dirpath, dirnames, filenames in os.walk(os.path.join(prefix, 'lib', package_name)):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith('.'))
        for filename in sorted(filenames):
            path = os.path.join(dirpath, filename)
            if os.access(path, os.X_OK):
                paths.append(path)
    return paths


def add_command(commands):
    """Add `ros2 pkg` and its verbs."""
    verbs = add_verbs(commands, 'pkg', 'Various package related sub-commands')
    parser = verbs.add_parser('list', help='Output a list of available packages')
    parser.set_defaults(func=_list)
    parser = verbs.add_parser('executables', help='Output a list of package specific executables')
    parser.add_argument('package_name', nargs='?', help='The package name')
    parser.add_argument('--full-path', action='store_true', help='Show the full path of each '
                        'executable')
    parser.set_defaults(func=_executables)
    parser = verbs.add_parser('prefix', help='Output the prefix path of a package')
    parser.add_argument('package_name', help='The package name')
    parser.add_argument('--share', action='store_true', help='Show the share directory')
    parser.set_defaults(func=_prefix)


def _list(args):
    for name in sorted(get_packages_with_prefixes()):
        print(name)
    return 0


def _executables(args):
    names = [args.package_name] if args.package_name else sorted(get_packages_with_prefixes())
    for name in names:
        paths = executable_paths(name)
        if paths is None:
            return 'Package not found'
        for path in paths:
            print(path if args.full_path else f'{name} {os.path.basename(path)}')
    return 0


def _prefix(args):
    prefix = package_prefix(args.package_name)
    if prefix is None:
        return 'Package not found'
    print(os.path.join(prefix, 'share', args.package_name) if args.share else prefix)
    return 0
