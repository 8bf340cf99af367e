# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
WAC's calibration pooled over a sweep's seeds: one row per (arena, preset).

    source ros2_ws/setup.bash
    python bench/pooled_calibration.py SWEEP_FOLDER [--markdown OUT.md]

A run holds ~60 held-out exemplars, too few for its expected calibration error (ECE) to show
calibration: a perfectly calibrated confidence would still show ~0.1 (the floor the report
gives beside it, `wac_ece_if_calibrated`). Pooling the held-out predictions of a sweep's seeds
(each run's own evaluation, as recorded on /grounding/evaluation in its bag; nothing is
re-trained) gives ~300 per arena, whose ECE and floor say more. Printed per (arena, preset):
the predictions pooled, their exact accuracy, the pooled ECE (10 equal-width bins, as the
evaluation's) and its floor, the runs' mean ECE and mean floor beside them, and the pooled AUROC
right vs wrong. No interval: the ECE is biased upwards by sampling, which is what the floor
measures; resampling the runs would add to that bias, not measure it.
"""

import argparse
import json
import pathlib
import sys

from curiosity_bag.bag_reader import RunBag
from curiosity_bringup.sweep_plan import finished_bag
from curiosity_common.calibration import ece_if_calibrated
from curiosity_common.topics import EVALUATION_TOPIC
from grounding.evaluation import auroc, expected_calibration_error
import numpy as np


def finished_runs(folder):
    """Yield (arena, preset, bag) of the finished runs of a sweep folder (its runs/ layout)."""
    for run in sorted(pathlib.Path(folder, 'runs').glob('*/*/s*')):
        bag = finished_bag(run)
        if bag is not None:
            yield run.parent.parent.name, run.parent.name, bag


def recorded_predictions(bag):
    """Return (confidences, rights) of the last evaluation recorded in a run's bag."""
    last = None
    for _, _, msg in RunBag(bag).messages({EVALUATION_TOPIC}):
        last = msg.data
    if last is None:
        raise ValueError(f'{bag}: no {EVALUATION_TOPIC} message')
    rows = [r for r in json.loads(last).get('predictions') or []
            if isinstance(r, dict) and r.get('confidence') is not None]
    return (np.array([float(r['confidence']) for r in rows]),
            np.array([r.get('predicted') == r.get('actual') for r in rows], dtype=bool))


def pooled(runs):
    """Return the pooled figures of a list of (confidence, right) arrays, one pair a run."""
    runs = [(c, r) for c, r in runs if len(c)]
    if not runs:
        return None
    confidence = np.concatenate([c for c, _ in runs])
    right = np.concatenate([r for _, r in runs])
    return {'runs': len(runs), 'predictions': len(confidence),
            'ece': expected_calibration_error(confidence, right),
            'floor': ece_if_calibrated(confidence),
            'mean_run_ece': float(np.mean([expected_calibration_error(c, r) for c, r in runs])),
            'mean_run_floor': float(np.mean([ece_if_calibrated(c) for c, _ in runs])),
            'auroc': auroc(confidence, right), 'accuracy': float(right.mean())}


def main(argv=None):
    """Pool each (arena, preset)'s recorded predictions; print one Markdown table."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('folder', help='a sweep folder (its runs/ hold the run bags)')
    parser.add_argument('--markdown', type=pathlib.Path, help='also write the table here')
    args = parser.parse_args(argv)
    groups = {}
    for arena, preset, bag in finished_runs(args.folder):
        try:
            groups.setdefault((arena, preset), []).append(recorded_predictions(bag))
        except (OSError, ValueError) as exc:
            print(f'skipped: {exc}', file=sys.stderr)
    if not groups:
        parser.error(f'no finished run with a report under {args.folder}')
    lines = ['| arena | preset | runs | predictions pooled | exact accuracy | pooled ECE | '
             'its floor if calibrated | mean ECE of the runs | mean floor of the runs | '
             'pooled AUROC |',
             '|---|---|---|---|---|---|---|---|---|---|']
    for (arena, preset), runs in sorted(groups.items()):
        figures = pooled(runs)
        if figures is None:
            continue
        f = {k: ('n/a' if v is None else f'{v:.3f}') if isinstance(v, float) or v is None
             else v for k, v in figures.items()}
        lines.append(f"| {arena} | {preset} | {f['runs']} | {f['predictions']} | "
                     f"{f['accuracy']} | {f['ece']} | {f['floor']} | {f['mean_run_ece']} | "
                     f"{f['mean_run_floor']} | {f['auroc']} |")
    text = '\n'.join(lines) + '\n'
    print(text, end='')
    if args.markdown:
        args.markdown.write_text(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
