# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Publish or take raw CDR of a message type that has no generated typesupport in this process.

rclpy 7.1 (Jazzy) has no dynamic-type API, and rmw_fastrtps_cpp refuses the
rosidl_dynamic_typesupport handle for publishers. A publisher of serialized data still needs a
rosidl_message_type_support_t, though only for what it describes: the DDS type name, the
introspection members Fast DDS builds its TypeObject from, and the RIHS01 type hash. This
module builds that handle in memory with ctypes from a rosbags type definition (the schema a
bag stores), so `publish(bytes)` and raw subscriptions work; the (de)serialize callbacks are
never called on that path and refuse if they ever are.
"""

import ctypes
import ctypes.util

from rosbags.typesys.base import Nodetype

# rosidl_typesupport_introspection_c field type ids (field_types.h); 'char' is uint8 in ROS 2.
TYPE_IDS = {
    'float32': 1, 'float64': 2, 'bool': 6, 'byte': 7, 'octet': 7, 'char': 8, 'uint8': 8,
    'int8': 9, 'uint16': 10, 'int16': 11, 'uint32': 12, 'int32': 13, 'uint64': 14,
    'int64': 15, 'string': 16, 'wstring': 17}
MESSAGE_TYPE_ID = 18
UNBOUNDED_TYPE = 0x00


class _TypeSupport(ctypes.Structure):
    pass


_HANDLE_FUNC = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_void_p, ctypes.c_char_p)
_GETTER = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_void_p)
_TypeSupport._fields_ = [
    ('typesupport_identifier', ctypes.c_void_p), ('data', ctypes.c_void_p),
    ('func', _HANDLE_FUNC), ('get_type_hash_func', _GETTER),
    ('get_type_description_func', _GETTER), ('get_type_description_sources_func', _GETTER)]


class _Member(ctypes.Structure):
    _fields_ = [
        ('name_', ctypes.c_char_p), ('type_id_', ctypes.c_uint8),
        ('string_upper_bound_', ctypes.c_size_t), ('members_', ctypes.POINTER(_TypeSupport)),
        ('is_key_', ctypes.c_bool), ('is_array_', ctypes.c_bool),
        ('array_size_', ctypes.c_size_t), ('is_upper_bound_', ctypes.c_bool),
        ('offset_', ctypes.c_uint32), ('default_value_', ctypes.c_void_p),
        ('size_function', ctypes.c_void_p), ('get_const_function', ctypes.c_void_p),
        ('get_function', ctypes.c_void_p), ('fetch_function', ctypes.c_void_p),
        ('assign_function', ctypes.c_void_p), ('resize_function', ctypes.c_void_p)]


class _Members(ctypes.Structure):
    _fields_ = [
        ('message_namespace_', ctypes.c_char_p), ('message_name_', ctypes.c_char_p),
        ('member_count_', ctypes.c_uint32), ('size_of_', ctypes.c_size_t),
        ('has_any_key_member_', ctypes.c_bool), ('members_', ctypes.POINTER(_Member)),
        ('init_function', ctypes.c_void_p), ('fini_function', ctypes.c_void_p)]


_SERIALIZE = ctypes.CFUNCTYPE(ctypes.c_bool, ctypes.c_void_p, ctypes.c_void_p)
_SIZE = ctypes.CFUNCTYPE(ctypes.c_uint32, ctypes.c_void_p)
_MAX_SIZE = ctypes.CFUNCTYPE(ctypes.c_size_t, ctypes.POINTER(ctypes.c_char))


class _Callbacks(ctypes.Structure):
    _fields_ = [
        ('message_namespace_', ctypes.c_char_p), ('message_name_', ctypes.c_char_p),
        ('cdr_serialize', _SERIALIZE), ('cdr_deserialize', _SERIALIZE),
        ('get_serialized_size', _SIZE), ('max_serialized_size', _MAX_SIZE),
        ('key_callbacks', ctypes.c_void_p)]


class _String(ctypes.Structure):
    _fields_ = [('data', ctypes.c_char_p), ('size', ctypes.c_size_t),
                ('capacity', ctypes.c_size_t)]


class _Sequence(ctypes.Structure):
    _fields_ = [('data', ctypes.c_void_p), ('size', ctypes.c_size_t),
                ('capacity', ctypes.c_size_t)]


class _IndividualDescription(ctypes.Structure):
    _fields_ = [('type_name', _String), ('fields', _Sequence)]


class _Description(ctypes.Structure):
    _fields_ = [('type_description', _IndividualDescription),
                ('referenced_type_descriptions', _Sequence)]


class _Hash(ctypes.Structure):
    _fields_ = [('version', ctypes.c_uint8), ('value', ctypes.c_uint8 * 32)]


def _identifier(library, symbol):
    """Address of a typesupport identifier string (rmw compares some by pointer)."""
    lib = ctypes.CDLL(ctypes.util.find_library(library) or f'lib{library}.so')
    return ctypes.c_void_p.in_dll(lib, symbol).value


class UnavailableType(Exception):
    """The type cannot be described (its definition or a dependency is missing)."""


class _Builder:
    """Builds and keeps alive the C structures of one type and its nested types."""

    def __init__(self, store):
        self.store = store
        self.keep = []
        self.intro_id = _identifier('rosidl_typesupport_introspection_c',
                                    'rosidl_typesupport_introspection_c__identifier')
        self.fastrtps_id = _identifier('rosidl_typesupport_fastrtps_c',
                                       'rosidl_typesupport_fastrtps_c__identifier')
        self.intro = {}
        get_handle = ctypes.CDLL(ctypes.util.find_library('rosidl_runtime_c') or
                                 'librosidl_runtime_c.so').get_message_typesupport_handle_function
        self.same_handle = ctypes.cast(get_handle, _HANDLE_FUNC)
        self.hash_getter = _GETTER(self._hash_of)
        self.description_getter = _GETTER(self._description_of)
        self.sources_getter = _GETTER(self._sources_of)
        self.empty = _Sequence()
        self.hashes = {}
        self.descriptions = {}

    def _hash_of(self, handle):
        return ctypes.addressof(self.hashes[handle])

    def _description_of(self, handle):
        return ctypes.addressof(self.descriptions[handle])

    def _sources_of(self, handle):
        return ctypes.addressof(self.empty)

    def _c_string(self, text):
        buf = ctypes.create_string_buffer(text.encode())
        self.keep.append(buf)
        return buf

    def _register(self, handle, type_name):
        address = ctypes.addressof(handle)
        digest = self.store.hash_rihs01(type_name)
        value = bytes.fromhex(digest.split('_', 1)[1])
        self.hashes[address] = _Hash(1, (ctypes.c_uint8 * 32)(*value))
        name = self._c_string(type_name)
        self.descriptions[address] = _Description(_IndividualDescription(
            _String(ctypes.cast(name, ctypes.c_char_p), len(type_name), len(type_name) + 1),
            _Sequence()), _Sequence())
        handle.get_type_hash_func = self.hash_getter
        handle.get_type_description_func = self.description_getter
        handle.get_type_description_sources_func = self.sources_getter

    def introspection(self, type_name):
        """Return the introspection_c handle of a type (nested types included)."""
        if type_name in self.intro:
            return self.intro[type_name]
        if type_name not in self.store.fielddefs:
            raise UnavailableType(f"no definition of '{type_name}'")
        _, fields = self.store.fielddefs[type_name]
        pkg, kind, name = type_name.split('/')
        members = (_Member * max(1, len(fields)))()
        for index, (field_name, desc) in enumerate(fields):
            member = members[index]
            member.name_ = self._c_string(field_name).value
            kind_, payload = desc
            if kind_ in (Nodetype.ARRAY, Nodetype.SEQUENCE):
                member.is_array_ = True
                member.array_size_ = payload[1]
                member.is_upper_bound_ = kind_ == Nodetype.SEQUENCE and payload[1] > 0
                kind_, payload = payload[0]
            if kind_ == Nodetype.BASE:
                base, bound = payload
                if base not in TYPE_IDS:
                    raise UnavailableType(f"field '{field_name}' has the unknown type '{base}'")
                member.type_id_ = TYPE_IDS[base]
                member.string_upper_bound_ = bound
            else:
                member.type_id_ = MESSAGE_TYPE_ID
                member.members_ = ctypes.pointer(self.introspection(payload))
        info = _Members(self._c_string(f'{pkg}__{kind}').value, self._c_string(name).value,
                        len(fields), 0, False, members)
        handle = _TypeSupport(self.intro_id, ctypes.addressof(info), self.same_handle)
        self._register(handle, type_name)
        self.keep += [members, info, handle]
        self.intro[type_name] = handle
        return handle


def _refuse(*_):
    return False


def _no_size(*_):
    return 0


def _max_size(bounds_info):
    bounds_info[0] = bytes([UNBOUNDED_TYPE])
    return 0


_BUILDERS = {}


def raw_message_class(store, type_name):
    """
    Return a class rclpy accepts as the type of a raw publisher or subscription.

    Only `publish(bytes)` and `create_subscription(..., raw=True)` work with it.
    Raises UnavailableType when the type or a dependency is not defined in `store`.
    """
    builder = _BUILDERS.setdefault(id(store), _Builder(store))
    intro = builder.introspection(type_name)
    pkg, kind, name = type_name.split('/')
    callbacks = _Callbacks(builder._c_string(f'{pkg}::{kind}').value,
                           builder._c_string(name).value, _SERIALIZE(_refuse),
                           _SERIALIZE(_refuse), _SIZE(_no_size), _MAX_SIZE(_max_size), None)
    top = _TypeSupport(builder.fastrtps_id, ctypes.addressof(callbacks))
    identifiers = {b'rosidl_typesupport_fastrtps_c': ctypes.addressof(top),
                   b'rosidl_typesupport_introspection_c': ctypes.addressof(intro)}

    def dispatch(_handle, identifier):
        return identifiers.get(identifier)

    top.func = _HANDLE_FUNC(dispatch)
    builder._register(top, type_name)
    builder.keep += [callbacks, top, top.func, dispatch]
    capsule_new = ctypes.pythonapi.PyCapsule_New
    capsule_new.restype = ctypes.py_object
    capsule_new.argtypes = (ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p)
    capsule = capsule_new(ctypes.addressof(top), None, None)

    def unsupported(*_):
        raise TypeError(f"'{type_name}' has no typesupport here: publish bytes only")

    meta = type(f'Metaclass_{name}', (type,), {
        '_TYPE_SUPPORT': capsule, '_CREATE_ROS_MESSAGE': unsupported,
        '_CONVERT_FROM_PY': unsupported, '_CONVERT_TO_PY': unsupported,
        '_DESTROY_ROS_MESSAGE': unsupported,
        '__import_type_support__': classmethod(lambda cls: None)})
    return meta(name, (), {'__slots__': (), '__module__': f'{pkg}.{kind}',
                           '_raw_type_name': type_name})
