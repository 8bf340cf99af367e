# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `wac` node: Words-as-Classifiers over the categories the curiosity loop discovers.

Follows /curiosity/turn (each turn's observed vector is an exemplar), /curiosity/interest_tree
and /curiosity/interest_tree_update (which turns each category, a leaf, holds now: a snapshot
now and then and each turn's change, rebuilt by curiosity_common.tree_updates.TreeState) and
/cozmo/ground_truth (what each frame shows, for the evaluation only). The category tree is
rebuilt when a split adds categories and before a request, not at every turn (a rebuild costs
O(tree)). The classifiers retrain lazily, on the next request after the data
changed. Serves /grounding/classify (curiosity_msgs/srv/Classify), /grounding/label_category
(curiosity_msgs/srv/LabelCategory) and /grounding/evaluate (std_srvs/srv/Trigger: the Markdown
report in its message, the JSON on /grounding/evaluation). The words are published, latched, as
JSON on /grounding/lexicon (so a recorded run keeps them) and kept in `lexicon_file` if given.
/grounding/categories (std_srvs/srv/Trigger) answers the table of the current categories (id,
word, motor region, exemplars, majority object: grounding.categories), to pick ids to label.

With `bag:=bags/<run-id>` the node serves a recorded run instead: it loads the bag's turns,
ground truth, final tree and words (grounding.bag_input) before serving, and follows no run
topic (a wac started after the run, or on another machine, gets the run whole).

The algorithms live in grounding.grounder / wac / evaluation / lexicon; this file only adapts
them to ROS. Bad input gets success false and a message naming the fault; nothing changes.

Every refused turn and tree is logged as a warning naming the fault (identical repeats within
5 s are counted, not logged, and the count is logged later). The vector length of a run is fixed
by the first 3 turns that agree on one (grounding.grounder); a turn index arriving again is
refused unless identical. A NUL in a word never reaches this node: the client's rclpy cuts the
string there before it is sent.
"""

import json
import pathlib
import sys
import time

from curiosity_bag.errors import BagError

from curiosity_common.ros.node_main import run_node
from curiosity_common.ros.parameters import float_range, int_range
from curiosity_common.ros.qos import LATCHED_QOS, TURN_QOS
from curiosity_common.topics import (CATEGORIES_SERVICE, CLASSIFY_SERVICE, EVALUATE_SERVICE,
                                     EVALUATION_TOPIC, GROUND_TRUTH_TOPIC,
                                     LABEL_CATEGORY_SERVICE, LEXICON_TOPIC, TREE_TOPIC,
                                     TREE_UPDATE_TOPIC, TURN_TOPIC)
from curiosity_common.tree_updates import TreeState, TreeUpdateError
from curiosity_msgs.msg import GroundTruth, InterestTree, InterestTreeUpdate, Turn
from curiosity_msgs.srv import Classify, LabelCategory
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
import rclpy.logging
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String
from std_srvs.srv import Trigger

from .bag_input import load_bag
from .categories import category_rows, render_categories
from .category_tree import CategoryTreeError
from .grounder import Grounder, GroundingParameters
from .lexicon import Lexicon, LexiconError
from .options import CHOICES, RANGES
from .repeats import RepeatFilter
from .report import render_markdown
from .wac import check_C_grid, check_choice, NotTrainedError

# The bridge publishes ground truth per frame, reliable; a deeper queue here than its 50, so a
# retraining wac does not lose frames' truths.
GROUND_TRUTH_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                              history=HistoryPolicy.KEEP_LAST)

TUNABLE = ('negative_ratio', 'min_exemplars', 'test_fraction', 'seed', 'C', 'scale_features',
           'select_C', 'C_grid', 'cv_folds', 'negatives', 'confidence', 'calibration')
# The string parameters whose value must be one of a list (rclpy's descriptors cannot say so)
# are grounding.options.CHOICES; the numbers' ranges grounding.options.RANGES.


class WacNode(Node):
    """Keeps exemplars per category, trains WAC, serves classify / label / evaluate."""

    def __init__(self):
        super().__init__('wac')
        self._declare_parameters()
        lexicon = self._load_lexicon()
        self.grounder = Grounder(self._grounding_parameters(), lexicon)
        self.turns_ignored = 0
        self.turns_rejected = 0
        self._turn_warnings = RepeatFilter(window_s=5.0)
        self._last_retrain = 0
        self.add_on_set_parameters_callback(self._on_parameters_set)

        self._lexicon_pub = self.create_publisher(String, LEXICON_TOPIC, LATCHED_QOS)
        self._evaluation_pub = self.create_publisher(String, EVALUATION_TOPIC,
                                                     LATCHED_QOS)
        self._tree_state = TreeState()
        self._tree_built = None          # the TreeState.changes the grounder's tree is of
        self._tree_gap_warned = False
        bag = self.get_parameter('bag').value
        if bag:
            following = self._load_bag(bag, lexicon_given=bool(
                self.get_parameter('lexicon_file').value))
        else:
            following = 'following /curiosity/turn and /curiosity/interest_tree(_update)'
            self._turns = self.create_subscription(Turn, TURN_TOPIC, self._on_turn, TURN_QOS)
            self._trees = self.create_subscription(
                InterestTree, TREE_TOPIC, self._on_tree, LATCHED_QOS)
            self._tree_updates = self.create_subscription(
                InterestTreeUpdate, TREE_UPDATE_TOPIC, self._on_tree_update, TURN_QOS)
            self._truth = self.create_subscription(
                GroundTruth, GROUND_TRUTH_TOPIC, self._on_ground_truth, GROUND_TRUTH_QOS)
        self.create_service(Classify, CLASSIFY_SERVICE, self._classify)
        self.create_service(LabelCategory, LABEL_CATEGORY_SERVICE, self._label)
        self.create_service(Trigger, EVALUATE_SERVICE, self._evaluate)
        self.create_service(Trigger, CATEGORIES_SERVICE, self._categories)
        self._publish_lexicon()
        self.get_logger().info(
            f'wac up; {following}; {len(self.grounder.lexicon)} words; serving '
            f'/grounding/classify, /grounding/label_category, /grounding/evaluate, '
            f'{CATEGORIES_SERVICE}')

    def _load_bag(self, bag, lexicon_given):
        """Feed the grounder a recorded run; return what the start-up line says of it."""
        try:
            loaded = load_bag(bag, self.grounder)
        except (BagError, ValueError) as error:
            raise ValueError(f"parameter 'bag': {error}") from None
        for note in loaded.notes:
            self.get_logger().warning(f'{bag}: {note}')
        self.turns_ignored, self.turns_rejected = loaded.turns_ignored, loaded.turns_rejected
        words = ''
        if loaded.lexicon is not None and len(loaded.lexicon) and not lexicon_given:
            self.grounder.lexicon = loaded.lexicon
            words = f', its {len(loaded.lexicon)} recorded words'
        return (f'serving the recorded run {loaded.summary()}{words}; following no run '
                'topic')

    # -- parameters ---------------------------------------------------------------------------

    def _declare_parameters(self):
        self.declare_parameter('negative_ratio', 1.0, ParameterDescriptor(
            description='negatives sampled per positive exemplar, nearest categories first',
            floating_point_range=float_range(*RANGES['negative_ratio'])))
        self.declare_parameter('min_exemplars', 2, ParameterDescriptor(
            description='a category with fewer exemplars gets no classifier',
            integer_range=int_range(*RANGES['min_exemplars'])))
        self.declare_parameter('test_fraction', 0.2, ParameterDescriptor(
            description="share of each category's exemplars held out by the evaluation",
            floating_point_range=float_range(*RANGES['test_fraction'])))
        self.declare_parameter('seed', 0, ParameterDescriptor(
            description='seed of every random choice (negatives, split, shuffled baseline)',
            integer_range=int_range(*RANGES['seed'])))
        self.declare_parameter('C', 1.0, ParameterDescriptor(
            description='inverse L2 regularisation strength of each logistic regression',
            floating_point_range=float_range(*RANGES['C'])))
        defaults = GroundingParameters()
        self.declare_parameter('scale_features', defaults.scale_features, ParameterDescriptor(
            description='standardise the features (one scaler over the training rows) before '
                        'the classifiers; false = raw vectors (the paper)'))
        self.declare_parameter('select_C', defaults.select_C, ParameterDescriptor(
            description="'fixed' = every classifier uses C (the paper); 'cv' = per classifier "
                        'the C of C_grid with the best cross-validated log-loss over its '
                        'training rows'))
        self.declare_parameter('C_grid', list(defaults.C_grid), ParameterDescriptor(
            description="the Cs select_C 'cv' chooses from (each > 0)"))
        self.declare_parameter('cv_folds', defaults.cv_folds, ParameterDescriptor(
            description="folds of the cross-validations (select_C 'cv', confidence "
                        "'calibrated'); fewer when a class has fewer rows",
            integer_range=int_range(*RANGES['cv_folds'])))
        self.declare_parameter('negatives', defaults.negatives, ParameterDescriptor(
            description="where negatives come from: 'rings' = nearest categories first (the "
                        "paper), 'all' = uniformly from every other category, 'mix' = half "
                        'each'))
        self.declare_parameter('confidence', defaults.confidence, ParameterDescriptor(
            description="'max' = the best one-vs-rest probability (the paper), 'normalised' = "
                        "it over the sum of all, 'calibrated' = P(right) learnt by "
                        'cross-validation within the training rows'))
        self.declare_parameter('calibration', defaults.calibration, ParameterDescriptor(
            description="calibrator of confidence 'calibrated': 'sigmoid' (Platt) or "
                        "'isotonic'"))
        self._check_options({name: self.get_parameter(name).value for name in TUNABLE})
        self.declare_parameter('lexicon_file', '', ParameterDescriptor(
            description='JSON (or YAML) file the words are loaded from at start and saved to '
                        'after each label; empty = words kept in memory and on the topic only',
            read_only=True))
        self.declare_parameter('bag', '', ParameterDescriptor(
            description="a run's bag folder (bags/<run-id>) to serve instead of the live "
                        'topics: its turns, ground truth, final tree and (without '
                        'lexicon_file) words are loaded at start; empty = follow the run live',
            read_only=True))

    @staticmethod
    def _check_options(values):
        """Raise ValueError naming the parameter when a choice or the C grid is not valid."""
        for name, choices in CHOICES.items():
            if name in values:
                try:
                    check_choice(name, values[name], choices)
                except ValueError as error:
                    raise ValueError(f"parameter '{name}': {error}") from None
        if 'C_grid' in values:
            try:
                check_C_grid(values['C_grid'])
            except ValueError as error:
                raise ValueError(f"parameter 'C_grid': {error}") from None

    def _grounding_parameters(self, overrides=None):
        values = {name: self.get_parameter(name).value for name in TUNABLE}
        values.update(overrides or {})
        values['C_grid'] = tuple(float(c) for c in values['C_grid'])
        return GroundingParameters(**values)

    def _on_parameters_set(self, parameters):
        # Ranges and types are enforced by rclpy from the descriptors, the choices here; the
        # next request retrains.
        changes = {p.name: p.value for p in parameters if p.name in TUNABLE}
        try:
            self._check_options(changes)
        except ValueError as error:
            return SetParametersResult(successful=False, reason=str(error))
        if changes:
            self.grounder.parameters = self._grounding_parameters(changes)
        return SetParametersResult(successful=True)

    def _load_lexicon(self):
        path = self.get_parameter('lexicon_file').value
        if not path:
            return Lexicon()
        path = pathlib.Path(path)
        if not path.exists():
            self.get_logger().info(f'lexicon file {path} does not exist yet; starting empty')
            return Lexicon()
        try:
            lexicon = Lexicon.load(path)
        except LexiconError as error:
            raise ValueError(f"parameter 'lexicon_file': {error}") from None
        self.get_logger().info(f'{len(lexicon)} words loaded from {path}')
        return lexicon

    # -- topics -------------------------------------------------------------------------------

    def _on_turn(self, turn):
        if turn.status != Turn.STATUS_OK or len(turn.observed_vector) == 0:
            self.turns_ignored += 1     # the curiosity loop did not learn from it either
            return
        dropped = self.grounder.turns_dropped
        try:
            notes = self.grounder.add_turn(turn.index, turn.observed_vector, turn.frame_index)
        except ValueError as error:
            self.turns_rejected += 1
            self._warn_turn(f'turn ignored: {error}')
            return
        self.turns_rejected += self.grounder.turns_dropped - dropped
        for note in notes:
            self._warn_turn(note)

    def _warn_turn(self, text):
        # Every refused turn gets its line; only identical repeats are held back (and counted).
        for line in self._turn_warnings.lines(text, time.monotonic()):
            self.get_logger().warning(line)

    def _on_tree(self, tree):
        if self._tree_state.ready and tree.regions and \
                tree.regions[0].point_count < self._tree_state.point_count:
            return                      # older than the tree the updates brought
        if self._use_tree(tree.regions, tree.turn_index):
            self._tree_state.apply_snapshot(tree.turn_index, tree.regions)
            self._tree_built = self._tree_state.changes
            self._tree_gap_warned = False

    def _on_tree_update(self, update):
        state = self._tree_state
        known = len(state.regions_by_id)
        if not state.ready:
            return                      # joined mid-run: the latched snapshot is on its way
        try:
            state.apply_update(update.turn_index, update.base_point_count, update.regions)
        except TreeUpdateError as error:
            if not self._tree_gap_warned:   # once per gap: the next snapshot closes it
                self._tree_gap_warned = True
                self.get_logger().warning(f'interest-tree update ignored: {error}; waiting '
                                          'for the next snapshot')
            return
        if len(state.regions_by_id) != known:
            self._sync_tree()           # a split: new categories

    def _sync_tree(self):
        """Bring the grounder's category tree up to the tree held (before it is used)."""
        state = self._tree_state
        if state.ready and self._tree_built != state.changes:
            self._tree_built = state.changes
            self._use_tree(state.regions(), state.turn_index)

    def _use_tree(self, regions, turn_index):
        before = self.grounder.categories
        try:
            categories = self.grounder.set_tree(regions, turn_index)
        except CategoryTreeError as error:
            kept = ('no tree yet' if self.grounder.tree is None else
                    f'the tree of turn {self.grounder.tree.turn_index} stays in use')
            self.get_logger().warning(
                f'interest tree at turn {turn_index} ignored ({kept}): {error}')
            return False
        if categories != before or self.grounder.tree.turn_index == 0:
            self.get_logger().info(f'categories at turn {turn_index}: {categories}')
        return True

    def _on_ground_truth(self, truth):
        try:
            self.grounder.add_ground_truth(truth.frame_index, truth.object_names,
                                           truth.image_area_fractions)
        except ValueError as error:
            self.get_logger().warning(f'ground truth of frame {truth.frame_index} ignored: '
                                      f'{error}', throttle_duration_sec=5.0)

    def _publish_lexicon(self):
        self._lexicon_pub.publish(String(data=self.grounder.lexicon.to_json()))

    def _log_retrain(self):
        if self.grounder.retrain_count != self._last_retrain:
            self._last_retrain = self.grounder.retrain_count
            model = self.grounder.model()
            self.get_logger().info(
                f'retrained: {len(model.classes_)} classifiers over categories '
                f'{self.grounder.categories}')

    # -- services -----------------------------------------------------------------------------

    def _classify(self, request, response):
        response.prediction.header = request.observation.header
        self._sync_tree()
        try:
            answer = self.grounder.classify(request.observation.sensory_vector)
        except (ValueError, NotTrainedError) as error:
            response.success, response.message = False, str(error)
            response.prediction.category_id = -1
            return response
        self._log_retrain()
        p = response.prediction
        p.category_id, p.word, p.confidence = answer.category_id, answer.word, answer.confidence
        p.ranked_category_ids = answer.ranked_category_ids
        p.ranked_confidences = answer.ranked_confidences
        response.success = True
        return response

    def _label(self, request, response):
        self._sync_tree()
        before = self.grounder.lexicon.words
        try:
            category, word = self.grounder.label(request.word, request.category_id,
                                                 request.observation.sensory_vector)
            self._save_lexicon()
        except (ValueError, NotTrainedError, OSError) as error:
            self.grounder.lexicon = Lexicon(before)         # a failed save changes nothing
            response.success, response.message, response.category_id = False, str(error), -1
            return response
        self._log_retrain()
        self._publish_lexicon()
        self.get_logger().info(f"category {category} is now '{word}'")
        response.success, response.category_id = True, category
        return response

    def _save_lexicon(self):
        path = self.get_parameter('lexicon_file').value
        if path:
            try:
                self.grounder.lexicon.save(path)
            except OSError as error:
                raise OSError(f'cannot save the lexicon to {path}: {error}') from None

    def _evaluate(self, request, response):
        self._sync_tree()
        try:
            result = self.grounder.evaluate()
        except ValueError as error:
            response.success, response.message = False, str(error)
            return response
        report = render_markdown(result)
        data = result.to_dict()
        data['markdown'] = report
        self._evaluation_pub.publish(String(data=json.dumps(data, sort_keys=True)))
        exact = 'n/a' if result.exact_accuracy is None else f'{result.exact_accuracy:.3f}'
        self.get_logger().info(
            f'evaluation at turn {result.turn_index}: {len(result.evaluated_categories)} '
            f'categories, paper-style exact {result.paper_exact_hits}/'
            f'{len(result.paper_table)}, exact accuracy {exact}')
        response.success, response.message = True, report
        return response

    def _categories(self, request, response):
        self._sync_tree()
        tree = self.grounder.tree
        response.message = render_categories(category_rows(self.grounder),
                                             None if tree is None else tree.turn_index)
        response.success = True
        return response

    def finish(self):
        """Return a one-line account for the shutdown log."""
        logger = rclpy.logging.get_logger(self.get_name())    # the context may be shut down
        for line in self._turn_warnings.flush():
            logger.warning(line)
        return (f'{len(self.grounder.categories)} categories, '
                f'{len(self.grounder.dataset()[1])} exemplars, {len(self.grounder.lexicon)} '
                f'words, {self.turns_ignored} turns ignored, {self.turns_rejected} rejected '
                f'({self._turn_warnings.suppressed} identical warnings not logged)')


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('wac', WacNode, args)


if __name__ == '__main__':
    sys.exit(main())
