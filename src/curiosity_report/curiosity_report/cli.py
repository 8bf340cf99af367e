# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 run curiosity_report report BAG [BAG ...]`: the report of each run from its bag alone.

Writes BAG/report/index.md with its PNG figures (grid, polar, progress, object share, arena,
confusion, reliability, categories) and metrics.json; given several bags, also a
comparison page (--compare-out, default the first bag's parent folder / comparison). Each run
is read, analysed once, then drawn and written from that one analysis.
"""

import argparse
import json
import os
import pathlib
import sys

from curiosity_bag.errors import BagError

from .bag import read_run
from .figures import (arena_plot, comparison_plot, confusion_plot, contact_sheet_plot,
                      grid_plot, object_share_plot, polar_plot, progress_plot, reliability_plot)
from .metrics import analyse
from .page import comparison_page, run_page


def write_report(bag, out=None, notes=()):
    """Report the run in bag into out (default bag/report); return (index.md path, metrics)."""
    run = read_run(bag)
    analysis = analyse(run)
    out = pathlib.Path(out) if out else run.path / 'report'
    out.mkdir(parents=True, exist_ok=True)
    grid_plot(analysis, out / 'grid.png')
    polar_plot(analysis, out / 'polar.png')
    progress_plot(analysis, out / 'progress.png')
    object_share_plot(analysis, out / 'object_share.png')
    arena_plot(analysis, out / 'arena.png')
    confusion_plot(analysis, out / 'confusion.png')
    reliability_plot(analysis, out / 'reliability.png')
    contact_sheet_plot(analysis, out / 'categories.png')
    page = out / 'index.md'
    page.write_text(run_page(analysis, notes))
    arena = analysis.arena
    (out / 'metrics.json').write_text(json.dumps(
        {'run': run.name, 'preset': run.metadata.get('preset'), 'metrics': analysis.metrics,
         'leaves': analysis.alignment['leaves'],
         # Per object: chance (arena or estimate) and share of turns; beside the metrics,
         # whose keys are the same for every arena.
         'arena': {'source': arena['source'] if arena else None,
                   'sha256': arena['sha256'] if arena else None,
                   'chance_source': analysis.metrics['object_view_chance_source'],
                   'object_chance': analysis.object_chance,
                   'object_turn_share': analysis.object_turns}},
        indent=1, sort_keys=True, default=float))
    return page, analysis.metrics


def write_comparison(entries, out, notes=()):
    """
    Write out/comparison.md and out/comparison.png; return the page's path.

    entries: [(label, preset, report page path, metrics)].
    """
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = [{'label': label, 'preset': preset or label, 'metrics': metrics,
             'report': os.path.relpath(page, out)} for label, preset, page, metrics in entries]
    comparison_plot(rows, out / 'comparison.png')
    page = out / 'comparison.md'
    page.write_text(comparison_page(rows, notes))
    (out / 'comparison.json').write_text(json.dumps(
        [{'label': r['label'], 'preset': r['preset'], 'metrics': r['metrics']} for r in rows],
        indent=1, sort_keys=True, default=float))
    return page


def main(argv=None):
    """Report each bag given; compare them when there are several. Exit 2 on a bad bag."""
    parser = argparse.ArgumentParser(prog='report', description=__doc__.strip().splitlines()[0])
    parser.add_argument('bags', nargs='+', help='rosbag2 folders of runs (bags/<run-id>)')
    parser.add_argument('--out', help='folder of the report (one bag only); default BAG/report')
    parser.add_argument('--compare-out', help='folder of the comparison page (several bags)')
    args = parser.parse_args(argv)
    if args.out and len(args.bags) > 1:
        parser.error('--out takes one bag; the reports of several go into each BAG/report')
    entries, failed = [], 0
    for bag in args.bags:
        try:
            page, metrics = write_report(bag, args.out)
        except BagError as error:
            print(f'report: {error}', file=sys.stderr)
            failed += 1
            continue
        label = pathlib.Path(bag).resolve().name
        preset = json.loads((page.parent / 'metrics.json').read_text()).get('preset')
        entries.append((label, preset, page, metrics))
        print(f'report of {bag}: {page}')
    if len(entries) > 1:
        out = args.compare_out or pathlib.Path(args.bags[0]).resolve().parent / 'comparison'
        print(f'comparison: {write_comparison(entries, out)}')
    return 2 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
