# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What perception's options would do to recorded runs: frames perceived again, trees rebuilt, WAC.

    source ros2_ws/setup.bash
    python bench/perception_options.py FOLDER... [--variants ours,ours+layout] [--jsonl OUT]

Every run bag under the FOLDERs (as bench/wac_options.py finds them) is read once: each turn's
motor goal, competence and recorded frame, and the simulator's ground truth. Each frame is then
perceived again under each variant (the threshold detector and EfficientNet-Lite0, as the
presets run them without checkpoints); the interest tree is rebuilt from the same goals in the
same order with experiment 2's rule (variance of cosine, at most 30 points a region) over the
new vectors; and WAC is evaluated on its leaves with our preset's options (OUR_WAC; the seeded
80/20 split per category).

It is a screen, cheaper than recording runs: a run recorded with a variant would also explore
otherwise, since its competences and splits see the new vectors; here only the categories and
the classifiers do, on the recorded run's turns. What it suggests is then measured by recording
runs (docs/grounding.md). Variants:

- paper: the embedding of the crop, -1s when nothing is isolated (the paper's vector)
- ours: positional_features + nothing_seen embed_frame (our preset's first two options)
- ours+layout: and view_layout, the 16 x 12 colour thumbnail of the frame (our preset)
- ours+gray: ours, then a 16 x 12 grey thumbnail instead (192 values)
- ours+context: ours, then the embedding of the whole frame (1280 values), objects or not
- ours+layout32: ours, then a 32 x 24 colour thumbnail instead (2304 values)
- ours+layout@tree0.5, @tree0.25, @tree0: our preset's vectors, the thumbnail multiplied by
  0.5, 0.25 or 0 in the vectors the tree's variance-of-cosine split sees; WAC gets them as
  recorded (it standardises every feature, so a weight would not change what it sees)
- ours+layout@pos20: the same, the 7 positional features multiplied by 20 in the split's
  vectors instead (their norm, about 1, then near the embedding's and the thumbnail's, ~15)
- ours+layout@empty-1: the split sees the paper's all -1 vector for every view without an
  isolated object (the curiosity core's own rule for it), WAC the embedded view; a recorded
  run would need both vectors in its turns

Prints, per (arena, variant), the mean over the bags of exact and same-object accuracy, ECE,
AUROC right vs wrong and the "nothing seen" share sent to an object category, and the mean over
the arenas with objects; then, per variant, where those "nothing seen" exemplars went: to their
own category (a region of the tree whose majority is an object) or to another one.
"""

import argparse
import json
import pathlib
import sys

# This folder holds bench/perception.py, which would hide the perception package: look it up
# without this folder, then put it back for wac_options.
BENCH = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or '.').resolve() != BENCH]

from curiosity_bag.bag_reader import RunBag  # noqa: E402
from curiosity_bringup.experiment_plan import OUR_WAC  # noqa: E402
from curiosity_common.ground_truth import NONE  # noqa: E402
from curiosity_common.status import STATUS_OK  # noqa: E402
from curiosity_common.topics import FRAME_TOPIC, GROUND_TRUTH_TOPIC, TURN_TOPIC  # noqa: E402
from curiosity_core.interest_tree import diff_regions, InterestTree  # noqa: E402
from curiosity_core.presets import preset_config  # noqa: E402
import cv2  # noqa: E402
from grounding.grounder import Grounder, GroundingParameters  # noqa: E402
import numpy as np  # noqa: E402
from perception.detection import from_box  # noqa: E402
from perception.frames import decode_frame  # noqa: E402
from perception.pipeline import Perception, PerceptionConfig  # noqa: E402
from perception.positional import NO_BOX_FEATURES  # noqa: E402
from perception.view_layout import LAYOUT_FEATURES, LAYOUT_SIZE  # noqa: E402
import yaml  # noqa: E402

sys.path.append(str(BENCH))
from wac_options import find_bags, METRICS, perception_label  # noqa: E402, I100

# What the tree's split sees instead of WAC's vectors: (thumbnail weight, positional weight,
# all -1 for views without an object).
TREE_VIEWS = {'ours+layout@tree0.5': (0.5, 1, False), 'ours+layout@tree0.25': (0.25, 1, False),
              'ours+layout@tree0': (0.0, 1, False), 'ours+layout@pos20': (1, 20, False),
              'ours+layout@empty-1': (1, 1, True)}
VARIANTS = ('paper', 'ours', 'ours+layout', 'ours+gray', 'ours+context',
            'ours+layout32') + tuple(TREE_VIEWS)
# The variant that a bag's own perception options are (bench/wac_options.perception_label).
RECORDED_AS = {'paper': 'paper', 'positional+embed_frame': 'ours',
               'positional+embed_frame+layout': 'ours+layout',
               'positional+embed_frame+layout+pos20': 'ours+layout@pos20'}


def read_bag(bag):
    """
    Return (seed, arena, turns, truths, recorded variant, recorded tree).

    turns: [(index, goal, competence, frame, frame index)] of the turns with a frame.
    """
    experiment = yaml.safe_load((bag / 'experiment.yaml').read_text())
    turns, frames, truths = {}, {}, []
    run = RunBag(bag)
    for topic, _, msg in run.messages({TURN_TOPIC, FRAME_TOPIC, GROUND_TRUTH_TOPIC}):
        stamp = (msg.header.stamp.sec, msg.header.stamp.nanosec) if topic != \
            GROUND_TRUTH_TOPIC else None
        if topic == TURN_TOPIC and msg.status == STATUS_OK and len(msg.observed_vector):
            turns.setdefault(int(msg.index), (stamp, (msg.goal.rotation_deg, msg.goal.distance_mm),
                                              float(msg.competence), int(msg.frame_index)))
        elif topic == FRAME_TOPIC:
            frames.setdefault(stamp, msg)
        elif topic == GROUND_TRUTH_TOPIC:
            truths.append((int(msg.frame_index), list(msg.object_names),
                           list(msg.image_area_fractions)))
    rows = []
    for index in sorted(turns):
        stamp, goal, competence, frame_index = turns[index]
        if stamp not in frames:
            continue                  # a turn whose frame the bag lacks cannot be perceived
        m = frames[stamp]
        rows.append((index, goal, competence,
                     decode_frame(m.width, m.height, m.encoding, m.step, m.data), frame_index))
    arena = pathlib.Path(str(experiment.get('layout') or 'paper_arena')).stem
    recorded = RECORDED_AS.get(perception_label(experiment))
    return int(experiment['seed']), arena, rows, truths, recorded, run.final_tree()


def pipelines():
    """Return {variant: Perception} of the pipeline options the variants start from."""
    base = PerceptionConfig()
    paper = Perception.from_config(base)
    detector, embedder = paper.detector, paper.embedder     # one model, shared
    return {
        'paper': paper,
        'ours': Perception(detector, embedder, True, 'embed_frame'),
        'ours+layout': Perception(detector, embedder, True, 'embed_frame', view_layout=True),
    }


def vectors(variant, frame, perception):
    """Return the vector of one frame under a variant."""
    if variant in perception:
        return perception[variant].perceive(frame).vector
    vector = perception['ours'].perceive(frame).vector
    if variant == 'ours+gray':
        grey = cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY)
        extra = cv2.resize(grey, LAYOUT_SIZE, interpolation=cv2.INTER_AREA).ravel() / 255.0
    elif variant == 'ours+layout32':
        extra = cv2.resize(np.ascontiguousarray(frame), (32, 24),
                           interpolation=cv2.INTER_AREA).ravel() / 255.0
    else:
        height, width = frame.shape[:2]
        extra = perception['ours'].embedder.embed(frame, from_box(frame, 0, 0, width, height,
                                                                  0.0))
    return np.concatenate([vector, extra]).astype(np.float32)


def tree_view(matrix, layout_weight, position_weight, empty_as_paper):
    """Return what the split sees of our preset's vectors (rows: embedding, box, thumbnail)."""
    seen = matrix.copy()
    box = slice(-LAYOUT_FEATURES - len(NO_BOX_FEATURES), -LAYOUT_FEATURES)
    seen[:, -LAYOUT_FEATURES:] *= layout_weight
    seen[:, box] *= position_weight
    if empty_as_paper:
        seen[~np.any(matrix[:, box] != 0, axis=1)] = -1.0     # no box: zeros (NO_BOX_FEATURES)
    return seen


def evaluate(seed, rows, truths, matrix, tree_matrix=None):
    """
    Rebuild experiment 2's tree over the vectors; return (WAC's metrics on it, its regions).

    tree_matrix: the vectors the tree's split sees, where they differ from WAC's (matrix).
    """
    config = preset_config('experiment2')
    seen = matrix if tree_matrix is None else tree_matrix
    tree = InterestTree(config.motor_low, config.motor_high, config.max_points_per_region,
                        config.max_depth,
                        config.progress_window, split_rule=config.split_rule,
                        vectors_of=lambda points: seen[points])
    grounder = Grounder(GroundingParameters(seed=seed, **OUR_WAC))
    for k, (index, goal, competence, _, frame_index) in enumerate(rows):
        tree.add(goal, competence, index)
        grounder.add_turn(index, matrix[k].tolist(), frame_index)
    for truth in truths:
        grounder.add_ground_truth(*truth)
    grounder.set_tree(tree.regions(), rows[-1][0])
    result = grounder.evaluate()
    evaluation = result.to_dict()
    metrics = {m: evaluation.get(m) for m in METRICS}
    strays = [r for r in result.predictions if r.exemplar_object == NONE
              and r.predicted_object not in (None, NONE)]
    metrics['nothing_seen_to_own'] = sum(r.actual == r.predicted for r in strays)
    metrics['nothing_seen_to_other'] = len(strays) - metrics['nothing_seen_to_own']
    return metrics, tree.regions()


def mean(values):
    """Return the mean of the values that are not None, or None."""
    values = [v for v in values if v is not None]
    return float(np.mean(values)) if values else None


def main(argv=None):
    """Screen the variants on every bag; print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('folders', nargs='+')
    parser.add_argument('--variants', default='ours,ours+layout',
                        help=f"variants, of {', '.join(VARIANTS)}")
    parser.add_argument('--jsonl', default='', help='also write one JSON line per evaluation')
    args = parser.parse_args(argv)
    variants = args.variants.split(',')
    unknown = [v for v in variants if v not in VARIANTS]
    if unknown:
        parser.error(f"unknown variant(s) {', '.join(unknown)}")
    perception = pipelines()
    results = []
    sink = open(args.jsonl, 'w') if args.jsonl else None
    for bag in find_bags(args.folders):
        seed, arena, rows, truths, recorded, tree = read_bag(bag)
        perceived = {}      # the @ variants share ours+layout's vectors: embed each frame once
        for variant in variants:
            base = 'ours+layout' if variant in TREE_VIEWS else variant
            if base not in perceived:
                perceived[base] = np.array([vectors(base, r[3], perception) for r in rows],
                                           np.float64)
            matrix = perceived[base]
            tree_matrix = tree_view(matrix, *TREE_VIEWS[variant]) if variant in TREE_VIEWS \
                else None
            metrics, regions = evaluate(seed, rows, truths, matrix, tree_matrix)
            if variant == recorded and tree is not None:
                # The bag's own options must give back its own tree, or the screen is wrong.
                differences = diff_regions(tree[1], regions)
                print(f'{bag.name}: {variant} rebuilds the recorded tree'
                      + (f' NOT: {differences[:3]}' if differences else ''), file=sys.stderr)
            row = dict(bag=str(bag), arena=arena, variant=variant, **metrics)
            results.append(row)
            if sink:
                sink.write(json.dumps(row) + '\n')
                sink.flush()
        print(f'{bag.name}: {arena}, {len(rows)} turns', file=sys.stderr, flush=True)
    arenas = sorted({r['arena'] for r in results})
    print('| arena | variant | runs | ' + ' | '.join(METRICS) + ' |')
    print('|---|---|---|' + '---|' * len(METRICS))
    for arena in arenas + ['arenas with objects']:
        for variant in variants:
            members = [r for r in results if r['variant'] == variant and (
                r['arena'] == arena if arena in arenas else r['arena'] != 'empty_arena')]
            if not members:
                continue
            cells = [mean([r[m] for r in members]) for m in METRICS]
            print(f'| {arena} | {variant} | {len(members)} | '
                  + ' | '.join('n/a' if c is None else f'{c:.3f}' for c in cells) + ' |')
    print()
    for variant in variants:
        members = [r for r in results if r['variant'] == variant and r['arena'] != 'empty_arena']
        own = sum(r['nothing_seen_to_own'] for r in members)
        other = sum(r['nothing_seen_to_other'] for r in members)
        print(f'{variant}: "nothing seen" held-out exemplars sent to an object category, over '
              f'the arenas with objects: {own + other}, {own} to their own category, {other} to '
              'another')
    return 0


if __name__ == '__main__':
    sys.exit(main())
