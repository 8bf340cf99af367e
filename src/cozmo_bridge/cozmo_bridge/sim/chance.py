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
from .layout import parse_layout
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


def command_view(layout, base_dir=None, renderer=None):
    """
    Return view(rotation_deg, distance_mm): the ground truth a motor command's frame shows.

    The command is applied exactly from the start pose (no drift, no drive noise); view returns
    (object names, image-area fractions) of the captured frame, or None where the arena refuses
    the drive. renderer: a Renderer of the layout to reuse (its noise does not matter).
    """
    renderer = renderer or Renderer(layout, base_dir=base_dir, noise=False)
    arena = SimArena(layout)

    def view(rotation_deg, distance_mm):
        arena.pose = Pose().turned(float(rotation_deg))
        if arena.check_drive(float(distance_mm)) is not None:
            return None
        in_view = renderer.in_view(arena.pose.driven(float(distance_mm))) \
            if layout.objects else ()
        return ([item.name for item in in_view],
                [item.image_area_fraction for item in in_view])
    return view


def layout_view(layout_yaml, source='<string>'):
    """
    Return command_view of a layout's text: the `curiosity.arena_views` entry point.

    What the report asks of a recorded arena (curiosity_report.view_areas). Image looks resolve
    as the bridge resolved them (relative to the working directory); raises LayoutError (a
    ValueError) for a layout that cannot be read.
    """
    return command_view(parse_layout(layout_yaml, source))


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
    view = command_view(layout, base_dir, renderer)
    names = [obj.name for obj in layout.objects]
    counts = dict.fromkeys(names, 0)
    seen = refused = 0
    for rotation in rotations:
        for distance in distances:
            truth = view(rotation, distance)
            if truth is None:
                refused += 1
                continue
            name = object_in_view(*truth)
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
