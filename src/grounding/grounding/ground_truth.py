# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What an exemplar shows, from the simulator's ground truth (for evaluation only).

The object in view of an exemplar is the one covering the largest fraction of the frame's
pixels; ``NONE`` when nothing covers any (the paper's "whitespace" observations).
"""

NONE = 'none'


def object_in_view(object_names, image_area_fractions):
    """
    Return the name of the object with the largest image-area fraction, or NONE.

    Ties go to the name that sorts first, so the answer never depends on message order.
    Raises ValueError when the two lists differ in length.
    """
    names, areas = list(object_names), [float(a) for a in image_area_fractions]
    if len(names) != len(areas):
        raise ValueError(f'{len(names)} object names but {len(areas)} image-area fractions')
    best = None
    for name, area in zip(names, areas):
        if area > 0 and (best is None or (-area, name) < (-best[1], best[0])):
            best = (name, area)
    return NONE if best is None else best[0]
