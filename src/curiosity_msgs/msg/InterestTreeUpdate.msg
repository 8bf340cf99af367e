# What one turn changed in the interest tree, published on /curiosity/interest_tree_update after
# every turn (a failed turn too: then without regions). A full snapshot (InterestTree on
# /curiosity/interest_tree) comes only at turns 0, 1, 3, 7, ... (2^k - 1), at the run's last turn
# and when a subscriber matches; the tree at any other turn is the latest snapshot with the updates
# after it applied in order (curiosity_common.tree_updates.TreeState does it).

std_msgs/Header header              # stamp of the turn's Turn message
uint32 turn_index                   # the turn after which the tree is as updated
uint32 base_point_count             # the root's point_count of the tree this update applies to
Region[] regions                    # the nodes this turn changed (its point's path from the root)
                                    # and created (a split's children), by id; in each,
                                    # point_turn_indices lists only the points this update adds
                                    # to the node (all of them for a node it creates)
