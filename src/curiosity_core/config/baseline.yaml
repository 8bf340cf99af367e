# The paper's baseline (DESIGN.md section 1): euclidean_exp competence, best_interest split.
# Sensory space: presence 1/-1 from the detector (perception embedder:=presence).
# ros2 run curiosity_core curiosity --ros-args --params-file <this file>
/curiosity:
  ros__parameters:
    preset: baseline
    mode: live
    turns: 300
    seed: 0
    rotation_bounds_deg: [-180.0, 180.0]
    distance_bounds_mm: [-80.0, 80.0]
    max_points_per_region: 30
    max_depth: 20
    epsilon: 0.1
    progress_window: 10
    split_rule: best_interest
    competence: euclidean_exp
    k: 10
    sigma: 20.0
    sensory_dim: 1
    action_timeout_s: 60.0
    service_timeout_s: 10.0
    retries: 1
    return_to_centre: true
