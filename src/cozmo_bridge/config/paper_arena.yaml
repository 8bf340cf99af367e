# The arena of the paper (Henry et al., "Unsupervised, Bottom-up Category Discovery for Symbol
# Grounding with a Curious Robot"): 762 x 508 mm, white floor and walls, the robot at the centre
# facing 0 deg, a toy cat near +55 deg and an elephant near +-180 deg. The elephant carries the
# docking marker the robot recentres on.
#
# Frame: origin at the arena's centre, x towards heading 0 deg, y to its left, angles
# counter-clockwise. Every key is optional but the objects' name, look, position and size.

arena:
  size_mm: [762, 508]          # x by y
  wall_height_mm: 150
  # "White" as Cozmo's camera sees it: a reddish hue (mean pixel value about 190).
  floor_rgb: [214, 184, 176]
  wall_rgb: [200, 170, 163]
  outside_rgb: [140, 128, 124] # the room above the walls

camera:
  width_px: 320                # QVGA, as Cozmo streams
  height_px: 240
  horizontal_fov_deg: 56.5     # Cozmo's camera (its SDK's camera config)
  height_mm: 45                # above the floor
  forward_mm: 0                # ahead of the turning centre
  head_angle_deg: 0            # pitch, Cozmo's range [-25, 44.5]

robot:
  turn_drift_deg: 2.0          # every turn lands within +-2 deg of its goal (turn_in_place)
  drive_noise_mm: 1.0          # every straight drive lands within +-1 mm
  turn_speed_dps: 90           # speeds used when the simulator runs in real time
  drive_speed_mmps: 50
  radius_mm: 30                # a drive must keep the robot this far from the walls

noise:
  pixel_sigma: 4.0             # sensor noise, grey levels
  brightness_sigma: 0.03       # per-frame lighting change, relative
  vignetting: 0.12             # darkening at the frame's corners, relative

objects:
  - name: toy_cat
    look: cat                  # drawn: a ginger tabby sitting, facing the robot
    bearing_deg: 55
    distance_mm: 230
    size_mm: [80, 95]          # width, height
  - name: elephant
    look: elephant             # drawn: a grey elephant, side view, docking marker on its front
    bearing_deg: 180
    distance_mm: 300
    size_mm: [140, 110]
    marker: true
  # A photo from a package's data also works as an object's look, e.g.:
  # - name: flower
  #   look: image
  #   image: sklearn.datasets:images/flower.jpg
  #   position_mm: [250, -150]
  #   size_mm: [90, 70]
