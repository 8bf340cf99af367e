# One motor command of the curiosity loop: turn in place, then drive straight.
# The motor space of the paper: rotation in [-180, 180] deg, then travel in [-80, 80] mm.

float64 rotation_deg  # turn in place, degrees, counter-clockwise positive
float64 distance_mm   # straight travel after the turn, millimetres, forward positive
