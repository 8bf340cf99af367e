# Objects against the walls: toy blocks 14 mm from the left side wall and the cat 16 mm from
# the far end wall, both parallel to their wall, so the wall and its shadowed foot fill the rest
# of their views. Tests that the detector isolates an object from a wall right behind it (the
# paper's objects stand in the open). The elephant keeps the paper's place and the marker.
#
# Arena, camera, robot and noise: the paper's (762 x 508 mm: the side walls are 254 mm from the
# centre, the end walls 381 mm). Frame: origin at the arena's centre, x towards heading 0 deg,
# y to its left, angles counter-clockwise.

objects:
  - name: blocks
    look: blocks
    position_mm: [60, 240]     # against the left side wall (y = 254)
    size_mm: [80, 80]
    facing_deg: -90            # parallel to the wall (the default faces the centre)
  - name: toy_cat
    look: cat
    position_mm: [365, -90]    # against the far end wall (x = 381)
    size_mm: [80, 95]
    facing_deg: 180            # parallel to the wall
  - name: elephant
    look: elephant
    bearing_deg: 180
    distance_mm: 300
    size_mm: [140, 110]
    marker: true
