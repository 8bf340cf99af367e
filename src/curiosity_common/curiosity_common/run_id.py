# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The id of a run, which names its bag folder: '<UTC time>_<preset>_s<seed>'.

It is decided once, by whoever starts the run (the experiment runner, or the curiosity node when
started by hand), and travels with the run's RunInfo message to the recorder.
"""

import datetime
import re

_UNSAFE = re.compile(r'[^A-Za-z0-9_.-]+')


def utc_now():
    """Return the current UTC time (timezone-aware)."""
    return datetime.datetime.now(datetime.timezone.utc)


def make_run_id(preset, seed, when=None):
    """Return '<UTC time>_<preset>_s<seed>', e.g. 20261214T041500Z_experiment2_s0."""
    when = when or utc_now()
    stamp = when.astimezone(datetime.timezone.utc).strftime('%Y%m%dT%H%M%SZ')
    return f'{stamp}_{_UNSAFE.sub("-", str(preset))}_s{int(seed)}'


def check_run_id(run_id):
    """Return run_id if it can name a bag folder; raise ValueError naming the problem."""
    if not run_id or run_id in ('.', '..') or _UNSAFE.search(run_id):
        raise ValueError(f"run id '{run_id}' may hold only letters, digits, '_', '.' and '-'")
    return run_id
