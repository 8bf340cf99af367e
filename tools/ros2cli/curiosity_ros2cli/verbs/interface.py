# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 interface list|packages|package|show|proto`: the installed msg/srv/action types."""

import os
import re

from ament_index_python import get_resource
from ament_index_python import get_resources

from curiosity_ros2cli import msgutil
from curiosity_ros2cli.command import add_verbs

BUILTIN_TYPES = frozenset((
    'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16', 'int32',
    'uint32', 'int64', 'uint64', 'string', 'wstring'))
SEPARATOR = '---'
TITLES = {'msg': 'Messages:', 'srv': 'Services:', 'action': 'Actions:'}


def add_command(commands):
    """Add `ros2 interface` and its verbs."""
    verbs = add_verbs(commands, 'interface', 'Show information about ROS interfaces')

    def add_kind_filters(parser):
        group = parser.add_mutually_exclusive_group()
        group.add_argument('-m', '--only-msgs', action='store_true', help='Print out only '
                           'the messages')
        group.add_argument('-s', '--only-srvs', action='store_true', help='Print out only '
                           'the services')
        group.add_argument('-a', '--only-actions', action='store_true', help='Print out only '
                           'the actions')

    parser = verbs.add_parser('list', help='List all interface types available')
    add_kind_filters(parser)
    parser.set_defaults(func=_list)
    parser = verbs.add_parser('packages', help='Output a list of packages that provide '
                              'interfaces')
    add_kind_filters(parser)
    parser.set_defaults(func=_packages)
    parser = verbs.add_parser('package', help='Output a list of available interface types '
                              'within one package')
    parser.add_argument('package_name', help="Package name (e.g. 'std_msgs')")
    parser.set_defaults(func=_package)
    parser = verbs.add_parser('show', help='Output the interface definition')
    parser.add_argument('type', help="Show an interface definition (e.g. 'std_msgs/msg/String')")
    group = parser.add_mutually_exclusive_group()
    group.add_argument('--all-comments', action='store_true',
                       help='Show all comments, including for nested interface definitions')
    group.add_argument('--no-comments', action='store_true',
                       help='Show no comments or whitespace')
    parser.set_defaults(func=_show)
    parser = verbs.add_parser('proto', help='Output an interface prototype')
    parser.add_argument('type', help="Show an interface prototype (e.g. 'std_msgs/msg/String')")
    parser.add_argument('--no-quotes', action='store_true',
                        help='if true output has no outer quotes.')
    parser.set_defaults(func=_proto)


def interfaces(package):
    """{'msg': [...], 'srv': [...], 'action': [...]} of a package's interface names."""
    content, _ = get_resource('rosidl_interfaces', package)
    found = {kind: set() for kind in msgutil.KINDS}
    for line in content.splitlines():
        kind, _, filename = line.strip().partition('/')
        name, ext = os.path.splitext(filename)
        if kind in found and ext in ('.idl', '.' + kind):
            found[kind].add(name)
    return {kind: sorted(names) for kind, names in found.items()}


def all_interfaces():
    """{package: interfaces(package)} of every package with interfaces, sorted."""
    return {pkg: interfaces(pkg) for pkg in sorted(get_resources('rosidl_interfaces'))}


def _wanted_kinds(args):
    for kind, flag in (('msg', args.only_msgs), ('srv', args.only_srvs),
                       ('action', args.only_actions)):
        if flag:
            return (kind,)
    return msgutil.KINDS


def _list(args):
    everything = all_interfaces()
    for kind in _wanted_kinds(args):
        print(TITLES[kind])
        for pkg, kinds in everything.items():
            for name in kinds[kind]:
                print(f'    {pkg}/{kind}/{name}')
    return 0


def _packages(args):
    kinds = _wanted_kinds(args)
    for pkg, found in all_interfaces().items():
        if any(found[k] for k in kinds):
            print(pkg)
    return 0


def _package(args):
    try:
        found = interfaces(args.package_name)
    except LookupError:
        return f"Unknown package '{args.package_name}'"
    for kind in msgutil.KINDS:
        for name in found[kind]:
            print(f'{args.package_name}/{kind}/{name}')
    return 0


def interface_path(type_name):
    """Path of the .msg/.srv/.action file of 'pkg/kind/Name' ('pkg/Name' tries all kinds)."""
    parts = type_name.split('/')
    if len(parts) not in (2, 3) or not all(parts):
        raise LookupError(f"Invalid name '{type_name}'. Expected three parts separated by '/'")
    pkg, name = parts[0], parts[-1]
    try:
        found = interfaces(pkg)
    except LookupError:
        raise LookupError(f"Unknown package '{pkg}'") from None
    _, prefix = get_resource('rosidl_interfaces', pkg)
    kinds = [parts[1]] if len(parts) == 3 else list(msgutil.KINDS)
    for kind in kinds:
        if name in found.get(kind, ()):
            path = os.path.join(prefix, 'share', pkg, kind, f'{name}.{kind}')
            if os.path.isfile(path):
                return path, f'{pkg}/{kind}/{name}'
    raise LookupError(f"Could not find the interface '{type_name}'")


_FIELD = re.compile(r'^\s*([A-Za-z][\w/]*)(?:<=\d+)?(?:\[[^\]]*\])?\s+[A-Za-z]\w*(\s|$)')


def strip_comment(text):
    """Remove the comment of a definition line (a '#' inside a quoted string stays)."""
    code, quote = [], None
    for char in text:
        if quote:
            quote = None if char == quote else quote
        elif char in '"\'':
            quote = char
        elif char == '#':
            break
        code.append(char)
    return ''.join(code).rstrip()


def nested_type(line, package):
    """'pkg/msg/Name' of the non-builtin field type a definition line names, else None."""
    text = strip_comment(line)
    match = _FIELD.match(text)
    if not match or '=' in text:
        return None
    base = match.group(1)
    if base in BUILTIN_TYPES:
        return None
    if '/' in base:
        pkg, _, name = base.rpartition('/')
        return f"{pkg.split('/')[0]}/msg/{name}"
    if base == 'Header':
        return 'std_msgs/msg/Header'
    return f'{package}/msg/{base}'


def definition_lines(type_name, all_comments=False, no_comments=False, indent=0):
    """Return the lines `ros2 interface show` prints: nested types expanded, tab-indented."""
    path, full = interface_path(type_name)
    package = full.split('/')[0]
    with open(path, encoding='utf-8') as handle:
        raw_lines = handle.read().splitlines()
    lines = []
    for raw in raw_lines:
        text = raw.rstrip()
        if no_comments or (indent and not all_comments):
            text = strip_comment(text)
            if not text.strip():
                continue
        lines.append('\t' * indent + text)
        nested = nested_type(raw, package)
        if nested:
            lines.extend(definition_lines(nested, all_comments, no_comments, indent + 1))
    return lines


def _show(args):
    try:
        lines = definition_lines(args.type, args.all_comments, args.no_comments)
    except LookupError as exc:
        return str(exc)
    for line in lines:
        print(line)
    return 0


def _proto(args):
    try:
        _, full = interface_path(args.type)
        if full.split('/')[1] != 'msg':
            return f"'{full}' is not a message: proto shows messages only"
        msg = msgutil.get_interface_class(full)()
    except (LookupError, ValueError) as exc:
        return str(exc)
    text = msgutil.message_to_yaml(msg)
    print(text if args.no_quotes else f'"{text}"')
    return 0
