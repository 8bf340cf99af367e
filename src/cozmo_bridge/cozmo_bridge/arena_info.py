# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What the bridge says about its arena on /cozmo/arena: the layout file and its chance level.

arena_fields() gathers the fields of curiosity_msgs/Arena as plain values (no rclpy), so the node
only copies them into the message. The chance level (sim.chance) needs the simulator's ground
truth: on the real robot it is NaN, and the layout is still named.
"""

import hashlib
import math

NAN = math.nan


def layout_sha256(layout_yaml):
    """Return the SHA-256 (hex) of the layout text's UTF-8 bytes."""
    return hashlib.sha256(layout_yaml.encode('utf-8')).hexdigest()


def arena_fields(source, layout_yaml, layout, chance=None):
    """
    Return {Arena field: value} for a layout read from source (its text layout_yaml).

    chance: a sim.chance.ChanceLevel, or None where none can be computed (the real robot):
    then the shares are NaN and the grid is empty.
    """
    names = [obj.name for obj in layout.objects]
    fields = {'source': str(source), 'layout_yaml': layout_yaml,
              'sha256': layout_sha256(layout_yaml), 'object_names': names}
    if chance is None:
        fields.update(object_in_view_share=NAN, object_shares=[NAN] * len(names),
                      grid_rotation_step_deg=NAN, grid_distance_step_mm=NAN, grid_commands=0,
                      grid_refused_commands=0)
    else:
        fields.update(object_in_view_share=float(chance.object_in_view_share),
                      object_shares=[float(chance.object_shares[name]) for name in names],
                      grid_rotation_step_deg=float(chance.rotation_step_deg),
                      grid_distance_step_mm=float(chance.distance_step_mm),
                      grid_commands=int(chance.commands),
                      grid_refused_commands=int(chance.refused))
    return fields
