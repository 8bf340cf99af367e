# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# The preset 'baseline' for the perception and wac nodes of launch/experiment.launch.xml: what it
# sets past their defaults (curiosity_bringup.experiment_plan). Nothing: the paper's set-up is
# the nodes' defaults, and the detector, embedder and checkpoints come from the launch
# arguments. The curiosity node's preset is src/curiosity/config/baseline.yaml.
/**:
  ros__parameters: {}
