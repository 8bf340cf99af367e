# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The names of the graph's topics, services and actions, and the camera's frame id."""

CAMERA_TOPIC = '/cozmo/camera/image_raw'
POSE_TOPIC = '/cozmo/pose'
GROUND_TRUTH_TOPIC = '/cozmo/ground_truth'
ARENA_TOPIC = '/cozmo/arena'
EXECUTE_MOTION_ACTION = '/cozmo/execute_motion'
RECENTRE_ACTION = '/cozmo/recentre'
SET_POSE_SERVICE = '/cozmo/set_pose'

PERCEIVE_SERVICE = '/perception/perceive'
LIVE_OBSERVATION_TOPIC = '/perception/observation'

RUN_INFO_TOPIC = '/curiosity/run_info'
TURN_TOPIC = '/curiosity/turn'
TREE_TOPIC = '/curiosity/interest_tree'
TREE_UPDATE_TOPIC = '/curiosity/interest_tree_update'
OBSERVATION_TOPIC = '/curiosity/observation'
FRAME_TOPIC = '/curiosity/frame'
REPLAY_TREE_TOPIC = '/curiosity/replay/interest_tree'

LEXICON_TOPIC = '/grounding/lexicon'
EVALUATION_TOPIC = '/grounding/evaluation'
CLASSIFY_SERVICE = '/grounding/classify'
LABEL_CATEGORY_SERVICE = '/grounding/label_category'
EVALUATE_SERVICE = '/grounding/evaluate'
CATEGORIES_SERVICE = '/grounding/categories'
# The live view's (curiosity_viz annotator): each turn's frame, annotated.
ANNOTATED_IMAGE_TOPIC = '/curiosity/annotated_image'

CAMERA_FRAME_ID = 'cozmo_camera'
