# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Functional core, ROS shell: only node.py may import rclpy."""

import pathlib
import subprocess
import sys

CORE = pathlib.Path(__file__).resolve().parents[1] / 'perception'


def test_only_the_node_imports_rclpy():
    offenders = [p.name for p in sorted(CORE.glob('*.py'))
                 if p.name != 'node.py' and 'rclpy' in p.read_text()]
    assert not offenders, offenders


def test_threshold_and_presence_need_neither_rclpy_nor_torch():
    code = ('import sys; from perception.pipeline import Perception, PerceptionConfig; '
            "Perception.from_config(PerceptionConfig(embedder='presence')); "
            "print(sorted(m for m in ('rclpy', 'torch') if m in sys.modules))")
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         cwd=CORE.parent, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]'
