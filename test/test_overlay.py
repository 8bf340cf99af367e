# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A user's own workspace overlaid on ours: plain `colcon build` there, its nodes on our graph.

docs/extending.md describes this workflow; these tests hold it to what the page says, and build
the page's example perception package from the page itself.
"""

import os
import re
import subprocess
import time

from conftest import DOMAIN_ID, ROOT
from procs import stop_processes, wait_for_log
import pytest

PACKAGE = 'my_listener'
PACKAGE_XML = f"""<?xml version="1.0"?>
<package format="3">
  <name>{PACKAGE}</name>
  <version>0.0.1</version>
  <description>A user's node on the curiosity graph (test of the overlay workflow).</description>
  <maintainer email="user@example.com">A user</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>curiosity_msgs</exec_depend>
  <exec_depend>curiosity_common</exec_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
"""
SETUP_PY = f"""from setuptools import setup

setup(
    name='{PACKAGE}',
    version='0.0.1',
    packages=['{PACKAGE}'],
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/{PACKAGE}']),
        ('share/{PACKAGE}', ['package.xml']),
    ],
    install_requires=['setuptools'],
    entry_points={{'console_scripts': ['listener = {PACKAGE}.listener:main']}},
)
"""
SETUP_CFG = f"""[develop]
script_dir=$base/lib/{PACKAGE}
[install]
install_scripts=$base/lib/{PACKAGE}
"""
# The node uses our message package and our QoS profile, both from the underlay.
LISTENER = """import signal

from curiosity_common.ros.qos import TURN_QOS
from curiosity_msgs.msg import Turn
import rclpy
from rclpy.signals import SignalHandlerOptions


def main():
    # Ctrl-C as Python's KeyboardInterrupt (see docs/extending.md's perception node for why).
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    node = rclpy.create_node('my_listener')

    def heard(msg):
        print(f'heard turn {msg.index}: {len(msg.observed_vector)} values, '
              f'category {msg.category_id}, status {msg.status}, encoder {msg.encoder_name}',
              flush=True)

    node.create_subscription(Turn, '/curiosity/turn', heard, TURN_QOS)
    print('my_listener up', flush=True)
    try:
        while True:                         # a 0.2 s wait lets the KeyboardInterrupt in
            rclpy.spin_once(node, timeout_sec=0.2)
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
"""


EXTENDING = ROOT / 'docs' / 'extending.md'
# A file of the page's example: "`src/my_perception/PATH`:", a blank line, then its code block.
DOC_FILE = re.compile(r'^`(src/my_perception/[^`]+)`:\n\n```\w*\n(.*?)^```', re.M | re.S)


def _doc_package(root):
    files = DOC_FILE.findall(EXTENDING.read_text())
    assert {path for path, _ in files} == {
        'src/my_perception/package.xml', 'src/my_perception/setup.py',
        'src/my_perception/setup.cfg', 'src/my_perception/my_perception/node.py'}, files
    for path, text in files:
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        (root / path).write_text(text)
    # What the page makes with mkdir and touch.
    (root / 'src/my_perception/resource').mkdir()
    (root / 'src/my_perception/resource/my_perception').write_text('')
    (root / 'src/my_perception/my_perception/__init__.py').write_text('')


def _user_workspace(root):
    _doc_package(root)
    pkg = root / 'src' / PACKAGE
    (pkg / PACKAGE).mkdir(parents=True)
    (pkg / 'resource').mkdir()
    (pkg / 'resource' / PACKAGE).write_text('')
    (pkg / PACKAGE / '__init__.py').write_text('')
    (pkg / PACKAGE / 'listener.py').write_text(LISTENER)
    (pkg / 'package.xml').write_text(PACKAGE_XML)
    (pkg / 'setup.py').write_text(SETUP_PY)
    (pkg / 'setup.cfg').write_text(SETUP_CFG)
    return root


def _new_shell_env():
    """Return a login-like environment: nothing of ROS, colcon or our workspace sourced."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(('ROS_', 'AMENT_', 'COLCON_', 'CURIOSITY_', 'CMAKE_'))
           and k not in ('PYTHONPATH', 'VIRTUAL_ENV')}
    env.update(ROS_DOMAIN_ID=str(DOMAIN_ID), PYTHONUNBUFFERED='1')
    return env


def _bash(script, cwd, timeout=300):
    return subprocess.run(['bash', '-c', script], env=_new_shell_env(), cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope='module')
def built_overlay(tmp_path_factory):
    """Build the user's workspace with a plain `colcon build` in a shell with our setup.bash."""
    ws = _user_workspace(tmp_path_factory.mktemp('user_ws'))
    out = _bash(f'source {ROOT}/ros2_ws/setup.bash && echo "defaults=$COLCON_DEFAULTS_FILE" '
                '&& colcon build', cwd=ws)
    assert out.returncode == 0, out.stdout + out.stderr
    return ws, out.stdout


def test_plain_colcon_build_in_a_user_workspace_builds_its_packages(built_overlay):
    ws, stdout = built_overlay
    # Our setup.bash no longer points every colcon run at our sources.
    assert 'defaults=\n' in stdout, stdout
    assert 'Summary: 2 packages finished' in stdout, stdout
    assert (ws / 'install' / PACKAGE / 'lib' / PACKAGE / 'listener').is_file()
    assert (ws / 'install' / 'my_perception' / 'lib' / 'my_perception' / 'perception').is_file()
    assert not (ws / 'install' / 'curiosity_msgs').exists()


def test_overlay_node_found_by_ros2_run_receives_our_turn(built_overlay, ros_context):
    from curiosity_common.ros.qos import TURN_PUBLISHER_QOS
    from curiosity_msgs.msg import Turn
    import rclpy
    ws, _ = built_overlay
    log = ws / 'listener.log'
    with log.open('w') as out:
        proc = subprocess.Popen(
            ['bash', '-c', f'source {ROOT}/ros2_ws/setup.bash && source install/setup.bash && '
                           f'exec ros2 run {PACKAGE} listener'],
            env=_new_shell_env(), cwd=ws, stdout=out, stderr=subprocess.STDOUT)
    node = rclpy.create_node('overlay_test_publisher', context=ros_context)
    try:
        assert wait_for_log(log, 'my_listener up', 30), log.read_text()
        # Volatile publisher: publish until the subscription has matched and heard one.
        pub = node.create_publisher(Turn, '/curiosity/turn', TURN_PUBLISHER_QOS)
        msg = Turn(index=7, category_id=3, observed_vector=[-1.0] * 5)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and 'heard turn 7' not in log.read_text():
            pub.publish(msg)
            time.sleep(0.2)
        assert 'heard turn 7: 5 values, category 3' in log.read_text(), log.read_text()
    finally:
        codes = stop_processes([proc])
        node.destroy_node()
    assert codes == [0], log.read_text()
    assert 'Traceback' not in log.read_text()


def test_colcon_run_in_ros2_ws_still_finds_our_packages(tmp_path):
    """The workspace's own colcon_defaults.yaml applies when colcon runs from ros2_ws/."""
    out = _bash(f'source {ROOT}/ros2_ws/setup.bash && colcon list --names-only && '
                f'colcon --log-base {tmp_path} test --packages-select curiosity_msgs '
                '--packages-skip curiosity_msgs', cwd=ROOT / 'ros2_ws', timeout=60)
    assert out.returncode == 0, out.stdout + out.stderr
    names = set(out.stdout.split())
    assert {'curiosity_msgs', 'curiosity_common', 'perception', 'curiosity'} <= names
    # `colcon test` found curiosity_msgs in ../src (else: "ignoring unknown package").
    assert 'unknown package' not in out.stderr, out.stderr


def _overlay_run(ws, command, log):
    with log.open('w') as out:
        return subprocess.Popen(
            ['bash', '-c', f'source {ROOT}/ros2_ws/setup.bash && source install/setup.bash && '
                           f'exec {command}'],
            env=_new_shell_env(), cwd=ws, stdout=out, stderr=subprocess.STDOUT)


def test_curiosity_runs_its_turns_on_the_documented_perception_node(built_overlay, tmp_path):
    """Run docs/extending.md's example in place of our perception: the loop learns from it."""
    ws, _ = built_overlay
    names = ('bridge', 'mine', 'listener', 'curiosity')
    logs = {name: tmp_path / f'{name}.log' for name in names}
    procs = [_overlay_run(ws, 'ros2 run cozmo_bridge bridge', logs['bridge']),
             _overlay_run(ws, 'ros2 run my_perception perception', logs['mine']),
             _overlay_run(ws, f'ros2 run {PACKAGE} listener', logs['listener'])]
    try:
        assert wait_for_log(logs['mine'], 'my_perception up: mean colour, 4-d', 30), \
            logs['mine'].read_text()
        assert wait_for_log(logs['listener'], 'my_listener up', 30), logs['listener'].read_text()
        # The listener must hear turn 0: curiosity waits for it, as the README's graph does.
        curiosity = _overlay_run(ws, 'ros2 run curiosity curiosity --ros-args -p turns:=5 '
                                 '-p wait_for_turn_subscribers:=1', logs['curiosity'])
        procs.append(curiosity)
        assert curiosity.wait(timeout=90) == 0, logs['curiosity'].read_text()
        # Every turn learned from the node's 4-d vectors (status 0: not refused, not failed).
        pattern = r'heard turn 4: 4 values, category -?\d+, status 0, encoder mean_colour'
        assert wait_for_log(logs['listener'], pattern, 30), logs['listener'].read_text()
        heard = re.findall(r'heard turn (\d+): 4 values, category -?\d+, status 0, '
                           r'encoder mean_colour', logs['listener'].read_text())
        assert sorted(set(heard)) == ['0', '1', '2', '3', '4'], logs['listener'].read_text()
    finally:
        codes = stop_processes(procs)
    assert codes[:3] == [0, 0, 0], {name: log.read_text()[-2000:] for name, log in logs.items()}
    assert 'Traceback' not in logs['mine'].read_text()
