# One action/perception turn of the curiosity loop, as published on /curiosity/turn and recorded.

# Outcome of the turn.
uint8 STATUS_OK = 0                 # motion, perception and both model updates done
uint8 STATUS_MOTION_FAILED = 1      # the bridge rejected or aborted the motion
uint8 STATUS_MOTION_TIMEOUT = 2     # the bridge did not answer within the time-out (after retries)
uint8 STATUS_PERCEPTION_FAILED = 3  # perception answered with an error
uint8 STATUS_PERCEPTION_TIMEOUT = 4 # perception did not answer within the time-out (after retries)
uint8 STATUS_INVALID_OBSERVATION = 5 # the observation was malformed (NaN, wrong length); not learned from

uint64 NO_FRAME = 18446744073709551615 # frame_index of a turn whose motion gave no result: no real frame has it

std_msgs/Header header              # stamp when the turn completed
uint32 index                        # turn number, from 0
uint64 seed                         # the run's seed, repeated on every turn so that a bag stands alone

MotorCommand goal                   # the motor goal the interest model chose
bool goal_was_random                # true when epsilon-greedy drew a random leaf (exploration)
MotorCommand executed               # what the robot reports it did (turns drift by up to 2 deg)
RobotPose capture_pose              # pose when the frame was captured
RobotPose final_pose                # pose at the end of the motion (after the return and any recentre); without a motion result, the pose the turn started from
uint64 frame_index                  # index of the captured frame in the camera stream (pairs with GroundTruth); NO_FRAME without one

float32[] predicted_vector          # sensory vector the sensorimotor model (LWLR) predicted for the goal
float32[] observed_vector           # sensory vector perception returned (-1s = nothing seen)
bool object_present                 # perception kept a salient object
string encoder_name                 # embedder of observed_vector

float64 competence                  # competence of the prediction, exp(-2 * cosine distance) or Euclidean form, in [0, 1]
uint32 region_id                    # id of the interest-tree leaf the goal was sampled in
int32 category_id                   # stable category id of that leaf (-1 when unknown)
float64 learning_progress           # learning progress of that leaf after the update
uint32 region_count                 # number of leaves (categories) after the update

float64 motion_time_s               # wall time of the motion action (goal sent to result)
float64 perception_time_s           # wall time of the Perceive call
float64 model_time_s                # wall time of the prediction and both model updates

uint8 status                        # one of the STATUS_ constants above
string status_message               # human-readable detail of a status other than STATUS_OK; also what happened before the turn (the bridge restarted)
