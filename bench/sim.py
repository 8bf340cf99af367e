# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Benchmark of the simulator: frames rendered per second, the chance level of each shipped
arena, and one motion through the action.

Usage (from the repository root, after `source ros2_ws/setup.bash`):
    python bench/sim.py [--frames 500] [--motions 50]

It renders --frames frames of the paper's arena at headings all around (noise on), then starts
`ros2 run cozmo_bridge bridge` (instant motions) on a DDS domain of its own, localhost only,
and times --motions ExecuteMotion goals end to end from this process: send goal, accepted,
feedback, result with the frame. Targets: render < 5 ms; one simulated turn < 20 ms. The
chance level (`cozmo_bridge.sim.chance.chance_level`, run once at the bridge's start-up) is
timed in CPU seconds, best of three, per shipped arena.
"""

import argparse
import os
import signal
import statistics
import subprocess
import sys
import time


def bench_render(frames):
    from cozmo_bridge.sim.camera import Renderer
    from cozmo_bridge.sim.layout import load_layout
    from cozmo_bridge.sim.pose import Pose
    renderer = Renderer(load_layout(), seed=0)
    times = []
    for i in range(frames):
        pose = Pose().turned(-180 + 360.0 * i / frames).driven((i % 17) * 10 - 80)
        start = time.perf_counter()
        renderer.render(pose, (1, i))
        times.append(time.perf_counter() - start)
    median = statistics.median(times)
    print(f'render: {frames} frames 320x240, median {median * 1e3:.2f} ms, '
          f'p95 {sorted(times)[int(0.95 * frames)] * 1e3:.2f} ms -> {1 / median:.0f} frames/s')


def bench_chance(repeats=3):
    from cozmo_bridge.sim.chance import chance_level
    from cozmo_bridge.sim.layout import default_layout_path, load_layout
    for path in sorted(default_layout_path().parent.glob('*.yaml')):
        layout, best = load_layout(path), float('inf')
        for _ in range(repeats):
            start = time.process_time()
            level = chance_level(layout)
            best = min(best, time.process_time() - start)
        print(f'chance level: {path.stem}, {level.object_in_view_share:.3f} of '
              f'{level.commands} commands, {best:.3f} s CPU (best of {repeats})')


def bench_action(motions):
    from curiosity_msgs.action import ExecuteMotion
    from curiosity_msgs.msg import MotorCommand
    import rclpy
    from rclpy.action import ActionClient
    os.environ.update(ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS='127.0.0.1',
                      ROS_DOMAIN_ID=os.environ.get('BENCH_DOMAIN_ID', '211'))
    bridge = subprocess.Popen(['ros2', 'run', 'cozmo_bridge', 'bridge', '--ros-args', '-p',
                               'camera_rate_hz:=0.0'], env=dict(os.environ),
                              stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    rclpy.init()
    node = rclpy.create_node('bench_sim')
    try:
        client = ActionClient(node, ExecuteMotion, '/cozmo/execute_motion')
        if not client.wait_for_server(timeout_sec=30):
            sys.exit('bench: the bridge did not come up')
        times, feedback = [], []
        for i in range(motions + 3):
            goal = ExecuteMotion.Goal(command=MotorCommand(rotation_deg=55.0 - i % 7 * 30,
                                                           distance_mm=float(i % 5 * 20 - 40)),
                                      return_to_centre=True)
            start = time.perf_counter()
            sent = client.send_goal_async(goal, feedback_callback=feedback.append)
            rclpy.spin_until_future_complete(node, sent, timeout_sec=10)
            done = sent.result().get_result_async()
            rclpy.spin_until_future_complete(node, done, timeout_sec=10)
            elapsed = time.perf_counter() - start
            result = done.result().result
            assert result.error_code == 0 and len(result.frame.data) == 320 * 240 * 3
            if i >= 3:                      # the first goals pay for discovery and warm-up
                times.append(elapsed)
        median = statistics.median(times)
        print(f'action: {motions} ExecuteMotion round trips over DDS (goal -> result with the '
              f'frame), median {median * 1e3:.1f} ms, p95 '
              f'{sorted(times)[int(0.95 * motions)] * 1e3:.1f} ms, '
              f'{len(feedback) / (motions + 3):.1f} feedback messages received before each '
              'result')
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        bridge.send_signal(signal.SIGINT)
        try:
            bridge.wait(timeout=10)
        except subprocess.TimeoutExpired:
            bridge.kill()
            bridge.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--frames', type=int, default=500)
    parser.add_argument('--motions', type=int, default=50)
    args = parser.parse_args()
    bench_render(args.frames)
    bench_chance()
    bench_action(args.motions)


if __name__ == '__main__':
    main()
