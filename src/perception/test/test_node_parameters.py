# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The node's `positional_features` and `nothing_seen` parameters, in a process of its own.

The node runs on the DDS domain the test run was given (CURIOSITY_TEST_DOMAIN_ID, else
ROS_DOMAIN_ID when it is not the users' 0), kept on this host.
"""

import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

PACKAGE = pathlib.Path(__file__).resolve().parents[1]
UP_TIMEOUT_S = 30.0


def _domain_id():
    explicit = os.environ.get('CURIOSITY_TEST_DOMAIN_ID')
    if explicit:
        return explicit
    current = os.environ.get('ROS_DOMAIN_ID', '0')
    return current if current != '0' else str(100 + os.getpid() % 100)


def _env():
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               ROS_STATIC_PEERS='127.0.0.1', ROS_DOMAIN_ID=_domain_id(), PYTHONUNBUFFERED='1')
    return env


def _node(*parameters, **kwargs):
    args = [sys.executable, '-m', 'perception.node', '--ros-args']
    for parameter in parameters:
        args += ['-p', parameter]
    return subprocess.Popen(args, cwd=PACKAGE, env=_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, **kwargs)


@pytest.mark.parametrize('parameter,message', [
    ('nothing_seen:=blank', "perception: parameter 'nothing_seen' is 'blank'; expected one of "
                            "('paper', 'embed_frame')"),
    ('nothing_seen:=embed_frame', "parameter 'nothing_seen' is 'embed_frame' but embedder "
                                  "'presence'"),
    ('positional_features:=maybe', 'positional_features'),
    ('efficientnet_runtime:=tf', "perception: parameter 'efficientnet_runtime' is 'tf'; "
                                 "expected one of ('onnx', 'torch')"),
    ('onnx_threads:=-1', 'onnx_threads'),
    ('view_layout:=true', "parameter 'view_layout' is true but embedder 'presence'"),
    ('positional_weight:=20.0', "parameter 'positional_weight' is 20.0 but the vectors have no "
                                'positional features'),
    ('positional_weight:=0.5', 'positional_weight'),
])
def test_a_bad_value_stops_the_node_with_exit_code_2(parameter, message):
    proc = _node('embedder:=presence', parameter)
    try:
        out, _ = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 2, out
    assert message in out and 'Traceback' not in out, out


def test_the_start_up_line_reports_both_options():
    proc = _node('embedder:=presence', 'positional_features:=true', 'positional_weight:=20.0')
    lines = []
    try:
        deadline = time.monotonic() + UP_TIMEOUT_S
        while time.monotonic() < deadline:
            line = proc.stdout.readline()       # blocks until the node writes, or exits
            if not line:
                break
            lines.append(line)
            if 'perception up' in line:
                break
        up = [line for line in lines if 'perception up' in line]
        assert up, ''.join(lines)
        assert "embedder 'presence' (8-d), positional features on (x 20), nothing seen " \
            "'paper', view layout off" in up[0], up[0]
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=20)
        assert proc.returncode == 0, ''.join(lines) + out
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
