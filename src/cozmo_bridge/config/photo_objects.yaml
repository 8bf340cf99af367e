# Photos as objects: three pictures that installed packages ship (scikit-learn's flower and
# Chinese temple, matplotlib's portrait of Grace Hopper), cut to each object's aspect. Tests the
# embedder on natural images instead of drawn ones, objects that fill their whole rectangle (no
# transparent background), and an arena without a docking marker (the simulator's recentre does
# not need one; the real robot's would).
#
# Arena, camera, robot and noise: the paper's. Frame: origin at the arena's centre, x towards
# heading 0 deg, y to its left, angles counter-clockwise.

objects:
  - name: flower
    look: image
    image: sklearn.datasets:images/flower.jpg
    bearing_deg: 30
    distance_mm: 250
    size_mm: [110, 80]
  - name: temple
    look: image
    image: sklearn.datasets:images/china.jpg
    bearing_deg: 150
    distance_mm: 280
    size_mm: [120, 85]
  - name: grace_hopper
    look: image
    image: matplotlib:mpl-data/sample_data/grace_hopper.jpg
    bearing_deg: -90
    distance_mm: 200
    size_mm: [80, 100]
