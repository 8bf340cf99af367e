# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Shared fixtures of the cross-package tests: a DDS environment of their own on this host."""

import importlib.util
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]

# On a ROS 2 install (bootstrap's system mode) the install's ros2 runs and the venv has no shim
# (tools/ros2cli): its own tests have nothing to test there.
if importlib.util.find_spec('curiosity_ros2cli') is None:
    collect_ignore = ['test_launch.py', 'test_ros2bag_play.py', 'test_ros2bag_reindex.py',
                      'test_ros2cli.py', 'test_ros2cli_action.py', 'test_ros2cli_more.py',
                      'test_ros2cli_service.py']


def _domain_id():
    # One domain per test session, so parallel runs (CI beside a developer's shell) never meet.
    # Fast DDS accepts 0..232; stay clear of 0 (the default users run on).
    explicit = os.environ.get('CURIOSITY_TEST_DOMAIN_ID')
    if explicit:
        return int(explicit)
    return 100 + os.getpid() % 100


DOMAIN_ID = _domain_id()


@pytest.fixture(scope='session', autouse=True)
def _localhost_dds():
    """Pin every process of the test session to localhost discovery and its own domain."""
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ['ROS_STATIC_PEERS'] = '127.0.0.1'
    os.environ['ROS_DOMAIN_ID'] = str(DOMAIN_ID)
    yield


@pytest.fixture
def ros_env():
    """Environment for a child process: the current one with the test's DDS settings."""
    env = dict(os.environ)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS='127.0.0.1',
               ROS_DOMAIN_ID=str(DOMAIN_ID), PYTHONUNBUFFERED='1')
    return env


@pytest.fixture
def ros_context():
    """Give an rclpy context of this process on the tests' domain, without signal handlers."""
    import rclpy
    from rclpy.context import Context
    from rclpy.signals import SignalHandlerOptions
    context = Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID,
               signal_handler_options=SignalHandlerOptions.NO)
    yield context
    rclpy.try_shutdown(context=context)
