# Two objects close together: the cat and a duck 22 deg apart at the same distance (250 mm),
# so most views of one show the other too. Tests the one object-in-view rule (the object that
# covers most of the frame) where it matters, the detector's isolation of one object among two,
# and whether the categories still split the pair apart. The elephant stays behind the robot as
# in the paper, with the docking marker.
#
# Arena, camera, robot and noise: the paper's. Frame: origin at the arena's centre, x towards
# heading 0 deg, y to its left, angles counter-clockwise.

objects:
  - name: toy_cat
    look: cat
    bearing_deg: 40
    distance_mm: 250
    size_mm: [80, 95]
  - name: duck
    look: duck
    bearing_deg: 62            # 22 deg from the cat: inside one 56.5 deg field of view
    distance_mm: 250
    size_mm: [90, 75]
  - name: elephant
    look: elephant
    bearing_deg: 180
    distance_mm: 300
    size_mm: [140, 110]
    marker: true
