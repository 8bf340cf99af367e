# The arena the bridge runs in, published once at start-up and latched on /cozmo/arena, so that a
# recorder started later still records which layout the run used and its chance level.

std_msgs/Header header              # stamp when the bridge published it
string source                       # the layout file's path as the bridge read it ('' = not known)
string layout_yaml                  # the layout file's content, exactly as read ('' = not known)
string sha256                       # SHA-256 of layout_yaml's UTF-8 bytes, hex ('' = not known)
float64 object_in_view_share        # chance level: share of the grid's motor commands from which an object is in view, [0, 1]; NaN on the real robot
string[] object_names               # the layout's objects, in the file's order
float64[] object_shares             # per object_names entry: share of the grid's commands where it is the object in view (NaN on the real robot)
float64 grid_rotation_step_deg      # the grid: rotations at the centres of cells this wide over the rotation bounds, deg (NaN: no grid)
float64 grid_distance_step_mm       # distances at the centres of cells this wide over the distance bounds, mm (NaN: no grid)
uint32 grid_commands                # number of motor commands in the grid (0: no grid)
uint32 grid_refused_commands        # of them, those whose drive the arena refuses (counted as nothing in view)
