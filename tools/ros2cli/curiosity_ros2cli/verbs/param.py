# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 param list|get|set|delete|describe|dump|load`: a node's parameters via services."""

import re
import sys
import time

from curiosity_ros2cli import graph
from curiosity_ros2cli.command import add_verbs
from curiosity_ros2cli.verbs.node import full_name
from rcl_interfaces.msg import Parameter as ParameterMsg
from rcl_interfaces.msg import ParameterType
from rcl_interfaces.msg import ParameterValue
import rclpy
from rclpy.parameter import parameter_dict_from_yaml_file
from rclpy.parameter import parameter_value_to_python
from rclpy.parameter_client import AsyncParameterClient
import yaml

SERVICE_WAIT_S = 5.0
RESPONSE_TIMEOUT_S = 5.0
NODE_NOT_FOUND = 'Node not found'
SERVICE_TIMED_OUT = 'Wait for service timed out'

TYPE_NAMES = {
    ParameterType.PARAMETER_BOOL: 'boolean',
    ParameterType.PARAMETER_INTEGER: 'integer',
    ParameterType.PARAMETER_DOUBLE: 'double',
    ParameterType.PARAMETER_STRING: 'string',
    ParameterType.PARAMETER_BYTE_ARRAY: 'byte array',
    ParameterType.PARAMETER_BOOL_ARRAY: 'boolean array',
    ParameterType.PARAMETER_INTEGER_ARRAY: 'integer array',
    ParameterType.PARAMETER_DOUBLE_ARRAY: 'double array',
    ParameterType.PARAMETER_STRING_ARRAY: 'string array',
    ParameterType.PARAMETER_NOT_SET: 'not set',
}

# What `ros2 param get` prints before a value of each type.
VALUE_LABELS = {
    ParameterType.PARAMETER_BOOL: 'Boolean value is:',
    ParameterType.PARAMETER_INTEGER: 'Integer value is:',
    ParameterType.PARAMETER_DOUBLE: 'Double value is:',
    ParameterType.PARAMETER_STRING: 'String value is:',
    ParameterType.PARAMETER_BYTE_ARRAY: 'Byte values are:',
    ParameterType.PARAMETER_BOOL_ARRAY: 'Boolean values are:',
    ParameterType.PARAMETER_INTEGER_ARRAY: 'Integer values are:',
    ParameterType.PARAMETER_DOUBLE_ARRAY: 'Double values are:',
    ParameterType.PARAMETER_STRING_ARRAY: 'String values are:',
}


class _Failure(Exception):
    """An error the command reports as its message (exit 1), never as a traceback."""


def add_command(commands):
    """Add `ros2 param` and its verbs."""
    verbs = add_verbs(commands, 'param', 'Various param related sub-commands')

    parser = verbs.add_parser('list', help='Output a list of available parameters')
    parser.add_argument('node_name', nargs='?',
                        help='Name of the ROS node (default: every node of the graph)')
    _add_node_options(parser)
    parser.add_argument('--param-prefixes', nargs='+', default=[],
                        help='Only list parameters with the provided prefixes')
    parser.add_argument('--param-type', action='store_true',
                        help='Print parameter types with parameter names')
    parser.add_argument('--filter', metavar='REGEX',
                        help='Only list parameters whose names match the regular expression')
    parser.set_defaults(func=_reporting(_list))

    parser = verbs.add_parser('get', help='Get parameter')
    parser.add_argument('node_name', help='Name of the ROS node')
    parser.add_argument('parameter_name', help='Name of the parameter')
    parser.add_argument('--hide-type', action='store_true', help='Hide the type information')
    _add_node_options(parser)
    parser.set_defaults(func=_reporting(_get))

    parser = verbs.add_parser('set', help='Set parameter')
    parser.add_argument('node_name', help='Name of the ROS node')
    parser.add_argument('parameter_name', help='Name of the parameter')
    parser.add_argument('value', help='Value of the parameter, in YAML (e.g. 3, 0.5, true, '
                        "'[a, b]'; anything else is a string)")
    _add_node_options(parser)
    parser.set_defaults(func=_reporting(_set))

    parser = verbs.add_parser('delete', help='Delete parameter')
    parser.add_argument('node_name', help='Name of the ROS node')
    parser.add_argument('parameter_name', help='Name of the parameter')
    _add_node_options(parser)
    parser.set_defaults(func=_reporting(_delete))

    parser = verbs.add_parser('describe', help='Show descriptive information about declared '
                              'parameters')
    parser.add_argument('node_name', help='Name of the ROS node')
    parser.add_argument('parameter_names', nargs='+', help='Names of the parameters')
    _add_node_options(parser)
    parser.set_defaults(func=_reporting(_describe))

    parser = verbs.add_parser('dump', help='Show all of the parameters of a node in a YAML '
                              'file format')
    parser.add_argument('node_name', help='Name of the ROS node')
    _add_node_options(parser)
    parser.set_defaults(func=_reporting(_dump))

    parser = verbs.add_parser('load', help='Load parameter file for a node')
    parser.add_argument('node_name', help='Name of the ROS node')
    parser.add_argument('parameter_file', help='Parameter file (as `ros2 param dump` writes '
                        'it, or any --params-file)')
    parser.add_argument('--no-use-wildcard', action='store_true',
                        help="Do not load parameters in the '/**' namespace into the node")
    _add_node_options(parser)
    parser.set_defaults(func=_reporting(_load))


def _add_node_options(parser):
    parser.add_argument('--include-hidden-nodes', action='store_true',
                        help='Consider hidden nodes as well')
    parser.add_argument('--timeout', metavar='N', type=float, default=None,
                        help='Wait for N seconds until the node becomes available '
                             '(default: the spin time)')
    graph.add_spin_time_argument(parser)


def _reporting(func):
    """Wrap a verb so that a _Failure becomes its error message."""
    def run(args):
        try:
            return func(args)
        except _Failure as exc:
            return str(exc)
    return run


# --- values ----------------------------------------------------------------------------------

def type_name(parameter_type):
    """Return the name `ros2 param` gives a ParameterType ('integer', 'string array', ...)."""
    return TYPE_NAMES.get(parameter_type, f'unknown type {parameter_type}')


def parse_value(text):
    """
    Turn a command-line value into a ParameterValue, its type guessed from the YAML it is.

    Booleans, integers and doubles become those types, a list of one of them or of strings an
    array; anything else (a mixed list, a mapping, text that is not YAML) is the string itself.
    """
    try:
        loaded = yaml.safe_load(text)
    except yaml.YAMLError:
        loaded = text
    ints = loaded if isinstance(loaded, list) else [loaded]
    if any(_is(v, int) and not -2 ** 63 <= v < 2 ** 63 for v in ints):
        raise _Failure(f"Invalid parameter value '{text}': integers are 64-bit")
    value = ParameterValue()
    kinds = (
        (bool, ParameterType.PARAMETER_BOOL, 'bool_value',
         ParameterType.PARAMETER_BOOL_ARRAY, 'bool_array_value'),
        (int, ParameterType.PARAMETER_INTEGER, 'integer_value',
         ParameterType.PARAMETER_INTEGER_ARRAY, 'integer_array_value'),
        (float, ParameterType.PARAMETER_DOUBLE, 'double_value',
         ParameterType.PARAMETER_DOUBLE_ARRAY, 'double_array_value'),
        (str, None, None, ParameterType.PARAMETER_STRING_ARRAY, 'string_array_value'),
    )
    try:
        for python_type, scalar_type, scalar_field, array_type, array_field in kinds:
            if scalar_type is not None and isinstance(loaded, python_type):
                # bool is an int too: the bool row comes first and wins.
                value.type = scalar_type
                setattr(value, scalar_field, loaded)
                return value
        if isinstance(loaded, list):
            for python_type, _, _, array_type, array_field in kinds:
                if all(_is(v, python_type) for v in loaded):
                    value.type = array_type
                    setattr(value, array_field, loaded)
                    return value
    except (AssertionError, OverflowError, TypeError, ValueError) as exc:
        raise _Failure(f"Invalid parameter value '{text}': {exc}")
    value.type = ParameterType.PARAMETER_STRING
    value.string_value = loaded if isinstance(loaded, str) else text
    return value


def _is(value, python_type):
    """Like isinstance, except that a bool is not taken for an int."""
    if python_type is int and isinstance(value, bool):
        return False
    return isinstance(value, python_type)


def python_value(parameter_value):
    """Return a ParameterValue's value as plain Python (lists for arrays, None when not set)."""
    try:
        return parameter_value_to_python(parameter_value)
    except RuntimeError:
        return None


# --- reaching the node -----------------------------------------------------------------------

def _absolute(name):
    return name if name.startswith('/') else '/' + name


def _nodes(node, include_hidden):
    """Map the full name of each node of the graph to its (name, namespace)."""
    found = {}
    for name, namespace in node.get_node_names_and_namespaces():
        if include_hidden or not name.startswith('_'):
            found.setdefault(full_name(name, namespace), (name, namespace))
    return found


def _offers_parameters(node, name, namespace):
    """Tell whether the graph shows the node's list_parameters service."""
    wanted = full_name(name, namespace) + '/list_parameters'
    try:
        services = node.get_service_names_and_types_by_node(name, namespace)
    except Exception:  # noqa: B902 (the node left the graph meanwhile)
        return False
    return any(service == wanted for service, _ in services)


def _snapshot(node):
    services = sorted((n, tuple(t)) for n, t in node.get_service_names_and_types())
    return graph.graph_snapshot(node), services


def _wait_time(args):
    return args.spin_time if args.timeout is None else args.timeout


def _find_node(node, args):
    """Wait until the node named on the command line and its parameter services are known."""
    wanted = _absolute(args.node_name)

    def ready():
        found = _nodes(node, args.include_hidden_nodes).get(wanted)
        return found is not None and _offers_parameters(node, *found)

    graph.wait_for_graph(node, _wait_time(args), ready=ready, snapshot=lambda: _snapshot(node),
                         settle=0.0)
    if wanted not in _nodes(node, args.include_hidden_nodes):
        raise _Failure(NODE_NOT_FOUND)
    return wanted


def _clients(node, targets, timeout=SERVICE_WAIT_S):
    """Create parameter clients and wait for their services; map each target to one (or None)."""
    clients = {target: AsyncParameterClient(node, target) for target in targets}
    end = time.monotonic() + timeout
    while True:
        waiting = [t for t, c in clients.items() if not c.services_are_ready()]
        if not waiting or time.monotonic() >= end:
            break
        time.sleep(0.02)
    return {t: (None if t in waiting else c) for t, c in clients.items()}


def _client(node, args):
    target = _find_node(node, args)
    client = _clients(node, [target])[target]
    if client is None:
        raise _Failure(SERVICE_TIMED_OUT)
    return target, client


def _result(node, future, target, timeout=RESPONSE_TIMEOUT_S):
    """Spin until a service call's future is done; return its response."""
    if not future.done():
        rclpy.spin_until_future_complete(node, future, timeout_sec=timeout)
    if not future.done():
        future.cancel()
        raise _Failure(f"Timed out waiting for a response of node '{target}'")
    exc = future.exception()
    if exc is not None or future.result() is None:
        raise _Failure(f"Exception while calling service of node '{target}': {exc}")
    return future.result()


# --- verbs -----------------------------------------------------------------------------------

def _list(args):
    regex = None
    if args.filter is not None:
        try:
            regex = re.compile(args.filter)
        except re.error as exc:
            return f"Invalid regular expression '{args.filter}': {exc}"
    with graph.cli_node() as node:
        if args.node_name:
            targets = [_find_node(node, args)]
        else:
            graph.wait_for_graph(node, args.spin_time, snapshot=lambda: _snapshot(node))
            targets = sorted(t for t, (name, namespace)
                             in _nodes(node, args.include_hidden_nodes).items()
                             if _offers_parameters(node, name, namespace))
        clients = _clients(node, targets)
        if args.node_name and clients[targets[0]] is None:
            return SERVICE_TIMED_OUT
        futures = {t: c.list_parameters(prefixes=args.param_prefixes)
                   for t, c in clients.items() if c is not None}
        for target in targets:
            if clients[target] is None:
                print(f"Wait for service timed out for node '{target}'", file=sys.stderr)
                continue
            names = sorted(_result(node, futures[target], target).result.names)
            if regex is not None:
                names = [n for n in names if regex.match(n)]
            if not args.node_name and names:
                print(f'{target}:')
            types = {}
            if args.param_type and names:
                response = _result(node, clients[target].describe_parameters(names), target)
                types = {d.name: type_name(d.type) for d in response.descriptors}
            for name in names:
                if args.param_type:
                    print(f"  {name} (type: {types.get(name, 'unknown')})")
                else:
                    print(f'  {name}')
    return 0


def _get(args):
    with graph.cli_node() as node:
        target, client = _client(node, args)
        response = _result(node, client.get_parameters([args.parameter_name]), target)
    if not response.values or response.values[0].type == ParameterType.PARAMETER_NOT_SET:
        return 'Parameter not set.'
    pvalue = response.values[0]
    label = VALUE_LABELS.get(pvalue.type)
    if label is None:
        return f"Unknown parameter type '{pvalue.type}'"
    value = python_value(pvalue)
    print(value if args.hide_type else f'{label} {value}')
    return 0


def _set(args):
    parameter = ParameterMsg(name=args.parameter_name, value=parse_value(args.value))
    with graph.cli_node() as node:
        target, client = _client(node, args)
        response = _result(node, client.set_parameters([parameter]), target)
    if not response.results:
        return 'Setting parameter failed'
    result = response.results[0]
    reason = f': {result.reason}' if result.reason else ''
    if not result.successful:
        return f'Setting parameter failed{reason}'
    print(f'Set parameter successful{reason}')
    return 0


def _delete(args):
    # A parameter set to "not set" is deleted (undeclared), where the node allows it.
    parameter = ParameterMsg(name=args.parameter_name,
                             value=ParameterValue(type=ParameterType.PARAMETER_NOT_SET))
    with graph.cli_node() as node:
        target, client = _client(node, args)
        response = _result(node, client.set_parameters([parameter]), target)
    if not response.results:
        return 'Deleting parameter failed'
    result = response.results[0]
    reason = f': {result.reason}' if result.reason else ''
    if not result.successful:
        return f'Deleting parameter failed{reason}'
    print(f'Deleted parameter successfully{reason}')
    return 0


def read_parameter_file(path, use_wildcard):
    """
    Return the Parameter messages `ros2 param load` sets from a parameters file.

    rclpy reads it as upstream does: every node's `ros__parameters` in the file, and those of
    '/**' first when use_wildcard (a node's own then override them); each value's type is
    guessed from its YAML text. Raises _Failure naming the file and what is wrong with it.
    """
    try:
        return list(parameter_dict_from_yaml_file(path, use_wildcard).values())
    except OSError as exc:
        raise _Failure(f"Cannot read the parameter file '{path}': {exc.strerror or exc}")
    except yaml.YAMLError as exc:
        raise _Failure(f"The parameter file '{path}' is not valid YAML: "
                       f"{' '.join(str(exc).split())}")
    except RuntimeError as exc:
        raise _Failure(f"The parameter file '{path}': {exc}")
    except (AttributeError, TypeError, ValueError):
        raise _Failure(f"The parameter file '{path}' is not a parameter file: expected "
                       "'<node name>: {ros__parameters: {<name>: <value>, ...}}'")


def _load(args):
    parameters = read_parameter_file(args.parameter_file, not args.no_use_wildcard)
    with graph.cli_node() as node:
        target, client = _client(node, args)
        response = _result(node, client.set_parameters(parameters), target)
    if len(response.results) != len(parameters):
        return f"Node '{target}' did not answer for every parameter"
    # A refusal is a line on stderr and the exit status stays 0, as upstream: every dump holds
    # read-only parameters (start_type_description_service at least) that a load cannot set.
    for parameter, result in zip(parameters, response.results):
        reason = f': {result.reason}' if result.reason else ''
        if result.successful:
            print(f'Set parameter {parameter.name} successful{reason}')
        else:
            print(f'Set parameter {parameter.name} failed{reason}', file=sys.stderr)
    return 0


def _print_descriptor(descriptor):
    print('Parameter name:', descriptor.name)
    print('  Type:', type_name(descriptor.type))
    if descriptor.description:
        print('  Description:', descriptor.description)
    print('  Constraints:')
    if descriptor.read_only:
        print('    Read only: true')
    ranges = list(descriptor.floating_point_range) + list(descriptor.integer_range)
    if ranges:
        print('    Min value:', ranges[0].from_value)
        print('    Max value:', ranges[0].to_value)
        if ranges[0].step:
            print('    Step:', ranges[0].step)
    if descriptor.additional_constraints:
        print('    Additional constraints:', descriptor.additional_constraints)


def _describe(args):
    names = args.parameter_names
    with graph.cli_node() as node:
        target, client = _client(node, args)
        descriptors = _result(node, client.describe_parameters(names), target).descriptors
        missing = []
        if len(descriptors) < len(names):
            # A node answers nothing at all when one of the names is not declared: ask one by one.
            descriptors = []
            for name in names:
                found = _result(node, client.describe_parameters([name]), target).descriptors
                descriptors.extend(found)
                if not found:
                    missing.append(name)
    for descriptor in descriptors:
        _print_descriptor(descriptor)
    if missing:
        return f"Parameter not found: {', '.join(missing)}"
    return 0


def _insert(tree, name, value):
    """Put a dotted parameter name into nested dicts ('a.b' -> {'a': {'b': ...}})."""
    head, dot, rest = name.partition('.')
    if dot and isinstance(tree.setdefault(head, {}), dict):
        _insert(tree[head], rest, value)
    else:
        tree[name] = value


def _dump(args):
    with graph.cli_node() as node:
        target, client = _client(node, args)
        names = sorted(_result(node, client.list_parameters(), target).result.names)
        values = _result(node, client.get_parameters(names), target).values if names else []
    if len(values) != len(names):
        return f"Node '{target}' did not return a value for every parameter"
    tree = {}
    for name, value in zip(names, values):
        _insert(tree, name, python_value(value))
    print(yaml.dump({target: {'ros__parameters': tree}}, default_flow_style=False))
    return 0
