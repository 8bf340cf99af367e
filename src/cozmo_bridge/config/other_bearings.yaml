# The paper's two objects at other bearings and distances, and a third: the cat near (150 mm) at
# -30 deg, the elephant far (350 mm) nearly ahead at +20 deg, a duck behind the robot's right
# (-140 deg, 280 mm). Tests that nothing depends on the paper's two bearings (55 and 180 deg):
# the tree must find the objects where they are, and a near object fills more of the frame
# (larger image-area fractions, a larger share of the drive range that sees it).
#
# Arena, camera, robot and noise: the paper's. Frame: origin at the arena's centre, x towards
# heading 0 deg, y to its left, angles counter-clockwise.

objects:
  - name: toy_cat
    look: cat
    bearing_deg: -30           # near and to the right
    distance_mm: 150
    size_mm: [80, 95]
  - name: elephant
    look: elephant
    bearing_deg: 20            # far, nearly straight ahead, by the end wall
    distance_mm: 350
    size_mm: [140, 110]
    marker: true
  - name: duck
    look: duck
    bearing_deg: -140          # behind, to the right
    distance_mm: 280
    size_mm: [90, 75]
