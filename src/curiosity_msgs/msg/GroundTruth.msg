# Simulator ground truth for one camera frame: which objects are in view and how much of each.
# For evaluation only; the curiosity loop never reads it.

std_msgs/Header header          # same stamp and frame_id as the camera frame it describes
uint64 frame_index              # index of the frame it describes: captures count 0, 1, 2...; live stream frames from 2^40
string[] object_names           # objects of the layout that are at least partly in view
float32[] visible_fractions     # per object_names entry: fraction of the object's outline inside the frame, [0, 1]
float32[] image_area_fractions  # per object_names entry: fraction of the frame's pixels it covers, [0, 1]
RobotPose pose                  # the robot's true pose when the frame was captured
