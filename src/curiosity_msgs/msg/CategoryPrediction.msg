# The grounder's (WAC) answer for one observation: the most confident category and its word.

std_msgs/Header header              # stamp of the observation that was classified
int32 category_id                   # most confident category; -1 when no classifier is trained yet
string word                         # word a teacher attached to that category; empty when none
float64 confidence                  # probability of category_id's classifier, [0, 1]
int32[] ranked_category_ids         # all scored categories, most confident first
float64[] ranked_confidences        # their probabilities, same order
