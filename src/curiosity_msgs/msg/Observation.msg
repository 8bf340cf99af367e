# What perception made of one camera frame: the single salient object, if any, and its
# fixed-length sensory vector. Nothing seen = object_present false and a vector of -1s.

std_msgs/Header header              # stamp and frame_id of the camera frame it came from

bool object_present                 # true when the detector kept one salient object
float32[] sensory_vector            # the embedding (e.g. 1280-d EfficientNet, 519-d CLIP+, 384-d DINOv2, 1-d presence)
string encoder_name                 # embedder that produced sensory_vector, e.g. "efficientnet", "clip", "dinov2", "presence"
string detector_name                # detector that isolated the object, e.g. "threshold", "sam", "yolo"

sensor_msgs/RegionOfInterest box    # bounding box of the object in the frame, pixels (all 0 when none)
float32 detection_confidence        # detector confidence in [0, 1] (1 for detectors without a score)
float32 mask_area_fraction          # object pixels / frame pixels, in [0, 1] (box area for box-only detectors)
float32 mask_mean_pixel_value       # mean 8-bit pixel value inside the mask or box, in [0, 255] (the paper's 191.25 rule)

uint64 frame_index                  # index of the source frame in its stream (0 when unknown)
sensor_msgs/Image frame             # the source frame itself; empty (width 0) when the sender did not attach it
