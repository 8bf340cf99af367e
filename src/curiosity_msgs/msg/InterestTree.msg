# A snapshot of the whole interest tree after a turn, published on /curiosity/interest_tree at turns
# 0, 1, 3, 7, ... (2^k - 1), at the last turn of a run and when a subscriber matches; every turn's
# change is an InterestTreeUpdate on /curiosity/interest_tree_update.

std_msgs/Header header              # stamp of the snapshot
uint32 turn_index                   # the last turn included in the tree
string split_rule                   # "best_interest", "variance_cosine", "median" or "middle"
uint32 max_points_per_region        # a leaf holding more points than this splits
uint32 max_depth                    # leaves at this depth never split
uint32 progress_window              # number of latest competences the progress is computed over
string[] axis_names                 # motor axes in bound order, e.g. ["rotation_deg", "distance_mm"]
Region[] regions                    # every node, the root first, parents before children
