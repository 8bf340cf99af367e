# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What WAC's options do on recorded runs: each bag re-evaluated under each option set.

    source ros2_ws/setup.bash
    python bench/wac_options.py FOLDER... [--sets paper,scale+all+cal] [--jsonl OUT.jsonl]

Every run bag under the FOLDERs (a folder with metadata.yaml and experiment.yaml) is read once:
its turns' observed vectors, its interest tree after the last turn and the simulator's ground truth
go into a `grounding.grounder.Grounder` with the run's seed, as the wac node holds them at the
end of a run; then `evaluate()` runs under each option set (the paper's protocol: a seeded
80/20 split per category). The bags' perception is what they were recorded with, so the
perception options are compared by recording runs with them (`--set perception.NAME=VALUE` on
the experiment runner) and the WAC options here, on the same bags.

Prints, per (arena, perception, option set), the mean and 95 % t interval over the bags of:
exact and same-object accuracy, expected calibration error, AUROC right vs wrong, and the
share of "nothing seen" exemplars sent to an object category. This is how our preset's WAC
options were chosen, on development seeds only (docs/grounding.md).
"""

import argparse
import json
import pathlib
import sys

from curiosity_bag.bag_reader import RunBag
from curiosity_bringup.sweep_table import interval
from curiosity_common.status import STATUS_OK
from curiosity_common.topics import GROUND_TRUTH_TOPIC, TURN_TOPIC
from grounding.grounder import Grounder, GroundingParameters
import yaml

OPTION_SETS = {
    'paper': {},
    'scale+all': dict(scale_features=True, negatives='all'),
    'scale+all+norm': dict(scale_features=True, negatives='all', confidence='normalised'),
    'scale+all+cal': dict(scale_features=True, negatives='all', confidence='calibrated'),
    'scale+rings+cal': dict(scale_features=True, confidence='calibrated'),
    # How many negatives: 3 or 10 a positive, or 50 (every other exemplar, for all but the
    # smallest categories): our preset's.
    'scale+all3+cal': dict(scale_features=True, negatives='all', negative_ratio=3.0,
                           confidence='calibrated'),
    'scale+all10+cal': dict(scale_features=True, negatives='all', negative_ratio=10.0,
                            confidence='calibrated'),
    'scale+every+cal': dict(scale_features=True, negatives='all', negative_ratio=50.0,
                            confidence='calibrated'),
    'scale+every+iso': dict(scale_features=True, negatives='all', negative_ratio=50.0,
                            confidence='calibrated', calibration='isotonic'),
    'scale+cv+all+cal': dict(scale_features=True, select_C='cv', negatives='all',
                             confidence='calibrated'),
}
METRICS = ('exact_accuracy', 'same_object_accuracy', 'expected_calibration_error',
           'auroc_right_vs_wrong', 'nothing_seen_to_object')


def find_bags(folders):
    """Return the finished run bags under folders: an experiment.yaml with a report, no error."""
    out = []
    for folder in folders:
        for meta in sorted(pathlib.Path(folder).rglob('experiment.yaml')):
            result = yaml.safe_load(meta.read_text()) or {}
            if result.get('report') and not result.get('error') and \
                    not result.get('interrupted'):
                out.append(meta.parent)
    return out


def perception_label(experiment):
    """Return a short name of a run's perception options (past the embedder)."""
    params = {**(experiment.get('perception') or {}),
              **((experiment.get('overrides') or {}).get('perception') or {})}
    parts = []
    if params.get('positional_features') in (True, 'true'):
        parts.append('positional')
    if params.get('nothing_seen') == 'embed_frame':
        parts.append('embed_frame')
    if params.get('view_layout') in (True, 'true'):
        parts.append('layout')
    weight = float(params.get('positional_weight', 1.0))
    if weight != 1.0:
        parts.append(f'pos{weight:g}')
    return '+'.join(parts) or 'paper'


def load(bag):
    """Return (a fresh-Grounder factory, arena name, perception label) for one run bag."""
    experiment = yaml.safe_load((bag / 'experiment.yaml').read_text())
    run = RunBag(bag)
    turns, truths = {}, []
    for topic, _, msg in run.messages({TURN_TOPIC, GROUND_TRUTH_TOPIC}):
        if topic == TURN_TOPIC and msg.status == STATUS_OK and len(msg.observed_vector):
            turns.setdefault(int(msg.index), (list(msg.observed_vector), int(msg.frame_index)))
        elif topic == GROUND_TRUTH_TOPIC:
            truths.append((int(msg.frame_index), list(msg.object_names),
                           list(msg.image_area_fractions)))
    tree = run.final_tree()          # the last snapshot with the updates after it
    if tree is None:
        raise ValueError(f'{bag}: no interest-tree snapshot')

    def grounder(**options):
        g = Grounder(GroundingParameters(seed=int(experiment['seed']), **options))
        for index in sorted(turns):
            g.add_turn(index, *turns[index])
        for frame, names, areas in truths:
            g.add_ground_truth(frame, names, areas)
        g.set_tree(tree[1], tree[0])
        return g

    arena = pathlib.Path(str(experiment.get('layout') or 'paper_arena')).stem.split(' ')[0]
    return grounder, arena, perception_label(experiment)


def main(argv=None):
    """Evaluate every bag under every option set; print the means with 95 % intervals."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('folders', nargs='+')
    parser.add_argument('--sets', default='paper,scale+all,scale+all+norm,scale+all+cal,'
                        'scale+rings+cal', help=f"option sets, of {', '.join(OPTION_SETS)}")
    parser.add_argument('--jsonl', default='', help='also write one JSON line per evaluation')
    args = parser.parse_args(argv)
    sets = args.sets.split(',')
    unknown = [s for s in sets if s not in OPTION_SETS]
    if unknown:
        parser.error(f"unknown option set(s) {', '.join(unknown)}")
    rows = []
    sink = open(args.jsonl, 'w') if args.jsonl else None
    for bag in find_bags(args.folders):
        grounder, arena, perception = load(bag)
        for name in sets:
            evaluation = grounder(**OPTION_SETS[name]).evaluate().to_dict()
            row = dict(bag=str(bag), arena=arena, perception=perception, set=name,
                       **{m: evaluation.get(m) for m in METRICS})
            rows.append(row)
            if sink:
                sink.write(json.dumps(row) + '\n')
                sink.flush()
        print(f'{bag.name}: {arena}, perception {perception}', file=sys.stderr, flush=True)
    groups = sorted({(r['arena'], r['perception'], r['set']) for r in rows},
                    key=lambda g: (g[0], g[1], sets.index(g[2])))
    print('| arena | perception | WAC options | n | ' + ' | '.join(METRICS) + ' |')
    print('|---|---|---|---|' + '---|' * len(METRICS))
    for group in groups:
        members = [r for r in rows if (r['arena'], r['perception'], r['set']) == group]
        cells = []
        for metric in METRICS:
            n, mean, low, high = interval([r[metric] for r in members])
            cells.append('n/a' if n == 0 else f'{mean:.3f} ± {(high - low) / 2:.3f}'
                         if n > 1 else f'{mean:.3f}')
        print(f'| {" | ".join(group)} | {len(members)} | ' + ' | '.join(cells) + ' |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
