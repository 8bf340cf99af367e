# The paper's arena with no objects at all: every view is floor and walls. Tests the pipeline's
# "nothing seen" path end to end (no object is ever in view, so the chance level is 0 and every
# exemplar is a "nothing seen" one), the bridge's recentre without a docking-marker object, and
# that nothing divides by the number of objects. A curious robot here should find no category
# worth a word.
#
# Arena, camera, robot and noise: the paper's. Frame: origin at the arena's centre, x towards
# heading 0 deg, y to its left, angles counter-clockwise.

objects: []
