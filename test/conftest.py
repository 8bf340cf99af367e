# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Shared fixtures of the cross-package tests: a DDS environment of their own on this host."""

import importlib.util
import os
import pathlib
import sys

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


def bench_module(name):
    """Load bench/<name>.py as a module."""
    # From its file, not by putting bench/ on sys.path: there bench/perception.py would shadow
    # the perception package for every test collected after it.
    spec = importlib.util.spec_from_file_location(f'bench_{name}', ROOT / 'bench' / f'{name}.py')
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope='session', autouse=True)
def _localhost_dds():
    """Pin every process of the test session to localhost discovery and its own domain."""
    from curiosity_common.discovery import this_host_only, WIDE_SETTINGS
    for name in WIDE_SETTINGS:      # a user's multi-host settings would reach past this host
        os.environ.pop(name, None)
    # Range, peers, domain, and the one-host profile where the shell had the multi-host one.
    os.environ.update(this_host_only(os.environ, DOMAIN_ID))
    yield


@pytest.fixture
def ros_env():
    """Environment for a child process: the current one with the test's DDS settings."""
    from curiosity_common.discovery import this_host_only
    env = this_host_only(os.environ, DOMAIN_ID)
    env['PYTHONUNBUFFERED'] = '1'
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
