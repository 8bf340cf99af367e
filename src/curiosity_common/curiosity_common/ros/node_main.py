# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
One main() for every node of the graph: spin until Ctrl-C or SIGTERM, then stop cleanly.

The signals only set a flag that the loop polls: rclpy's own handler raises KeyboardInterrupt
wherever the main thread is, and inside a take it becomes a RuntimeError and exit code 1
(ros/joint_state_publisher#117). A bad parameter stops the node at start-up with exit code 2 and
one line naming it, never a traceback.

A node spins on rclpy's C++ EventsExecutor (rclpy.experimental) by default: the same turns
as on its SingleThreadedExecutor with a fraction of the CPU a callback costs there (the Python
executor rebuilds its wait set for every callback), which on two cores is most of the difference
between ~30 and ~44 turns/s through the graph (docs/benchmarks.md). CURIOSITY_EXECUTOR=rclpy in
the environment brings back rclpy's Python executors (SingleThreadedExecutor, or whatever the
node asks for instead), e.g. to rule the executor out when something misbehaves.

Across hosts (our LARGE_DATA profile, or CURIOSITY_TCP_RTO_MIN_MS), the loop also lowers the
minimum TCP retransmission time-out of the process's TCP sockets twice a second, as Fast DDS
opens them (curiosity_common.tcp_rto says why).

A node class may define, each optional:
    done             a threading.Event the node sets when its work is over (the curiosity node
                     after its last turn, the recorder when the run it records ended): the node
                     then stops as on Ctrl-C, drain and finish included, with exit code 0;
    drain(executor)  runs after the stop request, while the context is still valid (e.g. the
                     bridge lets a running motion abort and its result go out);
    finish()         returns a one-line account for the shutdown line ('' for none).

Destroying the node hangs for good now and then in Fast DDS 2.14's TCP transport (a
participant's TCP channel waits on a lock its own thread holds; seen at the end of a run across
two hosts on a link losing 5 % of its packets). The node's work is over by then (its data were
acknowledged in drain(), and finish() has closed what it writes): when the executor's shutdown
and the node's destruction together take more than `destroy_timeout_s`, the process says so and
exits anyway (code 0), so a stop request always ends the process. That watchdog is a Python
thread, and Fast DDS's hang holds the GIL (rclpy calls rcl_node_fini without releasing it; seen
in TCPv4Transport's destructor, make test beside another): there no Python thread runs again,
and faulthandler's timer, a C thread, ends the process 5 s later instead: every thread's stack on
stderr, exit code 1.
"""

import faulthandler
import os
import re
import signal
import sys
import threading
import time

from curiosity_common import tcp_rto
import rclpy
from rclpy.exceptions import NameValidationException, ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions

# A parameter of the wrong type or out of its range, a bad value our own code refuses, a bad
# topic, service or node name given as a parameter or a remapping.
START_UP_ERRORS = (ValueError, ParameterException, NameValidationException)


# CURIOSITY_EXECUTOR: what spins the nodes ('' = the first).
EXECUTORS = ('events', 'rclpy')


def executor_choice():
    """Return CURIOSITY_EXECUTOR's choice, one of EXECUTORS; ValueError names a bad value."""
    value = os.environ.get('CURIOSITY_EXECUTOR', '') or EXECUTORS[0]
    if value not in EXECUTORS:
        raise ValueError(f"environment variable CURIOSITY_EXECUTOR is '{value}'; expected one "
                         f"of {', '.join(EXECUTORS)} (or unset: {EXECUTORS[0]})")
    return value


def default_executor():
    """Return the executor CURIOSITY_EXECUTOR asks for: EventsExecutor, or rclpy's single one."""
    if executor_choice() == 'events':
        from rclpy.experimental.events_executor import EventsExecutor
        return EventsExecutor()
    return SingleThreadedExecutor()


def _one_line(error):
    """Return an rcl error in one line: without rcl's source locations and its stack."""
    text = ' '.join(str(error).split())
    text = re.sub(r',? at /\S+:\d+', '', text)
    return text.split(" rcl node's context")[0].strip(' ,')


def shut_down(executor, timeout_s):
    """
    Shut executor down and wait for the callbacks it still runs; True when none is left.

    rclpy 7.1's Executor.shutdown() sets its shut-down flag and then tests that same flag
    before waiting, so it never waits; a MultiThreadedExecutor's thread pool also keeps the
    callbacks it has queued. A callback that runs on after destroy_node() fails on its
    destroyed handle inside a task nobody awaits, printed at exit as "The following exception
    was never retrieved: ... cannot use Destroyable" (the bridge's action servers).
    """
    executor.shutdown(timeout_sec=timeout_s)
    pool = getattr(executor, '_executor', None)         # MultiThreadedExecutor's pool
    if pool is not None:
        pool.shutdown(wait=False, cancel_futures=True)   # drop what has not started yet
    tracker = getattr(executor, '_work_tracker', None)   # counts the callbacks running
    return tracker.wait(timeout_s) if tracker is not None else True


def _exit_unless_released(name, released, timeout_s, summary):
    if not released.wait(timeout_s):
        print(f'{name}: the executor or the middleware did not release the node within '
              f'{timeout_s:g} s of its stop; exiting anyway'
              + (f' ({summary})' if summary else ''),
              file=sys.stderr, flush=True)
        os._exit(0)


class TcpRtoLoop:
    """Looks for new TCP sockets of this process every period_s and lowers their minimum RTO."""

    def __init__(self, logger, milliseconds, period_s=0.5):
        """milliseconds: tcp_rto.rto_min_ms()'s answer (None: the kernel's, nothing to do)."""
        self.logger, self.period_s, self.next_s, self.said = logger, period_s, 0.0, False
        self.tuner = None
        if milliseconds is None:
            return
        try:
            self.tuner = tcp_rto.RtoTuner(milliseconds)
        except tcp_rto.Unsupported as error:
            logger.warning(
                f'{error.strerror}: a lost TCP packet between hosts waits 200 ms; '
                f'`sudo sysctl -w net.ipv4.tcp_rto_min_us={int(milliseconds * 1000)}` on each '
                f'host lowers it for every socket (docs/two_hosts.md)')

    def poll(self):
        """Tune what is new, at most once a period."""
        now = time.monotonic()
        if self.tuner is None or now < self.next_s:
            return
        self.next_s = now + self.period_s
        if self.tuner.tune() and not self.said:
            self.said = True
            self.logger.info(
                f'minimum TCP retransmission time-out {self.tuner.milliseconds:g} ms on this '
                f"node's TCP connections, not the kernel's 200 ms ({tcp_rto.VARIABLE}; 0 keeps "
                "the kernel's)")


def run_node(name, node_class, args=None, errors=START_UP_ERRORS, executor_for=None,
             period_s=0.1, destroy_timeout_s=10.0):
    """
    Create node_class(), spin it until asked to stop; return the process's exit code.

    executor_for(node) returns the executor to spin the node on (default: default_executor()).
    """
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except RuntimeError as error:      # rclpy's RCLError: a missing or malformed --params-file
        print(f'{name}: cannot start: {_one_line(error)}', file=sys.stderr)
        return 2
    asked_to_stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: asked_to_stop.set())
    node = executor = None
    try:
        executor_choice()           # a bad CURIOSITY_EXECUTOR stops the node before it starts
        rto_min_ms = tcp_rto.rto_min_ms()   # and so does a bad CURIOSITY_TCP_RTO_MIN_MS
        node = node_class()
        executor = executor_for(node) if executor_for is not None else default_executor()
        executor.add_node(node)
        done = getattr(node, 'done', None) or threading.Event()
        tcp = TcpRtoLoop(node.get_logger(), rto_min_ms)
        # spin_once in a loop, not spin(): spin() was seen to hang for good on SIGTERM.
        while rclpy.ok() and not asked_to_stop.is_set() and not done.is_set():
            executor.spin_once(timeout_sec=period_s)
            tcp.poll()
        if hasattr(node, 'drain'):
            node.drain(executor)
    except ExternalShutdownException:
        pass
    except errors as error:
        # A name error spans lines (the name, then a caret under the bad character).
        print(f"{name}: {' '.join(str(error).replace('^', '').split())}", file=sys.stderr)
        return 2
    finally:
        summary = ''
        if node is not None and hasattr(node, 'finish'):
            summary = node.finish()     # e.g. the recorder closes its bag: never cut short
        released = threading.Event()
        threading.Thread(target=_exit_unless_released, daemon=True, name='destroy-watchdog',
                         args=(name, released, destroy_timeout_s, summary)).start()
        # Where the hang holds the GIL, only a C thread can end the process.
        faulthandler.dump_traceback_later(destroy_timeout_s + 5.0, exit=True)
        if executor is not None:
            shut_down(executor, timeout_s=5.0)
        if node is not None:
            node.destroy_node()
            # The node is destroyed: log through the plain logger, not its rosout publisher.
            rclpy.logging.get_logger(name).info(
                f'{name} shutting down' + (f' ({summary})' if summary else ''))
        rclpy.try_shutdown()
        released.set()
        # And the interpreter's exit, where what is left (e.g. the rcl node of a node that
        # failed at start-up) is destroyed: a fault-suite `wac -p seed:=abc` once ran > 120 s
        # beside another make test, where it should have exited with code 2 at once.
        faulthandler.dump_traceback_later(destroy_timeout_s, exit=True)
    return 0
