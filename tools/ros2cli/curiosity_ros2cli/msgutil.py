# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Interface classes from 'pkg/msg/Name' strings, messages to YAML and YAML to messages."""

import array
import importlib
import math
import sys
import time

import numpy
from rosidl_parser import definition
import yaml

KINDS = ('msg', 'srv', 'action')


def split_type(name, default_kind='msg'):
    """Split 'pkg/msg/Name' (or 'pkg/Name') into (pkg, kind, Name); ValueError when malformed."""
    parts = name.split('/')
    if len(parts) == 2:
        parts = [parts[0], default_kind, parts[1]]
    if len(parts) != 3 or not all(parts) or parts[1] not in KINDS:
        raise ValueError(f"Invalid interface type '{name}', expected 'pkg/msg/Name'")
    return tuple(parts)


def get_interface_class(name, default_kind='msg'):
    """Import the Python class of an interface type; ValueError when it cannot be loaded."""
    try:
        pkg, kind, msg_name = split_type(name, default_kind)
        module = importlib.import_module(f'{pkg}.{kind}')
        cls = getattr(module, msg_name)
    except (ValueError, ImportError, AttributeError):
        raise ValueError('The passed message type is invalid') from None
    return cls


def _field_items(msg):
    """Yield (field_name, rosidl field type, value) of a message in definition order."""
    for (name, _), slot_type in zip(msg.get_fields_and_field_types().items(), msg.SLOT_TYPES):
        yield name, slot_type, getattr(msg, name)


def _type_name(value_type):
    """Name of a sequence's element type the way ros2 topic echo --no-arr prints it."""
    if isinstance(value_type, definition.BasicType):
        return value_type.typename
    if isinstance(value_type, definition.AbstractWString):
        return 'wstring'
    if isinstance(value_type, definition.AbstractString):
        return 'string'
    if isinstance(value_type, definition.NamespacedType):
        return '/'.join(value_type.namespaced_name())
    return 'unknown'


def abbreviate_array(value, field_type):
    """Return what --no-arr shows for an array ('<sequence type: double, length: 2>')."""
    name = _type_name(getattr(field_type, 'value_type', None))
    if isinstance(field_type, definition.Array):
        return f'<array type: {name}[{field_type.size}]>'
    if isinstance(field_type, definition.BoundedSequence):
        return f'<sequence type: {name}[{field_type.maximum_size}], length: {len(value)}>'
    if isinstance(field_type, definition.UnboundedSequence):
        return f'<sequence type: {name}, length: {len(value)}>'
    return 'unknown'


def convert_value(value, field_type=None, truncate_length=None, no_arr=False, no_str=False):
    """Convert a field value into plain Python data (dicts, lists, scalars) for YAML."""
    if isinstance(value, bytes):
        text = ''.join(chr(c) for c in value)
        if truncate_length is not None and len(text) > truncate_length:
            text = text[:truncate_length] + '...'
        return text
    if isinstance(value, str):
        if no_str:
            return f'<string length: <{len(value)}>>'
        if truncate_length is not None and len(value) > truncate_length:
            return value[:truncate_length] + '...'
        return value
    if isinstance(value, (tuple, list, array.array, numpy.ndarray)):
        if no_arr and field_type is not None:
            return abbreviate_array(value, field_type)
        items = value.tolist() if isinstance(value, (array.array, numpy.ndarray)) else list(value)
        more = truncate_length is not None and len(items) > truncate_length
        if more:
            items = items[:truncate_length]
        items = [convert_value(v, truncate_length=truncate_length, no_arr=no_arr, no_str=no_str)
                 for v in items]
        return items + ['...'] if more else items
    if isinstance(value, numpy.generic):
        return value.item()
    if hasattr(value, 'get_fields_and_field_types'):
        return message_to_dict(value, truncate_length=truncate_length, no_arr=no_arr,
                               no_str=no_str)
    return value


def message_to_dict(msg, truncate_length=None, no_arr=False, no_str=False):
    """Convert a message into a dict of plain Python data, fields in definition order."""
    return {name: convert_value(value, slot_type, truncate_length, no_arr, no_str)
            for name, slot_type, value in _field_items(msg)}


def readable_dict(msg, longest=64):
    """
    Convert a message for a person at a terminal (ours; upstream prints every element).

    An array of more than ``longest`` elements is shown as its type and length (a camera frame
    is 230,400 numbers), and an integer field with constants of its name (``phase`` and
    PHASE_*, ``error_code`` and ERROR_*) shows the constant's name beside the number.
    """
    out = {}
    for name, slot_type, value in _field_items(msg):
        if isinstance(value, (tuple, list, array.array, numpy.ndarray, bytes)) \
                and len(value) > longest:
            out[name] = abbreviate_array(value, slot_type)
        elif hasattr(value, 'get_fields_and_field_types'):
            out[name] = readable_dict(value, longest)
        else:
            out[name] = convert_value(value, slot_type)
            constant = _constant_name(msg, name, out[name])
            if constant:
                out[name] = f'{out[name]} ({constant})'
    return out


def _constant_name(msg, field, value):
    """Return the name of msg's constant for field's value, or ''."""
    if isinstance(value, bool) or not isinstance(value, int):
        return ''
    for prefix in (field.upper() + '_', field.split('_')[0].upper() + '_'):
        names = [n for n in dir(type(msg)) if n.startswith(prefix) and n.isupper()
                 and getattr(type(msg), n) == value]
        if names:
            return names[0]
    return ''


class _MessageDumper(yaml.Dumper):
    """
    yaml's Dumper with mappings in field order and of no style of their own.

    rosidl_runtime_py represents a message's dict as a mapping node without a flow style, so
    `--flow-style` (default_flow_style=True) makes only the lists flow: 'data: [1, 2]' inside
    block mappings (a mapping inside a flow list is flow as well).
    """


_MessageDumper.add_representer(dict, lambda dumper, data: yaml.nodes.MappingNode(
    'tag:yaml.org,2002:map',
    [(dumper.represent_data(k), dumper.represent_data(v)) for k, v in data.items()]))


def to_yaml(data, flow_style=False):
    """Dump plain data as YAML the way rosidl_runtime_py's message_to_yaml does."""
    return yaml.dump(data, Dumper=_MessageDumper, allow_unicode=True, width=sys.maxsize,
                     default_flow_style=flow_style)


def message_to_yaml(msg, truncate_length=None, no_arr=False, no_str=False, flow_style=False):
    """Convert a message into YAML text like ros2 topic echo prints it."""
    return to_yaml(message_to_dict(msg, truncate_length, no_arr, no_str), flow_style)


def _is_type(value, module_prefix, class_name):
    cls = type(value)
    return cls.__name__ == class_name and cls.__module__.split('.')[0] == module_prefix


def _now_stamp(stamp):
    now = time.time_ns()
    stamp.sec, stamp.nanosec = now // 10**9, now % 10**9
    return stamp


_INTEGER_RANGES = {
    f'{sign}int{bits}': (0, 2**bits - 1) if sign else (-2**(bits - 1), 2**(bits - 1) - 1)
    for sign in ('', 'u') for bits in (8, 16, 32, 64)}
_INTEGER_RANGES['octet'] = (0, 255)
_FLOAT_TYPES = ('float', 'double', 'long double')
_FLOAT32_MAX = 3.4028234663852886e+38


def _show(value):
    """Write a value the way YAML most likely had it, for error messages."""
    if value is None:
        return 'null'
    if isinstance(value, bool):
        return 'true' if value else 'false'
    return repr(value) if isinstance(value, str) else str(value)


def _where(path, name):
    return f'{path}.{name}' if path else name


def _integer(value, typename, path):
    if isinstance(value, (bool, numpy.bool_)) or not isinstance(value, (int, numpy.integer)):
        raise ValueError(f'{path}: {_show(value)} is not an integer ({typename})')
    value = int(value)
    low, high = _INTEGER_RANGES[typename]
    if not low <= value <= high:
        raise ValueError(f'{path}: {value} is outside {typename} [{low}, {high}]')
    return value


def _basic(value, typename, path):
    """Check a YAML value against a rosidl basic type and return it as the field holds it."""
    if typename == 'octet':
        if isinstance(value, bytes) and len(value) == 1:
            return value
        return bytes([_integer(value, typename, path)])
    if typename in _INTEGER_RANGES:
        return _integer(value, typename, path)
    if typename in _FLOAT_TYPES:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f'{path}: {_show(value)} is not a number ({typename})')
        try:
            number = float(value)
        except OverflowError:
            raise ValueError(f'{path}: {value} is outside {typename}') from None
        if typename == 'float' and math.isfinite(number) and abs(number) > _FLOAT32_MAX:
            raise ValueError(f'{path}: {_show(value)} is outside float '
                             f'[{-_FLOAT32_MAX:.9g}, {_FLOAT32_MAX:.9g}]')
        return number
    if typename == 'boolean':
        if isinstance(value, bool):
            return value
        if isinstance(value, int) and value in (0, 1):
            return bool(value)
        raise ValueError(f'{path}: {_show(value)} is not a boolean (true or false)')
    if typename in ('char', 'wchar'):
        if isinstance(value, str) and len(value) == 1:
            return value
        raise ValueError(f'{path}: {_show(value)} is not a single character ({typename})')
    return value


def _string(value, rosidl_type, path):
    if value is None or isinstance(value, (dict, list, tuple)):
        raise ValueError(f'{path}: {_show(value)} is not a string')
    if not isinstance(value, str):
        value = str(value)    # numbers become their text, as in the real ros2
    limit = getattr(rosidl_type, 'maximum_size', None)
    if isinstance(limit, int) and len(value) > limit:
        raise ValueError(f'{path}: {_show(value)} is longer than the {limit} characters '
                         'the field allows')
    return value


def _element(item, value_type, path, expand_now):
    """Check and convert one value of a field (or of an array element) of a non-array type."""
    if isinstance(value_type, definition.BasicType):
        return _basic(item, value_type.typename, path)
    if isinstance(value_type, definition.AbstractGenericString):
        return _string(item, value_type, path)
    if isinstance(value_type, definition.NamespacedType):
        elem_class = get_interface_class('/'.join(value_type.namespaced_name()))
        if isinstance(item, elem_class):
            return item
        return set_message_fields(elem_class(), {} if item is None else item, expand_now,
                                  _path=path)
    return item


def _sequence(field, field_value, rosidl_type, path, expand_now):
    """Check the length and every item of an array or sequence value; build the field value."""
    value_type = rosidl_type.value_type
    elem_name = _type_name(value_type)
    if isinstance(field_value, (bytes, bytearray)) and elem_name in ('uint8', 'octet'):
        field_value = list(field_value)
    elif isinstance(field_value, (array.array, numpy.ndarray)):
        field_value = field_value.tolist()
    if not isinstance(field_value, (list, tuple)):
        raise ValueError(f'{path}: {_show(field_value)} is not a list of {elem_name}')
    if isinstance(rosidl_type, definition.Array) and len(field_value) != rosidl_type.size:
        raise ValueError(f'{path}: {len(field_value)} values given where {elem_name}'
                         f'[{rosidl_type.size}] needs exactly {rosidl_type.size}')
    if isinstance(rosidl_type, definition.BoundedSequence) and \
            len(field_value) > rosidl_type.maximum_size:
        raise ValueError(f'{path}: {len(field_value)} values given where {elem_name}'
                         f'[<={rosidl_type.maximum_size}] allows at most '
                         f'{rosidl_type.maximum_size}')
    items = [_element(item, value_type, f'{path}[{index}]', expand_now)
             for index, item in enumerate(field_value)]
    if isinstance(field, array.array):
        return array.array(field.typecode, items)
    if isinstance(field, numpy.ndarray):
        return numpy.array(items, dtype=field.dtype)
    return items


def set_message_fields(msg, values, expand_now=True, _path=''):
    """
    Fill a message from a dict (parsed YAML); 'now' and header 'auto' set the wall time.

    Every value is checked against its field's type: integers against the range of their type
    (uint8 .. int64), no float or string for an integer, no string for a float, lists of the
    right length. Raises TypeError or ValueError, naming the field's path
    ('frame.width: -1 is outside uint32 [0, 4294967295]'), when the values do not fit.
    """
    if not isinstance(values, dict):
        where = f'{_path}: ' if _path else ''
        raise TypeError(f"{where}Value '{values}' is expected to be a dictionary but is a "
                        f'{type(values).__name__}')
    slot_types = dict(zip(msg.get_fields_and_field_types(), msg.SLOT_TYPES))
    for name, field_value in values.items():
        if name not in slot_types:
            raise ValueError(f"'{type(msg).__name__}' has no field '{name}'")
        field = getattr(msg, name)
        rosidl_type = slot_types[name]
        path = _where(_path, name)
        if isinstance(rosidl_type, definition.AbstractNestedType):
            value = _sequence(field, field_value, rosidl_type, path, expand_now)
        elif expand_now and field_value == 'now' and _is_type(field, 'builtin_interfaces', 'Time'):
            value = _now_stamp(field)
        elif expand_now and field_value == 'auto' and _is_type(field, 'std_msgs', 'Header'):
            _now_stamp(field.stamp)
            value = field
        else:
            value = _element(field_value, rosidl_type, path, expand_now)
        setattr(msg, name, value)
    return msg


def message_from_yaml(msg_class, text):
    """
    Return (message, None) filled from a YAML mapping, or (None, error) as ros2 words it.

    The errors name what was wrong: YAML that does not parse (on one line), a value that is not
    a mapping, a field the type does not have or a value that does not fit it.
    """
    try:
        values = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        return None, f"The passed value is not valid YAML: {' '.join(str(exc).split())}"
    if values is None:
        values = {}
    if not isinstance(values, dict):
        return None, 'The passed value needs to be a dictionary in YAML format'
    try:
        return set_message_fields(msg_class(), values), None
    except (TypeError, ValueError, AttributeError, AssertionError) as exc:
        return None, f'Failed to populate field: {exc}'
