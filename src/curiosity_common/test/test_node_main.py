# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""run_node: the executor it spins on; its shutdown, where no callback outlives the executor."""

import os
import subprocess
import sys
import threading
import time

from curiosity_common.ros.node_main import default_executor, executor_choice, shut_down
from curiosity_common.tcp_rto import RtoTuner, Unsupported
import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import MultiThreadedExecutor


def test_shut_down_waits_for_the_callback_in_flight_and_drops_the_queued_ones():
    context = Context()
    rclpy.init(context=context)
    try:
        node = rclpy.create_node('shut_down_test', context=context)
        started, finished, calls = threading.Event(), threading.Event(), []

        def slow():
            calls.append(time.monotonic())
            started.set()
            time.sleep(0.5)
            finished.set()

        node.create_timer(0.01, slow)
        executor = MultiThreadedExecutor(num_threads=2, context=context)
        executor.add_node(node)
        deadline = time.monotonic() + 10
        while not started.is_set() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert started.is_set()
        # rclpy's own shutdown() returns at once, with the callback still running.
        assert shut_down(executor, timeout_s=5.0)
        assert finished.is_set()
        count = len(calls)
        time.sleep(0.2)
        assert len(calls) == count          # nothing queued ran after it
        node.destroy_node()
    finally:
        context.try_shutdown()


def _run_node_script(tmp_path, body, run, env=None):
    """Run a script of imports, body (a node class) and `raise SystemExit(run)`; its result."""
    script = tmp_path / 'node.py'
    script.write_text('import atexit, ctypes, threading\n'
                      'from rclpy.node import Node\n'
                      'from curiosity_common.ros.node_main import run_node\n'
                      + body + f'raise SystemExit({run})\n')
    return subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          timeout=60, env=env)


def test_a_node_whose_destruction_hangs_exits_anyway_and_says_so(tmp_path):
    # As Fast DDS's TCP transport does now and then: destroy_node() never returns.
    started = time.monotonic()
    out = _run_node_script(
        tmp_path,
        'class Hanging(Node):\n'
        '    def __init__(self):\n'
        "        super().__init__('hanging')\n"
        '        self.done = threading.Event()\n'
        '        self.done.set()\n'
        '    def finish(self):\n'
        "        return '3 turns'\n"
        '    def destroy_node(self):\n'
        '        threading.Event().wait()\n',
        "run_node('hanging', Hanging, destroy_timeout_s=1.0)")
    assert out.returncode == 0, out.stderr
    assert ('hanging: the executor or the middleware did not release the node within 1 s of '
            'its stop; exiting anyway (3 turns)') in out.stderr
    assert time.monotonic() - started < 50


def test_a_destruction_that_hangs_holding_the_gil_still_ends_the_process(tmp_path):
    # Fast DDS's TCP transport hangs inside rcl_node_fini, which rclpy calls holding the GIL:
    # no Python thread runs again. ctypes.PyDLL calls libc's pause() the same way.
    started = time.monotonic()
    out = _run_node_script(
        tmp_path,
        'class Holding(Node):\n'
        '    def __init__(self):\n'
        "        super().__init__('holding')\n"
        '        self.done = threading.Event()\n'
        '        self.done.set()\n'
        '    def destroy_node(self):\n'
        '        ctypes.PyDLL(None).pause()\n',
        "run_node('holding', Holding, destroy_timeout_s=1.0)")
    assert out.returncode == 1, out.stderr
    assert 'Timeout (0:00:06)!' in out.stderr and 'in destroy_node' in out.stderr, out.stderr
    assert time.monotonic() - started < 50


def test_a_hang_at_the_interpreters_exit_still_ends_the_process(tmp_path):
    out = _run_node_script(
        tmp_path,
        'class Bad(Node):\n'
        '    def __init__(self):\n'
        "        super().__init__('bad')\n"
        "        raise ValueError('parameter x is bad')\n"
        'atexit.register(lambda: ctypes.PyDLL(None).pause())\n',
        "run_node('bad', Bad, destroy_timeout_s=1.0)")
    assert 'bad: parameter x is bad' in out.stderr
    assert out.returncode == 1 and 'Timeout (0:00:01)!' in out.stderr, out.stderr


def test_the_executor_is_rclpys_events_executor_unless_the_environment_asks_otherwise(
        monkeypatch):
    from rclpy.executors import SingleThreadedExecutor
    monkeypatch.delenv('CURIOSITY_EXECUTOR', raising=False)
    assert executor_choice() == 'events'
    monkeypatch.setenv('CURIOSITY_EXECUTOR', '')
    assert executor_choice() == 'events'
    monkeypatch.setenv('CURIOSITY_EXECUTOR', 'rclpy')
    assert executor_choice() == 'rclpy'
    rclpy.init()
    try:
        assert isinstance(default_executor(), SingleThreadedExecutor)
        monkeypatch.setenv('CURIOSITY_EXECUTOR', 'events')
        executor = default_executor()
        assert type(executor).__name__ == 'EventsExecutor'
        executor.shutdown()
    finally:
        rclpy.try_shutdown()
    monkeypatch.setenv('CURIOSITY_EXECUTOR', 'fast')
    with pytest.raises(ValueError, match="CURIOSITY_EXECUTOR is 'fast'; expected one of "
                                         'events, rclpy'):
        executor_choice()


@pytest.mark.parametrize('variable, value, line', [
    ('CURIOSITY_EXECUTOR', 'threads', 'never: environment variable CURIOSITY_EXECUTOR is '
                                      "'threads'; expected one of events, rclpy (or unset: "
                                      'events)'),
    ('CURIOSITY_TCP_RTO_MIN_MS', '1000', 'never: environment variable CURIOSITY_TCP_RTO_MIN_MS '
                                         "is '1000'; expected a time in ms from 5 to 200, or 0 "
                                         "for the kernel's")])
def test_a_bad_environment_variable_stops_the_node_with_exit_code_2_and_one_line(
        tmp_path, variable, value, line):
    out = _run_node_script(
        tmp_path, 'class Never(Node):\n'
                  '    def __init__(self):\n'
                  "        raise AssertionError('the node must not be made')\n",
        "run_node('never', Never)", env={**os.environ, variable: value})
    assert out.returncode == 2, out.stderr
    assert out.stderr.strip() == line


def test_a_node_lowers_the_minimum_tcp_retransmission_time_out_of_its_sockets(tmp_path):
    try:
        RtoTuner(20.0)
    except Unsupported as error:
        pytest.skip(f'{error.strerror} (this kernel: {os.uname().release})')
    out = _run_node_script(
        tmp_path, 'import socket\n'
                  'class Listens(Node):\n'
                  '    def __init__(self):\n'
                  "        super().__init__('listens')\n"
                  "        self.sock = socket.create_server(('127.0.0.1', 0))\n"
                  '        self.done = threading.Event()\n'
                  '        self.create_timer(0.1, self.look)\n'
                  '    def look(self):\n'
                  '        value = self.sock.getsockopt(socket.IPPROTO_TCP, 45)\n'
                  '        if value == 20000:\n'
                  "            print('set', value, flush=True)\n"
                  '            self.done.set()\n',
        "run_node('listens', Listens)", env={**os.environ, 'CURIOSITY_TCP_RTO_MIN_MS': '20'})
    assert out.returncode == 0, out.stderr
    assert 'set 20000' in out.stdout
    assert ("minimum TCP retransmission time-out 20 ms on this node's TCP connections, not the "
            "kernel's 200 ms (CURIOSITY_TCP_RTO_MIN_MS; 0 keeps the kernel's)") in out.stderr
