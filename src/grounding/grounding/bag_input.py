# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A recorded run as the grounder's input: the turns, ground truth, final tree and words of a bag.

The wac node with `bag:=bags/<run-id>` and the offline commands (`ros2 run grounding evaluate
BAG`, `... categories BAG`) feed a Grounder from a run's bag (curiosity_bag.bag_reader, no
rclpy) exactly as the live node is fed from the topics: every turn whose status is OK and that
has an observed vector (a turn index kept once, the first), every GroundTruth in recorded order
(the latest of a frame counts), and the tree after the last turn (the latest snapshot with the
updates after it). So the evaluation equals the one a wac that followed the run live gives with
the same parameters. A resumed run's bag holds its own turns only: its parent's tree points are
counted as points without their turn.
"""

from dataclasses import dataclass, field
import json

from curiosity_bag.bag_reader import RunBag
from curiosity_common.status import STATUS_OK
from curiosity_common.topics import EVALUATION_TOPIC, GROUND_TRUTH_TOPIC, LEXICON_TOPIC

from .category_tree import CategoryTreeError
from .lexicon import Lexicon, LexiconError


@dataclass
class BagInput:
    """What a bag gave the grounder."""

    path: str
    run_id: str
    turns: int = 0                   # turns taken as exemplars
    turns_ignored: int = 0           # not OK, or without an observed vector
    turns_rejected: int = 0          # refused by the grounder (notes say why)
    ground_truths: int = 0
    tree_turn: object = None         # the turn of the final tree, None without a tree
    categories: int = 0
    lexicon: object = None           # the last recorded Lexicon, or None
    evaluation: object = None        # the last recorded evaluation (dict), or None
    notes: list = field(default_factory=list)

    def summary(self):
        """Return one line saying what was loaded."""
        tree = ('no interest tree' if self.tree_turn is None else
                f'the tree at turn {self.tree_turn} ({self.categories} categories)')
        rejected = f', {self.turns_rejected} refused' if self.turns_rejected else ''
        return (f'{self.path}: run {self.run_id}, {self.turns} turns ({self.turns_ignored} '
                f'failed or empty{rejected}), {self.ground_truths} ground truths, {tree}')


def load_bag(bag_dir, grounder):
    """
    Feed grounder the run recorded in bag_dir; return a BagInput.

    Raises curiosity_bag.errors.BagError for a bag that cannot be read (it names the file) and
    ValueError for a tree the grounder refuses.
    """
    run = RunBag(bag_dir)
    loaded = BagInput(path=str(bag_dir), run_id=run.run_id)
    for turn in run.turns():
        if int(turn.status) != STATUS_OK or len(turn.observed_vector) == 0:
            loaded.turns_ignored += 1
            continue
        dropped = grounder.turns_dropped
        try:
            loaded.notes += grounder.add_turn(int(turn.index), turn.observed_vector,
                                              int(turn.frame_index))
        except ValueError as error:
            loaded.turns_rejected += 1
            loaded.notes.append(f'turn ignored: {error}')
            continue
        loaded.turns += 1
        loaded.turns_rejected += grounder.turns_dropped - dropped
        loaded.turns -= grounder.turns_dropped - dropped
    for topic, _, message in run.messages({GROUND_TRUTH_TOPIC, LEXICON_TOPIC,
                                           EVALUATION_TOPIC}):
        if topic == GROUND_TRUTH_TOPIC:
            try:
                grounder.add_ground_truth(int(message.frame_index), list(message.object_names),
                                          list(message.image_area_fractions))
                loaded.ground_truths += 1
            except ValueError as error:
                loaded.notes.append(f'ground truth of frame {message.frame_index} ignored: '
                                    f'{error}')
        elif topic == LEXICON_TOPIC:
            try:
                loaded.lexicon = Lexicon.from_json(message.data)
            except LexiconError as error:
                loaded.notes.append(f'the recorded lexicon is ignored: {error}')
        else:
            try:
                loaded.evaluation = json.loads(message.data)
            except json.JSONDecodeError as error:
                loaded.notes.append(f'the recorded evaluation is not JSON ({error})')
    problems = []
    final = run.final_tree(problems)
    loaded.notes += problems
    if final is not None:
        turn_index, regions = final
        try:
            loaded.categories = len(grounder.set_tree(regions, turn_index))
        except CategoryTreeError as error:
            raise ValueError(f'{bag_dir}: the interest tree at turn {turn_index} is not a '
                             f'tree: {error}') from None
        loaded.tree_turn = int(turn_index)
    return loaded
