# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Local model files: checks that name the parameter, the path and the files expected there.

Nothing here reaches a model hub. Every back-end that needs weights takes a local path and calls
one of these checks before loading, so that a missing or wrong checkpoint is one clear error.
"""

import os


class CheckpointError(ValueError):
    """A model path that is missing, empty or holds files of the wrong kind."""

    def __init__(self, parameter, path, expected, reason):
        """Build the message from the parameter name, the path, what is expected and why."""
        self.parameter = parameter
        self.path = path
        self.expected = expected
        super().__init__(
            f"parameter '{parameter}' is '{path}': {reason}; expected there: {expected}")


def require_file(parameter, path, expected):
    """Return ``path`` when it names a readable file, else raise CheckpointError."""
    if not path:
        raise CheckpointError(parameter, path, expected, 'no path given')
    if os.path.isdir(path):
        raise CheckpointError(parameter, path, expected, 'is a folder, not a file')
    if not os.path.isfile(path):
        raise CheckpointError(parameter, path, expected, 'no such file')
    if os.path.getsize(path) == 0:
        raise CheckpointError(parameter, path, expected, 'the file is empty')
    return path


def require_folder(parameter, path, required, any_of=()):
    """
    Return ``path`` when it is a folder holding every file of ``required``.

    ``any_of`` lists alternatives of which at least one must be there (e.g. the weights as
    model.safetensors or pytorch_model.bin).
    """
    expected = ' + '.join(list(required) + ([' or '.join(any_of)] if any_of else []))
    if not path:
        raise CheckpointError(parameter, path, expected, 'no path given')
    if not os.path.isdir(path):
        reason = 'is a file, not a folder' if os.path.exists(path) else 'no such folder'
        raise CheckpointError(parameter, path, expected, reason)
    missing = [name for name in required if not os.path.isfile(os.path.join(path, name))]
    if any_of and not any(os.path.isfile(os.path.join(path, name)) for name in any_of):
        missing.append(' or '.join(any_of))
    if missing:
        raise CheckpointError(parameter, path, expected, 'missing ' + ', '.join(missing))
    return path
