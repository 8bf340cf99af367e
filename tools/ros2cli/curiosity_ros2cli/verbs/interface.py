# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 interface list|packages|package|show|proto`: the installed msg/srv/action types."""

import argparse
import os
import sys

from ament_index_python import get_resource
from ament_index_python import get_resources
from ament_index_python import has_resource
from curiosity_ros2cli import msgutil
from curiosity_ros2cli.command import add_verbs
from rosidl_adapter.parser import ACTION_REQUEST_RESPONSE_SEPARATOR
from rosidl_adapter.parser import parse_message_string
from rosidl_adapter.parser import SERVICE_REQUEST_RESPONSE_SEPARATOR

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
    parser.add_argument('-m', '--only-msgs', action='store_true',
                        help='Print out only the message types')
    parser.add_argument('-s', '--only-srvs', action='store_true',
                        help='Print out only the service types')
    parser.add_argument('-a', '--only-actions', action='store_true',
                        help='Print out only the action types')
    parser.add_argument('package_name', help="Package name (e.g. 'std_msgs')")
    parser.set_defaults(func=_package)
    parser = verbs.add_parser('show', help='Output the interface definition')
    parser.add_argument('type', action=_ReadStdinPipe,
                        help="Show an interface definition (e.g. 'std_msgs/msg/String'). "
                             "Passing '-' reads the argument from stdin (e.g. "
                             "'ros2 topic type /chatter | ros2 interface show -').")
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


class _ReadStdinPipe(argparse.Action):
    """Take the argument '-' from the first line of a pipe on stdin, as upstream does."""

    def __call__(self, parser, namespace, values, option_string=None):
        if values == '-':
            if sys.stdin.isatty():
                parser.error('expected stdin pipe')
            values = sys.stdin.readline().strip()
        if not values:
            parser.error('the passed value is empty')
        setattr(namespace, self.dest, values)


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
    wanted = [kind for kind, flag in (('msg', args.only_msgs), ('srv', args.only_srvs),
                                      ('action', args.only_actions)) if flag]
    for kind in wanted or msgutil.KINDS:
        for name in found[kind]:
            print(f'{args.package_name}/{kind}/{name}')
    return 0


def interface_path(type_name):
    """
    Return the path of the definition file of 'pkg/kind/Name', as upstream finds it.

    ValueError when the name is malformed; LookupError when the package or the file is
    missing (naming the .idl file it looked for last, as upstream does).
    """
    parts = type_name.split('/')
    if len(parts) != 3:
        raise ValueError(f"Invalid name '{type_name}'. Expected three parts separated by '/'")
    if not all(parts):
        raise ValueError(f"Invalid name '{type_name}'. Must not contain empty parts")
    if '..' in parts:
        raise ValueError(f"Invalid name '{type_name}'. Must not contain '..'")
    prefix = has_resource('packages', parts[0])
    if not prefix:
        raise LookupError(f"Unknown package '{parts[0]}'")
    base = os.path.join(prefix, 'share', type_name)
    with_kind = f'{base}.{parts[1]}'
    if os.path.isfile(with_kind):
        return with_kind
    if not os.path.isfile(base + '.idl'):
        raise LookupError(f"Could not find the interface '{base}.idl'")
    return base + '.idl'


class DefinitionLine:
    """
    One line of a .msg/.srv/.action file, parsed alone with rosidl_adapter as upstream does.

    Parsing each line by itself is what makes upstream's output: a whole-line comment is one
    the parser files under the message (so a bare '#' or an indented comment is not), and a
    trailing comment is the text the parser kept for the field or constant (without a
    '[unit]').
    """

    def __init__(self, package, name, text):
        """Parse `text` (the line without its line end) of the interface package/name."""
        self.text = text
        self.spec = None
        if text not in (SERVICE_REQUEST_RESPONSE_SEPARATOR, ACTION_REQUEST_RESPONSE_SEPARATOR):
            self.spec = parse_message_string(pkg_name=package, msg_name=name,
                                             message_string=text)

    def _element(self):
        """Return the field or the constant the line declares, or None."""
        if self.spec is None:
            return None
        found = self.spec.fields or self.spec.constants
        return found[0] if found else None

    def is_comment(self):
        """Tell whether the whole line is a comment of the message."""
        return bool(self.spec is not None and self.spec.annotations.get('comment'))

    def trailing_comment(self):
        """Return the comment after a field or a constant (its first line), or None."""
        element = self._element()
        comment = element.annotations.get('comment') if element is not None else None
        return comment[0] if comment else None

    def nested_type(self):
        """Return 'pkg/msg/Name' of a field of a message type (arrays too), else None."""
        if self.spec is None or not self.spec.fields:
            return None
        type_text = str(self.spec.fields[0].type)
        if '/' not in type_text:
            return None
        return type_text.split('[')[0].replace('/', '/msg/')

    def shown(self, comments):
        """Return the text `show` prints for the line, or None to leave it out."""
        if comments:
            return self.text
        if not self.text or self.is_comment():
            return None
        trailing = self.trailing_comment()
        if trailing is not None:
            # upstream cuts at the first occurrence of the comment's text, one back
            return self.text[:self.text.find(trailing) - 1].strip()
        return self.text


def definition_lines(type_name, all_comments=False, no_comments=False):
    """
    Yield the lines `ros2 interface show` prints, nested types expanded, one tab per level.

    The top level keeps its comments and blank lines unless no_comments; nested types have
    theirs only with all_comments. A blank line is printed without its indent.
    """
    yield from _lines(type_name, not no_comments, all_comments, 0)


def _lines(type_name, comments, nested_comments, indent):
    path = interface_path(type_name)
    package, _, name = type_name.split('/')
    with open(path, encoding='utf-8') as handle:
        texts = [raw.rstrip() for raw in handle]
    for text in texts:
        try:
            line = DefinitionLine(package, name, text)
        except Exception as exc:  # noqa: B902 (rosidl_adapter raises plain Exceptions)
            raise ValueError(f"{path}: cannot parse the line '{text}': {exc}") from None
        shown = line.shown(comments)
        if shown is not None:
            yield '\t' * indent + shown if shown else ''
        nested = line.nested_type()
        if nested:
            yield from _lines(nested, nested_comments, nested_comments, indent + 1)


def _show(args):
    try:
        for line in definition_lines(args.type, args.all_comments, args.no_comments):
            print(line)
    except (ValueError, LookupError) as exc:
        return str(exc)
    return 0


def _proto(args):
    """Print a message's prototype: a service's request, an action's goal (as upstream)."""
    try:
        interface_path(args.type)
        interface = msgutil.get_interface_class(args.type)
    except (LookupError, ValueError) as exc:
        return str(exc)
    if hasattr(interface, 'Goal'):
        interface = interface.Goal
    elif hasattr(interface, 'Request'):
        interface = interface.Request
    text = msgutil.message_to_yaml(interface())
    print(text if args.no_quotes else f'"{text}"')
    return 0
