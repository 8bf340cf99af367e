# The paper's experiment2 (DESIGN.md section 1): cosine competence, variance_cosine split.
# Sensory space: CLIP+ or the default embedder; the length comes from the first observation.
# ros2 run curiosity_core curiosity --ros-args --params-file <this file>
/curiosity:
  ros__parameters:
    preset: experiment2
    mode: live
    turns: 300
    seed: 0
    rotation_bounds_deg: [-180.0, 180.0]
    distance_bounds_mm: [-80.0, 80.0]
    max_points_per_region: 30
    max_depth: 20
    epsilon: 0.1
    progress_window: 10
    split_rule: variance_cosine
    competence: cosine
    k: 10
    sigma: 20.0
    sensory_dim: 0
    action_timeout_s: 60.0
    service_timeout_s: 10.0
    retries: 1
    return_to_centre: true
