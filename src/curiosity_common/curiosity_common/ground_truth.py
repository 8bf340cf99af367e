# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The object in view of a frame, from the simulator's ground truth (for evaluation only).

One rule for every reader (WAC's evaluation, the run report): the object covering the largest
fraction of the frame's pixels, if it covers at least MIN_AREA_FRACTION of them (perception's
smallest object, its `min_area_fraction` default); ``NONE`` otherwise (the paper's "whitespace"
observations). Ties go to the name that sorts first, so the answer never depends on the order
of the message's lists.
"""

NONE = 'none'
MIN_AREA_FRACTION = 0.002


def object_in_view(object_names, image_area_fractions, min_area_fraction=MIN_AREA_FRACTION):
    """
    Return the name of the object with the largest image-area fraction, or NONE.

    Raises ValueError when the two lists differ in length.
    """
    names, areas = list(object_names), [float(a) for a in image_area_fractions]
    if len(names) != len(areas):
        raise ValueError(f'{len(names)} object names but {len(areas)} image-area fractions')
    best = None
    for name, area in zip(names, areas):
        if area >= min_area_fraction and area > 0 and (
                best is None or (-area, name) < (-best[1], best[0])):
            best = (name, area)
    return NONE if best is None else best[0]
