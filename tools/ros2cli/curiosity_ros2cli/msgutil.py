# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Interface classes from 'pkg/msg/Name' strings, messages to YAML and YAML to messages."""

import array
import importlib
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


def _abbreviate_array(value, field_type):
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
            return _abbreviate_array(value, field_type)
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


def to_yaml(data, flow_style=False):
    """Dump plain data as YAML the way rosidl_runtime_py's message_to_yaml does."""
    return yaml.dump(data, allow_unicode=True, width=sys.maxsize, default_flow_style=flow_style,
                     sort_keys=False)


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


def set_message_fields(msg, values, expand_now=True):
    """
    Fill a message from a dict (parsed YAML); 'now' and header 'auto' set the wall time.

    Raises TypeError or ValueError when the values do not fit the message.
    """
    if not isinstance(values, dict):
        raise TypeError(f"Value '{values}' is expected to be a dictionary but is a "
                        f'{type(values).__name__}')
    slot_types = dict(zip(msg.get_fields_and_field_types(), msg.SLOT_TYPES))
    for name, field_value in values.items():
        if name not in slot_types:
            raise ValueError(f"'{type(msg).__name__}' has no field '{name}'")
        field = getattr(msg, name)
        rosidl_type = slot_types[name]
        if isinstance(field, array.array):
            value = array.array(field.typecode, field_value)
        elif isinstance(field, numpy.ndarray):
            value = numpy.array(field_value, dtype=field.dtype)
        elif expand_now and field_value == 'now' and _is_type(field, 'builtin_interfaces', 'Time'):
            value = _now_stamp(field)
        elif expand_now and field_value == 'auto' and _is_type(field, 'std_msgs', 'Header'):
            _now_stamp(field.stamp)
            value = field
        elif hasattr(field, 'get_fields_and_field_types'):
            value = type(field)()
            set_message_fields(value, field_value or {}, expand_now)
        elif isinstance(field_value, type(field)):
            value = field_value
        else:
            value = type(field)(field_value)
        value_type = getattr(rosidl_type, 'value_type', None)
        if isinstance(value_type, definition.NamespacedType):
            elem_class = get_interface_class('/'.join(value_type.namespaced_name()))
            elems = []
            for item in value:
                if not isinstance(item, elem_class):
                    submsg = elem_class()
                    set_message_fields(submsg, item, expand_now)
                    item = submsg
                elems.append(item)
            value = elems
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
