# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The agent's state as curiosity_msgs messages: the tree snapshot and update, the Turn."""

from curiosity_msgs.msg import InterestTree, InterestTreeUpdate, MotorCommand, Region, Turn


def tree_message(config, agent, turn_index, stamp):
    """Return the InterestTree snapshot of agent after turn_index."""
    tree = InterestTree(turn_index=turn_index, split_rule=config.split_rule,
                        max_points_per_region=config.max_points_per_region,
                        max_depth=config.max_depth, progress_window=config.progress_window,
                        axis_names=list(config.axis_names),
                        regions=[Region(**r) for r in agent.regions()])
    tree.header.stamp = stamp
    return tree


def tree_update_message(agent, mark, turn_index, stamp):
    """Return the InterestTreeUpdate of what agent's tree changed since tree_mark() gave mark."""
    update = InterestTreeUpdate(turn_index=turn_index, base_point_count=mark[1],
                                regions=[Region(**r) for r in agent.regions_since(mark)])
    update.header.stamp = stamp
    return update


def turn_message(record, stamp):
    """Return the Turn of a curiosity_core.turn_loop.TurnRecord."""
    turn = Turn(index=record.index, seed=record.seed,
                goal=MotorCommand(rotation_deg=record.goal[0], distance_mm=record.goal[1]),
                goal_was_random=record.goal_was_random, region_id=record.region_id,
                category_id=record.category_id, status=record.status,
                status_message=record.status_message, object_present=record.object_present,
                encoder_name=record.encoder_name, competence=record.competence,
                learning_progress=record.learning_progress, region_count=record.region_count,
                motion_time_s=record.motion_time_s,
                perception_time_s=record.perception_time_s, model_time_s=record.model_time_s)
    if record.predicted_vector is not None:
        turn.predicted_vector = record.predicted_vector
    if record.observed_vector is not None:
        turn.observed_vector = record.observed_vector
    if record.final_pose is not None:
        turn.final_pose = record.final_pose
    if record.motion is not None:
        turn.executed = record.motion.executed
        turn.capture_pose = record.motion.capture_pose
        turn.frame_index = record.motion.frame_index
    else:
        turn.frame_index = Turn.NO_FRAME    # 0 would be a real frame's index (turn 0's)
    turn.header.stamp = stamp
    return turn
