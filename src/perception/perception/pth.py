# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A PyTorch state dict file (.pth) read into numpy arrays, without torch.

Why: the default embedder's weights ship as a `torch.save` file, and the default path should
not need torch (gigabytes of install) to read 4.7 M floats. Both formats `torch.save` writes
are read: the zip archive (torch >= 1.6) and the legacy stream of pickles (the bundled
EfficientNet-Lite0 file is one).

A pickle may call anything it names, so the unpickler here resolves only what a state dict of
plain tensors holds (an OrderedDict, torch's tensor-rebuild functions, the typed storages) to
harmless stand-ins of its own and refuses every other name. The data of a storage is never
executed, only viewed as numbers.
"""

import collections
import io
import pickle
import struct
import zipfile

import numpy as np

# torch's typed storages and their element types (little-endian; a big-endian zip says so).
STORAGE_DTYPES = {
    'FloatStorage': 'f4', 'DoubleStorage': 'f8', 'HalfStorage': 'f2', 'LongStorage': 'i8',
    'IntStorage': 'i4', 'ShortStorage': 'i2', 'CharStorage': 'i1', 'ByteStorage': 'u1',
    'BoolStorage': '?',
}
LEGACY_MAGIC = 0x1950a86a20f9469cfc6c      # first pickle of a legacy torch.save stream
LEGACY_PROTOCOL = 1001


class PthError(ValueError):
    """The file is not a state dict of plain tensors that this reader understands."""


class _Storage:
    """Where a storage's numbers are: its key in the file, element type and length."""

    def __init__(self, key, dtype, numel):
        self.key, self.dtype, self.numel = key, dtype, numel
        self.data = None            # the 1-d numpy array, once read


class _TensorRef:
    """A tensor of the pickle, before its storage is read (legacy files store data last)."""

    def __init__(self, storage, offset, size, stride):
        self.storage, self.offset = storage, int(offset)
        self.size, self.stride = tuple(int(s) for s in size), tuple(int(s) for s in stride)

    def array(self):
        data = self.storage.data
        if data is None:
            raise PthError(f'storage {self.storage.key} has no data in the file')
        # The last element the view reaches must lie inside the storage.
        reach = self.offset + sum((n - 1) * s for n, s in zip(self.size, self.stride)
                                  if n > 0)
        if self.offset < 0 or min(self.stride, default=0) < 0 or (
                0 not in self.size and reach >= len(data)):
            raise PthError(f'a tensor reaches past its storage {self.storage.key}')
        item = data.itemsize
        view = np.lib.stride_tricks.as_strided(
            data[self.offset:], shape=self.size, strides=[s * item for s in self.stride])
        return np.array(view)       # a contiguous copy, independent of the file's buffer


class _StorageType:
    """Stands for torch.FloatStorage and friends, which the pickle names by GLOBAL."""

    def __init__(self, name):
        self.name, self.dtype = name, STORAGE_DTYPES[name]


def _rebuild_tensor(storage, offset, size, stride, requires_grad=False, hooks=None,
                    metadata=None):
    if not isinstance(storage, _Storage):
        raise PthError('a tensor without a storage')
    return _TensorRef(storage, offset, size, stride)


def _rebuild_parameter(data, requires_grad=False, hooks=None):
    if not isinstance(data, _TensorRef):
        raise PthError('a parameter that is not a tensor')
    return data


class _Unpickler(pickle.Unpickler):
    """Resolves only the names of a plain-tensor state dict; storages become _Storage."""

    SAFE = {
        ('collections', 'OrderedDict'): collections.OrderedDict,
        ('torch._utils', '_rebuild_tensor_v2'): _rebuild_tensor,
        ('torch._utils', '_rebuild_parameter'): _rebuild_parameter,
    }

    def __init__(self, file, byteorder='<'):
        super().__init__(file)
        self.byteorder = byteorder
        self.storages = {}

    def find_class(self, module, name):
        if (module, name) in self.SAFE:
            return self.SAFE[(module, name)]
        if module == 'torch' and name in STORAGE_DTYPES:
            return _StorageType(name)
        raise PthError(f'the pickle names {module}.{name}, which a state dict of tensors '
                       'does not hold (refused)')

    def persistent_load(self, pid):
        # ('storage', type, key, location, numel) and, in legacy files, a view's metadata.
        if not (isinstance(pid, tuple) and len(pid) in (5, 6) and pid[0] == 'storage'
                and isinstance(pid[1], _StorageType)):
            raise PthError(f'unexpected persistent id {str(pid)[:80]}')
        if len(pid) == 6 and pid[5] is not None:
            raise PthError('storage views (torch < 0.4 files) are not supported')
        key, numel = str(pid[2]), int(pid[4])
        storage = self.storages.get(key)
        if storage is None:
            dtype = np.dtype(self.byteorder + pid[1].dtype)
            storage = self.storages[key] = _Storage(key, dtype, numel)
        return storage


def _tensors(obj):
    """Return {name: array} of a loaded state dict, or raise PthError."""
    if not isinstance(obj, dict):
        raise PthError(f'the file holds a {type(obj).__name__}, not a state dict')
    out = {}
    for name, value in obj.items():
        if not isinstance(name, str) or not isinstance(value, _TensorRef):
            raise PthError(f'entry {str(name)[:60]!r} is not a named tensor')
        out[name] = value.array()
    return out


def _read_zip(archive):
    pickles = [n for n in archive.namelist() if n.endswith('data.pkl')]
    if len(pickles) != 1:
        raise PthError('a zip without exactly one data.pkl: not a torch.save file')
    prefix = pickles[0][:-len('data.pkl')]
    order = '<'
    if prefix + 'byteorder' in archive.namelist():
        order = '>' if archive.read(prefix + 'byteorder').strip() == b'big' else '<'
    unpickler = _Unpickler(io.BytesIO(archive.read(pickles[0])), order)
    obj = unpickler.load()
    for key, storage in unpickler.storages.items():
        try:
            raw = archive.read(f'{prefix}data/{key}')
        except KeyError:
            raise PthError(f'storage {key} is missing from the archive') from None
        if len(raw) < storage.numel * storage.dtype.itemsize:
            raise PthError(f'storage {key} is truncated')
        storage.data = np.frombuffer(raw, storage.dtype, storage.numel)
    return _tensors(obj)


def _read_legacy(stream):
    try:
        magic, protocol, sys_info = (_Unpickler(stream).load() for _ in range(3))
    except (pickle.UnpicklingError, EOFError, PthError) as error:
        raise PthError(f'not a torch.save file ({error})') from None
    if magic != LEGACY_MAGIC or protocol != LEGACY_PROTOCOL:
        raise PthError('not a torch.save file (wrong magic number)')
    if not (isinstance(sys_info, dict) and sys_info.get('little_endian', True)):
        raise PthError('a big-endian legacy file is not supported')
    unpickler = _Unpickler(stream)
    obj = unpickler.load()
    keys = _Unpickler(stream).load()
    if not isinstance(keys, list):
        raise PthError('the list of storages is missing')
    for key in keys:
        storage = unpickler.storages.get(str(key))
        head = stream.read(8)
        if storage is None or len(head) != 8:
            raise PthError(f'storage {key} is missing or truncated')
        numel = struct.unpack('<q', head)[0]
        raw = stream.read(numel * storage.dtype.itemsize)
        if numel != storage.numel or len(raw) != numel * storage.dtype.itemsize:
            raise PthError(f'storage {key} is truncated')
        storage.data = np.frombuffer(raw, storage.dtype, numel)
    return _tensors(obj)


def read_state_dict(path):
    """Return {name: numpy array} of the tensors in the torch.save file at ``path``."""
    try:
        if zipfile.is_zipfile(path):
            with zipfile.ZipFile(path) as archive:
                return _read_zip(archive)
        with open(path, 'rb') as stream:
            return _read_legacy(stream)
    except PthError:
        raise
    except (pickle.UnpicklingError, EOFError, zipfile.BadZipFile, struct.error, ValueError,
            TypeError, AttributeError, IndexError, KeyError) as error:
        raise PthError(f'unreadable ({type(error).__name__}: {str(error)[:120]})') from None
