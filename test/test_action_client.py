# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
curiosity_common's ActionClient: a request sent from a thread other than the executor's completes.

rclpy's own ActionClient records a request's sequence number only after sending it; a response
handled in between is dropped and the future never completes (ros2/rclpy#1123). The test makes
that window wide: the client's handle sleeps after each send, while an executor in another
thread spins the server and the client, as the curiosity node's turn loop and main thread do.
"""

import threading
import time

from curiosity_common.ros.action_client import ActionClient
from curiosity_msgs.action import Recentre
import pytest
import rclpy
from rclpy.action import ActionClient as RclpyActionClient, ActionServer
from rclpy.executors import MultiThreadedExecutor

WINDOW_S = 1.0          # wide, so even a loaded machine takes the response inside it


class SlowSends:
    """The client's rcl handle, pausing after each request it sends."""

    def __init__(self, handle):
        self._handle = handle

    def __getattr__(self, name):
        attribute = getattr(self._handle, name)
        if not name.startswith('send_'):
            return attribute

        def send_then_pause(*args):
            sequence_number = attribute(*args)
            time.sleep(WINDOW_S)               # the response arrives meanwhile
            return sequence_number
        return send_then_pause

    def __enter__(self):
        return self._handle.__enter__()

    def __exit__(self, *exc):
        return self._handle.__exit__(*exc)


@pytest.fixture
def graph(ros_context):
    """Run a Recentre server and a client node, spun by an executor in a thread of their own."""
    context = ros_context
    server_node = rclpy.create_node('recentre_server', context=context)
    client_node = rclpy.create_node('recentre_client', context=context)

    def succeed(goal_handle):
        goal_handle.succeed()
        return Recentre.Result()
    server = ActionServer(server_node, Recentre, '/test/recentre', succeed)
    executor = MultiThreadedExecutor(num_threads=2, context=context)
    executor.add_node(server_node)
    executor.add_node(client_node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    yield client_node
    executor.shutdown(timeout_sec=2.0)
    server.destroy()
    server_node.destroy_node()
    client_node.destroy_node()
    spinner.join(timeout=2.0)


def _round_trip(client_class, node, timeout_s=5.0):
    """Return (goal accepted in time, result in time) for one goal sent from this thread."""
    client = client_class(node, Recentre, '/test/recentre')
    assert client.wait_for_server(timeout_sec=10.0)
    client._client_handle = SlowSends(client._client_handle)
    accepted = threading.Event()
    sent = client.send_goal_async(Recentre.Goal())
    sent.add_done_callback(lambda _: accepted.set())
    if not accepted.wait(timeout_s):
        return False, False
    done = threading.Event()
    sent.result().get_result_async().add_done_callback(lambda _: done.set())
    return True, done.wait(timeout_s)


def test_a_goal_sent_from_another_thread_is_accepted_and_gets_its_result(graph):
    assert _round_trip(ActionClient, graph) == (True, True)


def test_the_window_is_wide_enough_to_lose_rclpys_response(graph):
    # The same round trip with rclpy's own client loses the goal response: the test above
    # would fail without the lock (if rclpy gets the upstream fix, this one fails instead).
    assert _round_trip(RclpyActionClient, graph, timeout_s=2.0) == (False, False)
