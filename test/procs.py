# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Child-process helpers shared by the cross-process tests: wait for a log line, stop by pid."""

import re
import signal
import subprocess
import time


def wait_for_log(path, pattern, timeout):
    """Return True once the file at path matches the regex pattern, False after timeout s."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if path.exists() and re.search(pattern, path.read_text()):
            return True
        time.sleep(0.1)
    return False


def stop_processes(procs, timeout=15):
    """SIGINT every running process (Ctrl-C), kill any still there after timeout; exit codes."""
    for proc in procs:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
    codes = []
    for proc in procs:
        try:
            codes.append(proc.wait(timeout=timeout))
        except subprocess.TimeoutExpired:
            proc.kill()
            codes.append(proc.wait())
    return codes
