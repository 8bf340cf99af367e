# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Make the Anki SDK (cozmo 1.4.10) run on Python 3.10+ without editing the installed package.

The SDK passes ``loop=`` to asyncio.sleep, wait, wait_for and gather (and could to the
synchronisation primitives), an argument Python 3.10 removed: connecting fails with
``gather() got an unexpected keyword argument 'loop'``. Since 3.10 these functions use the
running loop anyway, so dropping the argument keeps the SDK's meaning. Rather than patching the
process-wide asyncio module, each SDK module's own ``asyncio`` name is pointed at a proxy whose
functions drop ``loop=``; all else is the real asyncio.
"""

import asyncio
import functools
import sys
import types

# asyncio callables whose `loop` parameter Python 3.10 removed and the SDK may pass.
LOOP_FREE = ('sleep', 'wait', 'wait_for', 'gather', 'shield', 'as_completed', 'Queue', 'Event',
             'Lock', 'Condition', 'Semaphore', 'BoundedSemaphore', 'open_connection',
             'start_server')


def _drop_loop(function):
    @functools.wraps(function)
    def wrapper(*args, loop=None, **kwargs):
        return function(*args, **kwargs)
    return wrapper


class _LoopFreeAsyncio(types.ModuleType):
    """Looks like asyncio; its LOOP_FREE callables accept and ignore `loop=`."""

    def __init__(self):
        super().__init__('asyncio')
        for name in LOOP_FREE:
            setattr(self, name, _drop_loop(getattr(asyncio, name)))

    def __getattr__(self, name):
        return getattr(asyncio, name)


LOOP_FREE_ASYNCIO = _LoopFreeAsyncio()


def install():
    """Import the SDK and point its modules' `asyncio` at the proxy; return the cozmo module."""
    import cozmo  # noqa: F401 (imports the SDK's submodules)
    for name, module in list(sys.modules.items()):
        if (name == 'cozmo' or name.startswith('cozmo.')) and \
                getattr(module, 'asyncio', None) is asyncio:
            module.asyncio = LOOP_FREE_ASYNCIO
    return sys.modules['cozmo']
