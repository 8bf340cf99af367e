# One node of the interest tree: a box of the motor space with the points that fell in it.

uint32 id                           # node id, unique within the tree, stable across snapshots
int32 parent_id                     # id of the parent node; -1 for the root
int32 lower_child_id                # id of the child below split_value; -1 for a leaf
int32 upper_child_id                # id of the child at or above split_value; -1 for a leaf
uint32 depth                        # 0 for the root
bool is_leaf                        # leaves are the unlabeled categories
int32 category_id                   # stable category id of a leaf; -1 for an inner node

float64[] lower_bounds              # box lower corner, one per motor axis (rotation_deg, distance_mm)
float64[] upper_bounds              # box upper corner, one per motor axis
int8 split_axis                     # motor axis index this node was split on; -1 for a leaf
float64 split_value                 # split position on split_axis, in that axis' unit; 0 for a leaf

uint32 point_count                  # number of points (turns) inside the box
uint32[] point_turn_indices         # the turn indices of those points, oldest first
float64 learning_progress           # |mean(newer half) - mean(older half)| of its last window of competences
float64 max_leaf_progress           # its own progress for a leaf, else the max over its leaves
