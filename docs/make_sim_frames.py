# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Render the README's grid of simulator frames: python docs/make_sim_frames.py."""

import pathlib

import cv2
from cozmo_bridge.sim.backend import SimBackend
from cozmo_bridge.sim.layout import load_layout
import numpy as np

POSES = [(0, 0), (55, 0), (55, 80), (180, 0), (-150, 40), (100, 0), (30, 0), (-60, 0)]


def main():
    """Write docs/sim_frames.png."""
    layout = load_layout()
    tiles = []
    for rotation, distance in POSES:
        backend = SimBackend(layout, seed=1)
        backend.turn(rotation)
        backend.drive(distance)
        capture = backend.capture()
        tile = np.ascontiguousarray(capture.rgb[..., ::-1])
        seen = ', '.join(f'{o.name} {o.visible_fraction:.0%}' for o in capture.in_view) or 'none'
        cv2.putText(tile, f'{rotation} deg, {distance} mm: {seen}', (4, 14),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.38, (20, 20, 20), 1, cv2.LINE_AA)
        tiles.append(tile)
    grid = np.vstack([np.hstack(tiles[:4]), np.hstack(tiles[4:])])
    out = pathlib.Path(__file__).with_name('sim_frames.png')
    cv2.imwrite(str(out), grid)
    print(f'wrote {out}')


if __name__ == '__main__':
    main()
