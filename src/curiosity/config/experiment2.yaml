# The paper's experiment 2: cosine competence, variance-of-cosine split.
# The preset carries the algorithm's choices (curiosity_core.presets); every other parameter
# keeps the node's default (`ros2 param describe /curiosity <name>`). Add one here, or pass
# -p name:=value, to change it:
#   ros2 run curiosity curiosity --ros-args --params-file <this file> -p seed:=7
# Keyed /** so that the replay node (/curiosity_replay) takes the same file.
/**:
  ros__parameters:
    preset: experiment2
