# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The sweep's table: means and Student-t intervals, CSV / Markdown / plot, the comparison."""

import csv
import json
import math

from curiosity_bringup.sweep import read_records, write_tables
from curiosity_bringup.sweep_plan import make_grid
from curiosity_bringup.sweep_table import (compare_tables, interval, is_timing, make_table,
                                           markdown, metric_order, numeric_metrics, read_csv)
import pytest

# Student's t, 97.5 % quantile, in closed form: 1 degree of freedom (Cauchy), and 2.
T_975_1 = math.tan(math.pi * 0.475)                  # 12.7062...
T_975_2 = 0.95 / math.sqrt(2 * 0.975 * 0.025)        # 4.3027...


def _metrics(exact, same, turns_per_s, **more):
    return dict(wac_exact_accuracy=exact, wac_same_object_accuracy=same, categories=15,
                turns_per_s=turns_per_s, model_time_s=0.001, encoder='efficientnet',
                split_rule='variance_cosine', seed=7, failed_turns=0, **more)


@pytest.fixture
def sweep(tmp_path):
    """Return a sweep folder whose runs hold hand-made metrics.json (one run not done)."""
    grid = make_grid(['experiment2', 'ours'], {'paper_arena': ''}, [0, 1, 2], tmp_path)
    values = {('experiment2', 0): _metrics(0.1, 0.8, 14.0),
              ('experiment2', 1): _metrics(0.2, 0.7, 12.0),
              ('experiment2', 2): _metrics(0.3, 0.6, 13.0),
              ('ours', 0): _metrics(0.6, 0.9, 9.0, wac_ece=0.05, wac_auroc=0.8),
              ('ours', 1): _metrics(0.7, 0.95, 9.5, wac_ece=0.07, wac_auroc=0.9)}
    for run in grid:
        if (run.preset, run.seed) not in values:
            continue
        bag = run.folder / f'20261217T000000Z_{run.preset}_s{run.seed}'
        (bag / 'report').mkdir(parents=True)
        (bag / 'experiment.yaml').write_text('report: x/index.md\n')
        (bag / 'report' / 'metrics.json').write_text(json.dumps(
            {'metrics': values[(run.preset, run.seed)], 'preset': run.preset}))
    return grid, tmp_path


def test_interval_is_students_t_over_seeds():
    n, mean, low, high = interval([0.1, 0.2, 0.3])
    half = T_975_2 * 0.1 / math.sqrt(3)
    assert n == 3 and mean == pytest.approx(0.2, abs=1e-15)
    assert low == pytest.approx(0.2 - half, abs=1e-12)
    assert high == pytest.approx(0.2 + half, abs=1e-12)
    n, mean, low, high = interval([0.6, 0.7])
    half = T_975_1 * math.sqrt(0.005) / math.sqrt(2)
    assert (n, low, high) == (2, pytest.approx(0.65 - half), pytest.approx(0.65 + half))
    assert interval([5.0, 5.0])[2:] == (5.0, 5.0)             # no spread: a zero-width interval
    n, mean, low, high = interval([0.4])
    assert (n, mean) == (1, 0.4) and math.isnan(low) and math.isnan(high)
    assert interval([float('nan'), 1.0, 3.0])[:2] == (2, 2.0)


def test_only_numbers_count_and_timing_is_recognised():
    got = numeric_metrics({'a': 1, 'b': True, 'c': 'x', 'seed': 3, 'd': {'e': 2.5, 'f': None}})
    assert list(got) == ['a', 'd.e', 'd.f'] and got['a'] == 1.0 and got['d.e'] == 2.5
    assert math.isnan(got['d.f'])                      # not computed: in the table, not in n
    timing = ['turns_per_s', 'model_time_s', 'stop_s', 'wall_time', 'startup_s_total']
    other = ['wac_same_object_accuracy', 'object_space_share', 'wac_exact_accuracy', 'seeds',
             'snapshots', 's']
    assert [is_timing(n) for n in timing] == [True] * 5
    assert [is_timing(n) for n in other] == [False] * 6
    assert metric_order(['turns_per_s', 'categories', 'wac_paper_hits', 'wac_ece',
                         'wac_same_object_accuracy', 'wac_exact_accuracy',
                         'wac_nothing_seen_to_object', 'wac_exact_accuracy_ci_low',
                         'wac_auroc_right_vs_wrong']) == [
        'wac_exact_accuracy', 'wac_same_object_accuracy', 'wac_auroc_right_vs_wrong',
        'wac_ece', 'wac_nothing_seen_to_object', 'wac_exact_accuracy_ci_low', 'wac_paper_hits',
        'categories', 'turns_per_s']


def test_table_rows_csv_and_markdown(sweep):
    grid, out = sweep
    records = read_records(grid)
    assert sorted((r[1], r[2]) for r in records) == [('experiment2', 0), ('experiment2', 1),
                                                     ('experiment2', 2), ('ours', 0), ('ours', 1)]
    rows, paths = write_tables(grid, out, title='Sweep t')
    by = {(r['preset'], r['metric']): r for r in rows}
    exact = by[('experiment2', 'wac_exact_accuracy')]
    half = T_975_2 * 0.1 / math.sqrt(3)
    assert (exact['n'], exact['values']) == (3, {0: 0.1, 1: 0.2, 2: 0.3})
    assert exact['ci_high'] - exact['mean'] == pytest.approx(half, abs=1e-12)
    ours = by[('ours', 'wac_exact_accuracy')]
    assert (ours['n'], ours['mean']) == (2, pytest.approx(0.65))
    assert ('experiment2', 'wac_ece') not in by and by[('ours', 'wac_ece')]['n'] == 2
    assert ('ours', 'seed') not in by and ('ours', 'encoder') not in by
    assert by[('ours', 'turns_per_s')]['timing'] and not exact['timing']
    # First rows: the headline metrics, then calibration; timing last.
    assert [r['metric'] for r in rows if r['preset'] == 'ours'] == [
        'wac_exact_accuracy', 'wac_same_object_accuracy', 'wac_auroc', 'wac_ece', 'categories',
        'failed_turns', 'model_time_s', 'turns_per_s']

    assert [p.name for p in paths] == ['table.csv', 'table.md', 'table.png']
    with open(out / 'table.csv', newline='') as stream:
        lines = list(csv.DictReader(stream))
    assert list(lines[0]) == ['arena', 'preset', 'metric', 'timing', 'n', 'mean', 'ci_low',
                              'ci_high', 'seed_0', 'seed_1', 'seed_2']
    first = lines[0]
    assert (first['arena'], first['preset'], first['metric'], first['n']) == (
        'paper_arena', 'experiment2', 'wac_exact_accuracy', '3')
    assert float(first['ci_low']) == pytest.approx(0.2 - half, abs=1e-12)
    assert [float(first[f'seed_{s}']) for s in range(3)] == [0.1, 0.2, 0.3]
    assert lines[-1]['seed_2'] == ''                           # ours has no seed 2
    assert compare_tables(read_csv(out / 'table.csv'), rows) == []

    text = (out / 'table.md').read_text()
    assert text == markdown(rows, 'Sweep t')
    assert '## paper_arena' in text
    assert '| metric | experiment2 (n=3) | ours (n=2) |' in text
    assert f'| **wac_exact_accuracy** | 0.200 ± {half:.3f} | 0.650 ± ' in text
    assert '| **wac_ece** |  | 0.060 ± ' in text
    assert '| turns_per_s *(timing)* | 13.000 ± ' in text
    assert (out / 'table.png').stat().st_size > 10000


def test_comparison_ignores_timing_only(sweep):
    grid, out = sweep
    rows = make_table(read_records(grid))
    slower = [dict(r, values={s: v * 2 for s, v in r['values'].items()}) if r['timing'] else r
              for r in rows]
    assert compare_tables(rows, slower) == []
    changed = [dict(r, values={**r['values'], 1: 0.25})
               if (r['preset'], r['metric']) == ('experiment2', 'wac_exact_accuracy') else r
               for r in rows]
    assert compare_tables(rows, changed) == [
        'paper_arena/experiment2: wac_exact_accuracy of seed 1 is 0.2 and 0.25']
    fewer = [r for r in rows if r['metric'] != 'categories' or r['preset'] != 'ours']
    assert compare_tables(rows, fewer) == [
        'paper_arena/ours: categories only in the first table']
