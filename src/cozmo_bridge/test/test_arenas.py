# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The shipped arenas, the chance level computed from an arena, and the bridge's /cozmo/arena."""

import hashlib
from importlib import metadata
import math
import os
import pathlib
import subprocess
import sys
import time

from cozmo_bridge import motion
from cozmo_bridge.arena_info import arena_fields
from cozmo_bridge.render_arena import main as render_main
from cozmo_bridge.sim.backend import SimBackend
from cozmo_bridge.sim.camera import Renderer
from cozmo_bridge.sim.chance import chance_level, grid_values, layout_view
from cozmo_bridge.sim.layout import load_layout, parse_layout, read_layout
from cozmo_bridge.sim.pose import Pose
import numpy as np
import pytest

CONFIG = pathlib.Path(__file__).resolve().parents[1] / 'config'
SHIPPED = sorted(CONFIG.glob('*.yaml'))
EMPTY = CONFIG / 'empty_arena.yaml'

# One object 45 deg to the left, 200 mm away: of four headings (-135, -45, 45, 135 deg) only
# 45 sees it, whatever the drive; the rest look 90 deg or more away, beyond the 56.5 deg view.
ONE_OBJECT = """\
objects:
  - name: blocks
    look: blocks
    bearing_deg: 45
    distance_mm: 200
    size_mm: [80, 80]
"""
# A 160 mm square arena: drives of 60 mm along the y axis would leave it (the robot keeps
# 30 mm from the walls, so |y| <= 50), drives of 20 mm stay; the object is 70 mm to the left.
SMALL = """\
arena:
  size_mm: [160, 160]
objects:
  - name: blocks
    look: blocks
    position_mm: [0, 70]
    size_mm: [40, 40]
"""


def test_six_arenas_are_shipped_besides_the_papers_and_each_says_what_it_tests():
    names = {path.stem for path in SHIPPED}
    assert {'paper_arena', 'many_objects', 'other_bearings', 'photo_objects', 'close_pair',
            'near_wall', 'empty_arena'} <= names
    for path in SHIPPED:
        layout = load_layout(path)
        assert path.read_text().startswith('# '), f'{path.name} does not begin with a comment'
        assert layout.source == str(path)
        assert sum(obj.marker for obj in layout.objects) <= 1
    assert len(load_layout(CONFIG / 'many_objects.yaml').objects) >= 4
    assert any(obj.look == 'image' for obj in load_layout(CONFIG / 'photo_objects.yaml').objects)
    assert load_layout(EMPTY).objects == ()


def test_read_layout_gives_the_file_as_it_is():
    layout, text = read_layout(EMPTY)
    assert text.encode() == EMPTY.read_bytes() and layout.objects == ()


def test_grid_values_are_cell_centres():
    assert list(grid_values((-180, 180), 90)) == [-135, -45, 45, 135]
    assert list(grid_values((-80, 80), 20)) == [-70, -50, -30, -10, 10, 30, 50, 70]
    with pytest.raises(ValueError, match='step'):
        grid_values((-80, 80), 0)


def test_chance_of_a_hand_made_layout_is_exact():
    layout = parse_layout(ONE_OBJECT, 'one.yaml')
    chance = chance_level(layout, rotation_step_deg=90, distance_step_mm=80)
    assert chance.commands == 8 and chance.refused == 0       # 4 headings x drives -40, 40
    assert chance.object_in_view_share == 0.25
    assert chance.object_shares == {'blocks': 0.25}
    assert (chance.rotation_step_deg, chance.distance_step_mm) == (90.0, 80.0)


def test_a_refused_drive_sees_nothing():
    # Headings -90 and 90, drives -60, -20, 20, 60: the four 60 mm drives are refused; of the
    # others, the two facing +90 (the object's side) see it.
    layout = parse_layout(SMALL, 'small.yaml')
    chance = chance_level(layout, rotation_step_deg=180, distance_step_mm=40)
    assert (chance.commands, chance.refused) == (8, 4)
    assert chance.object_in_view_share == 0.25


def test_the_report_finds_what_a_command_sees_in_a_layout():
    # The curiosity.arena_views entry point: the report's arena areas (curiosity_report).
    (entry,) = [e for e in metadata.entry_points(group='curiosity.arena_views')
                if e.name == 'sim']
    assert entry.load() is layout_view
    view = layout_view(ONE_OBJECT, 'one.yaml')
    names, areas = view(45.0, 40.0)
    assert names == ['blocks'] and areas[0] > 0.002
    assert view(-135.0, -40.0) == ([], [])
    assert layout_view(SMALL, 'small.yaml')(90.0, 60.0) is None       # the drive is refused
    with pytest.raises(ValueError, match='objects'):
        layout_view('objects: 3\n', 'bad.yaml')


def test_the_cheap_ground_truth_is_the_renders():
    layout = load_layout(CONFIG / 'close_pair.yaml')
    renderer = Renderer(layout, noise=False)
    for heading in np.arange(-180, 180, 20.0):
        for distance in (-80.0, 0.0, 80.0):
            pose = Pose().turned(heading).driven(distance)
            assert renderer.in_view(pose) == renderer.render(pose).in_view


def test_chance_of_the_paper_arena_adds_up_and_the_empty_arenas_is_zero():
    empty = chance_level(load_layout(EMPTY))
    assert empty.object_in_view_share == 0.0 and empty.object_shares == {}
    assert empty.commands == 72 * 8
    # Its cost is a benchmark's (bench/sim.py), not a test's: a timed test flakes when busy.
    paper = chance_level(load_layout())
    assert 0.3 < paper.object_in_view_share < 0.6
    assert paper.object_in_view_share == pytest.approx(sum(paper.object_shares.values()))


def test_the_empty_arena_recentres_moves_captures_and_renders():
    backend = SimBackend(load_layout(EMPTY), seed=3)
    schedule = motion.RecentreSchedule(1)
    outcome = motion.execute_motion(backend, 90.0, 40.0, schedule=schedule)
    assert outcome.error_code == motion.ERROR_NONE and outcome.recentred
    assert outcome.capture.in_view == () and outcome.capture.rgb.shape == (240, 320, 3)
    before, after = backend.recentre(use_cube=True)
    assert after == Pose()
    assert backend.stream_frame().in_view == ()


def test_arena_fields_name_the_layout_and_nan_without_a_simulator():
    layout, text = read_layout(CONFIG / 'paper_arena.yaml')
    fields = arena_fields('paper_arena.yaml', text, layout)
    assert fields['sha256'] == hashlib.sha256(CONFIG.joinpath('paper_arena.yaml')
                                              .read_bytes()).hexdigest()
    assert fields['object_names'] == ['toy_cat', 'elephant']
    assert math.isnan(fields['object_in_view_share']) and fields['grid_commands'] == 0
    chance = chance_level(parse_layout(ONE_OBJECT, 'one.yaml'), 90, 80)
    fields = arena_fields('one.yaml', ONE_OBJECT, parse_layout(ONE_OBJECT, 'one.yaml'), chance)
    assert fields['object_shares'] == [0.25] and fields['grid_commands'] == 8


def test_render_arena_writes_a_png(tmp_path, capsys):
    out = tmp_path / 'empty.png'
    assert render_main([str(EMPTY), '-o', str(out), '--headings', '0', '90', '180', '-90']) == 0
    assert out.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    assert 'chance 0.0 %' in capsys.readouterr().out
    bad = tmp_path / 'bad.yaml'
    bad.write_text('objects: 3\n')
    assert render_main([str(bad), '-o', str(out)]) == 1
    assert 'objects' in capsys.readouterr().err


def _spin_until(executor, condition, timeout_s=30.0):
    deadline = time.monotonic() + timeout_s
    while not condition() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    return condition()


def _run_goal(executor, client, goal):
    assert client.wait_for_server(timeout_sec=10.0)
    sent = client.send_goal_async(goal)
    assert _spin_until(executor, sent.done) and sent.result().accepted
    result = sent.result().get_result_async()
    assert _spin_until(executor, result.done)
    return result.result().result


def _bridge_probe():
    """Run in a child process (see below): rclpy in this one would break later forks."""
    import rclpy
    from cozmo_bridge.node import BridgeNode
    from curiosity_common.ros.qos import ARENA_QOS
    from curiosity_common.topics import ARENA_TOPIC, EXECUTE_MOTION_ACTION, RECENTRE_ACTION
    from curiosity_msgs.action import ExecuteMotion, Recentre
    from curiosity_msgs.msg import Arena, MotorCommand
    from rclpy.action import ActionClient
    from rclpy.executors import MultiThreadedExecutor

    rclpy.init(args=['--ros-args', '-p', f'layout_file:={EMPTY}', '-p', 'camera_rate_hz:=0.0'],
               domain_id=int(os.environ.get('ROS_DOMAIN_ID', '151')))
    executor = MultiThreadedExecutor(num_threads=4)
    try:
        bridge = BridgeNode()
        executor.add_node(bridge)
        probe = rclpy.create_node('arena_probe')
        executor.add_node(probe)
        got = []
        # Subscribed after the bridge published: the latched message still comes.
        probe.create_subscription(Arena, ARENA_TOPIC, got.append, ARENA_QOS)
        assert _spin_until(executor, lambda: bool(got)), 'no /cozmo/arena'
        arena = got[0]
        assert arena.source == str(EMPTY) and arena.layout_yaml == EMPTY.read_text()
        assert arena.sha256 == hashlib.sha256(EMPTY.read_bytes()).hexdigest()
        assert arena.object_in_view_share == 0.0 and list(arena.object_names) == []
        assert (arena.grid_rotation_step_deg, arena.grid_distance_step_mm,
                arena.grid_commands) == (5.0, 20.0, 576)
        recentre = _run_goal(executor, ActionClient(probe, Recentre, RECENTRE_ACTION),
                             Recentre.Goal(use_cube=True))
        assert recentre.error_code == Recentre.Result.ERROR_NONE
        moved = _run_goal(executor, ActionClient(probe, ExecuteMotion, EXECUTE_MOTION_ACTION),
                          ExecuteMotion.Goal(command=MotorCommand(rotation_deg=120.0,
                                                                  distance_mm=-50.0),
                                             return_to_centre=True))
        assert moved.error_code == ExecuteMotion.Result.ERROR_NONE
        assert (moved.frame.width, moved.frame.height) == (320, 240)
    finally:
        executor.shutdown()
        rclpy.shutdown()


def test_the_bridge_publishes_the_empty_arena_latched_and_recentres_and_moves():
    # In a child process: a process that ran rclpy crashes in the forks that flake8's checks
    # make later in the same test session.
    child = subprocess.run([sys.executable, __file__], capture_output=True, text=True,
                           timeout=120)
    assert child.returncode == 0, child.stdout + child.stderr


if __name__ == '__main__':
    _bridge_probe()
