# Five objects instead of the paper's two: the cat and the elephant where the paper has them, a
# rubber duck, a stack of toy blocks and a photo (a flower) between them. Tests that the tree
# finds more categories than two objects and the "nothing seen" views can explain, and that
# WAC tells five objects apart (chance of a wrong object is higher than with two).
#
# The arena, camera, robot and noise are the paper's (paper_arena.yaml): only the objects
# differ. Frame: origin at the arena's centre, x towards heading 0 deg, y to its left, angles
# counter-clockwise.

arena:
  size_mm: [762, 508]
  wall_height_mm: 150

objects:
  - name: toy_cat
    look: cat
    bearing_deg: 55
    distance_mm: 230
    size_mm: [80, 95]
  - name: elephant
    look: elephant
    bearing_deg: 180
    distance_mm: 300
    size_mm: [140, 110]
    marker: true               # the docking marker the robot recentres on
  - name: duck
    look: duck                 # drawn: a yellow rubber duck, side view
    bearing_deg: -60
    distance_mm: 200
    size_mm: [90, 75]
  - name: blocks
    look: blocks               # drawn: three stacked toy blocks, red, blue and green
    bearing_deg: 115
    distance_mm: 200
    size_mm: [80, 80]
  - name: flower
    look: image
    image: sklearn.datasets:images/flower.jpg
    bearing_deg: -125
    distance_mm: 260
    size_mm: [100, 75]
