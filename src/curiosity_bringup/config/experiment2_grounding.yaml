# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# The preset 'experiment2_grounding' (ours) for the perception and wac nodes of
# launch/experiment.launch.xml: what it sets past their defaults, OUR_PERCEPTION and OUR_WAC of
# curiosity_bringup.experiment_plan (docs/grounding.md says how they were chosen). The file goes
# to both nodes; each reads its own section. The curiosity node's preset is
# src/curiosity/config/experiment2_grounding.yaml.
/perception:
  ros__parameters:
    positional_features: true
    nothing_seen: embed_frame
    view_layout: true
/wac:
  ros__parameters:
    scale_features: true
    negatives: all
    negative_ratio: 50.0
    confidence: calibrated
