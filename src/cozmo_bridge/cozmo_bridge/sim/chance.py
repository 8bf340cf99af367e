# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The chance level of an arena: the share of the motor space from which an object is in view.

A robot that picks its motor commands uniformly at random sees an object in this share of its
turns; the curiosity loop does better if it concentrates on the objects. It is computed from the
arena itself, not from a run's turns, so it does not change with where the robot went: over a
grid of motor commands (the centre of every rotation_step_deg x distance_step_mm cell of the
motor space, curiosity_common.motor's bounds), each applied exactly (no drift, no drive noise)
from the start pose (the pose after a recentre: the centre, facing 0 deg), the simulator's ground
truth of the captured view goes through THE one rule, curiosity_common.ground_truth's
object_in_view.

A drive that the arena refuses (SimArena.check_drive: it would leave the arena) counts as no
object in view: the bridge turns, refuses the drive, turns back and returns no frame, so the
turn sees nothing (it fails). Such commands are counted in ChanceLevel.refused.
"""

from dataclasses import dataclass
import math

from curiosity_common.ground_truth import NONE, object_in_view
from curiosity_common.motor import DISTANCE_BOUNDS_MM, ROTATION_BOUNDS_DEG
import numpy as np

from .arena import SimArena
from .camera import Renderer
from .pose import Pose

ROTATION_STEP_DEG = 5.0
DISTANCE_STEP_MM = 20.0


@dataclass(frozen=True)
class ChanceLevel:
    """The share of a grid of motor commands from which an object is in view."""

    object_in_view_share: float     # share of the grid's commands with an object in view
    object_shares: dict             # {object name: share of the commands where it is in view}
    rotation_step_deg: float
    distance_step_mm: float
    commands: int                   # grid size: rotations x distances
    refused: int = 0                # commands whose drive the arena refuses (nothing seen)


def grid_values(bounds, step):
    """Return the centres of the cells of width step covering [low, high] (at least one)."""
    low, high = (float(b) for b in bounds)
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f'grid step {step!r} is not a positive number')
    if not (math.isfinite(low) and math.isfinite(high) and low <= high):
        raise ValueError(f'grid bounds {list(bounds)} are not [low, high] with low <= high')
    cells = max(1, int(round((high - low) / step)))
    width = (high - low) / cells
    return low + width * (np.arange(cells) + 0.5)


def chance_level(layout, rotation_step_deg=ROTATION_STEP_DEG,
                 distance_step_mm=DISTANCE_STEP_MM, rotation_bounds_deg=ROTATION_BOUNDS_DEG,
                 distance_bounds_mm=DISTANCE_BOUNDS_MM, base_dir=None, renderer=None):
    """
    Return the ChanceLevel of a layout (sim.layout.Layout) over the grid of motor commands.

    Rotation cells of rotation_step_deg over rotation_bounds_deg, distance cells of
    distance_step_mm over distance_bounds_mm (a range that does not divide evenly is cut into
    the nearest whole number of equal cells); base_dir resolves image looks as in Renderer.
    renderer: a Renderer of the layout to reuse (its noise setting does not matter: the ground
    truth is the same with and without noise).
    """
    rotations = grid_values(rotation_bounds_deg, rotation_step_deg)
    distances = grid_values(distance_bounds_mm, distance_step_mm)
    renderer = renderer or Renderer(layout, base_dir=base_dir, noise=False)
    arena = SimArena(layout)
    names = [obj.name for obj in layout.objects]
    counts = dict.fromkeys(names, 0)
    seen = refused = 0
    for rotation in rotations:
        arena.pose = Pose().turned(float(rotation))
        for distance in distances:
            if arena.check_drive(float(distance)) is not None:
                refused += 1
                continue
            in_view = renderer.in_view(arena.pose.driven(float(distance))) if names else ()
            name = object_in_view([item.name for item in in_view],
                                  [item.image_area_fraction for item in in_view])
            if name != NONE:
                seen += 1
                counts[name] += 1
    total = len(rotations) * len(distances)
    return ChanceLevel(object_in_view_share=seen / total,
                       object_shares={name: counts[name] / total for name in names},
                       rotation_step_deg=float(rotations[1] - rotations[0]) if len(rotations) > 1
                       else float(rotation_bounds_deg[1] - rotation_bounds_deg[0]),
                       distance_step_mm=float(distances[1] - distances[0]) if len(distances) > 1
                       else float(distance_bounds_mm[1] - distance_bounds_mm[0]),
                       commands=total, refused=refused)
