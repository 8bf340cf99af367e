# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `replay` node: rebuilds the agent from a run's recorded turns and checks its regions.

It learns from the turns on `turn_topic` (e.g. a played bag's /curiosity/turn), compares its
regions with every recorded snapshot on `tree_topic` and every recorded update on
`tree_update_topic` (curiosity_core.replay), logs each snapshot's verdict and any update that
differs, and publishes its own tree on /curiosity/replay/interest_tree after each snapshot
check. Give it the recorded run's preset and seed (the bag's metadata names both).
"""


from curiosity.messages import tree_message
from curiosity.parameters import agent_config, agent_specs, declare
from curiosity_common.ros.node_main import run_node
from curiosity_common.ros.qos import TREE_QOS, TURN_QOS
from curiosity_common.topics import REPLAY_TREE_TOPIC, TREE_TOPIC, TREE_UPDATE_TOPIC, TURN_TOPIC
from curiosity_common.tree_updates import region_dict
from curiosity_core.agent import warm_up
from curiosity_core.replay import ReplayChecker
from curiosity_msgs.msg import InterestTree, InterestTreeUpdate, Turn
from rclpy.node import Node


class ReplayNode(Node):
    """Learns from recorded turns and compares its regions with the recorded snapshots."""

    def __init__(self):
        super().__init__('curiosity_replay')
        p = declare(self, agent_specs() + [
            ('turn_topic', TURN_TOPIC, 'topic of the recorded turns', {}),
            ('tree_topic', TREE_TOPIC, 'topic of the recorded interest-tree snapshots', {}),
            ('tree_update_topic', TREE_UPDATE_TOPIC,
             "topic of the recorded interest-tree updates (each turn's changes)", {}),
        ])
        self.preset, self.seed = p['preset'], p['seed']
        self.config = agent_config(p)
        warm_up()
        self.checker = ReplayChecker(self.config, self.seed)
        self._tree_publisher = self.create_publisher(InterestTree, REPLAY_TREE_TOPIC, TREE_QOS)
        self._turns = self.create_subscription(Turn, p['turn_topic'], self._on_recorded_turn,
                                               TURN_QOS)
        self._trees = self.create_subscription(InterestTree, p['tree_topic'],
                                               self._on_recorded_tree, TREE_QOS)
        self._updates = self.create_subscription(
            InterestTreeUpdate, p['tree_update_topic'], self._on_recorded_update, TURN_QOS)
        self.get_logger().info(
            f"replay up, preset '{self.preset}', seed {self.seed}: rebuilding from "
            f"{p['turn_topic']}, checking against {p['tree_topic']} and "
            f"{p['tree_update_topic']}")

    def _on_recorded_turn(self, turn):
        refused, duplicates = len(self.checker.refused), len(self.checker.duplicates)
        gaps = len(self.checker.gaps)
        checks = self.checker.on_turn(turn.index, turn.status == Turn.STATUS_OK,
                                      [turn.goal.rotation_deg, turn.goal.distance_mm],
                                      list(turn.predicted_vector), list(turn.observed_vector),
                                      turn.competence)
        # Only what this turn added: a real turn after a refused copy of it says nothing.
        for index, reason in self.checker.refused[refused:]:
            self.get_logger().warning(f'replay: turn {index} refused: {reason}')
        for index, reason in self.checker.duplicates[duplicates:]:
            self.get_logger().warning(f'replay: turn {index}: {reason}')
        for first, last in self.checker.gaps[gaps:]:
            turns = f'turn {first}' if first == last else f'turns {first}-{last}'
            self.get_logger().error(
                f'replay: {turns} never arrived (turn {turn.index} did), so no tree from here on '
                'can match: was the bag played before this node was up, or its first messages '
                'sent before discovery matched them? Start the replay node again and play the '
                'bag once it is up (ros2 bag play waits --wait-for-subscribers for it)')
        self._report(checks)

    def _on_recorded_tree(self, tree):
        mismatch = [f'{name} {mine} recorded {theirs}' for name, mine, theirs in (
            ('split_rule', self.config.split_rule, tree.split_rule),
            ('max_points_per_region', self.config.max_points_per_region,
             tree.max_points_per_region),
            ('progress_window', self.config.progress_window, tree.progress_window))
            if mine != theirs]
        if mismatch:
            self.get_logger().warning('replay: parameters differ from the recording: '
                                      + '; '.join(mismatch))
        self._report(self.checker.on_snapshot(tree.turn_index,
                                              [region_dict(r) for r in tree.regions]))

    def _on_recorded_update(self, update):
        self._report(self.checker.on_update(update.turn_index, update.base_point_count,
                                            [region_dict(r) for r in update.regions]))

    def _report(self, checks):
        for check in checks:
            if check.matches and check.update:
                continue
            if check.matches:
                self.get_logger().info(f'replay: regions at turn {check.turn_index} match '
                                       f'({check.regions} regions)')
            else:
                self.get_logger().warning(
                    f"replay: {'the update of' if check.update else 'regions at'} turn "
                    f'{check.turn_index} differ: ' + '; '.join(check.problems[:3]))
        snapshots = [check for check in checks if not check.update]
        if snapshots:
            self._tree_publisher.publish(tree_message(
                self.config, self.checker.agent, snapshots[-1].turn_index,
                self.get_clock().now().to_msg()))

    def finish(self):
        """Return a one-line account of the replay, for the shutdown line."""
        snapshots = [c for c in self.checker.checks if not c.update]
        updates = [c for c in self.checker.checks if c.update]
        return (f'replay: {len(self.checker.processed)} turns, '
                f'{sum(c.matches for c in snapshots)}/{len(snapshots)} snapshots and '
                f'{sum(c.matches for c in updates)}/{len(updates)} updates match, '
                f'{len(self.checker.pending)} not compared'
                + (f', {sum(b - a + 1 for a, b in self.checker.gaps)} turns never arrived'
                   if self.checker.gaps else ''))


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('replay', ReplayNode, args)
