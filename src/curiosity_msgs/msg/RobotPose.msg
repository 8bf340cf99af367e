# The robot's pose on the arena floor, in the arena frame: origin at the arena's centre,
# x towards heading 0 deg, y to its left.

float64 x_mm         # position along the arena's x axis, millimetres
float64 y_mm         # position along the arena's y axis, millimetres
float64 heading_deg  # heading, degrees in (-180, 180], counter-clockwise from the x axis
