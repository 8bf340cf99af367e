# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The table of a sweep, pure: every numeric metric by arena and preset, mean and 95 % interval.

Every numeric metric of every finished run, grouped by arena and preset, gets its mean and 95 %
confidence interval over the seeds.

The interval is Student's t: mean +- t(0.975, n - 1) * s / sqrt(n), with s the sample standard
deviation (ddof 1) of the n per-seed values; it needs n >= 2 (n = 1 gives no interval: NaN).
It says where the mean over *seeds* lies, i.e. how much the result depends on the seed; it is
not an interval over held-out exemplars.

Timing metrics (wall times, rates: a name with an `_s` or `per_s` token, or 'time' or 'wall')
differ from machine to machine and run to run; they are marked `timing` and `compare_tables`
leaves them out.
"""

import csv
import math
import pathlib
import re

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
# The headline metrics, first in every table and in the plot.
HEADLINE = ('wac_exact_accuracy', 'wac_same_object_accuracy')
# Calibration-like metrics (whatever WAC reports of them) come right after the headline:
# expected calibration error, AUROC of right vs wrong, accuracy at a coverage, "nothing seen"
# sent to an object category.
CALIBRATION = re.compile(r'(^|_)(ece|auroc|auc|calibration|brier|coverage|nothing_seen)(_|$)')
# A run's own interval (over its exemplars) is a column of its own, not a headline.
RUN_INTERVAL = re.compile(r'_ci_(low|high)$')
# Metadata, not measurements: left out of the table.
IDENTIFIERS = ('seed',)
FIELDS = ('arena', 'preset', 'metric', 'timing', 'n', 'mean', 'ci_low', 'ci_high')


def is_timing(name):
    """Whether a metric is a time or a rate ('..._s', '..._per_s', '..._s_...', time, wall)."""
    tokens = re.split(r'[_.\s]+', name.lower())
    return 's' in tokens[1:] or bool({'time', 'wall', 'seconds', 'duration'} & set(tokens))


def numeric_metrics(metrics, prefix=''):
    """
    Return {name: float} of the numbers in a metrics dict (nested dicts as 'a.b'; no bools).

    None (a metric the run could not compute, e.g. WAC with one category) becomes NaN: the row
    stays in the table, and the run does not count in its n.
    """
    out = {}
    for key, value in metrics.items():
        name = f'{prefix}{key}'
        if isinstance(value, dict):
            out.update(numeric_metrics(value, f'{name}.'))
        elif name in IDENTIFIERS or isinstance(value, (bool, np.bool_)):
            continue
        elif value is None:
            out[name] = math.nan
        elif isinstance(value, (int, float, np.integer, np.floating)):
            out[name] = float(value)
    return out


def is_headline(name):
    """Whether a metric belongs in the headline (the plot): WAC accuracy and calibration."""
    return name in HEADLINE or (name.startswith('wac_') and bool(CALIBRATION.search(name))
                                and not RUN_INTERVAL.search(name))


def metric_order(names):
    """Return the names: headline, calibration, other wac_*, the rest, timing last."""
    def rank(name):
        group = (0 if name in HEADLINE else 1 if is_headline(name)
                 else 2 if name.startswith('wac_') else 3)
        return (is_timing(name), group,
                HEADLINE.index(name) if name in HEADLINE else 0, name)
    return sorted(set(names), key=rank)


def interval(values, confidence=CONFIDENCE):
    """Return (n, mean, ci_low, ci_high) of values (NaN ignored; no interval below n = 2)."""
    array = np.asarray([v for v in values if v is not None and math.isfinite(v)], np.float64)
    n = int(array.size)
    if n == 0:
        return 0, math.nan, math.nan, math.nan
    mean = float(array.mean())
    if n < 2:
        return n, mean, math.nan, math.nan
    half = float(stats.t.ppf(0.5 + confidence / 2, n - 1) * array.std(ddof=1) / math.sqrt(n))
    return n, mean, mean - half, mean + half


def make_table(records):
    """
    Return the rows of the table from [(arena, preset, seed, metrics dict)].

    One row per arena x preset x metric (in input order of arenas and presets, metric_order of
    names): dict(arena, preset, metric, timing, n, mean, ci_low, ci_high, values={seed: v}).
    """
    groups = {}
    for arena, preset, seed, metrics in records:
        groups.setdefault((arena, preset), {})[int(seed)] = numeric_metrics(metrics)
    rows = []
    for (arena, preset), by_seed in groups.items():
        names = metric_order(n for m in by_seed.values() for n in m)
        for name in names:
            values = {s: m[name] for s, m in sorted(by_seed.items()) if name in m}
            n, mean, low, high = interval(values.values())
            rows.append({'arena': arena, 'preset': preset, 'metric': name,
                         'timing': is_timing(name), 'n': n, 'mean': mean, 'ci_low': low,
                         'ci_high': high, 'values': values})
    return rows


def _seeds(rows):
    return sorted({s for r in rows for s in r['values']})


def write_csv(rows, path):
    """Write the rows as CSV: FIELDS, then one column 'seed_<s>' per seed (empty if absent)."""
    seeds = _seeds(rows)
    with open(path, 'w', newline='') as stream:
        writer = csv.writer(stream)
        writer.writerow([*FIELDS, *(f'seed_{s}' for s in seeds)])
        for r in rows:
            writer.writerow([r['arena'], r['preset'], r['metric'], int(r['timing']), r['n'],
                             repr(r['mean']), repr(r['ci_low']), repr(r['ci_high']),
                             *(repr(r['values'][s]) if s in r['values'] else '' for s in seeds)])
    return pathlib.Path(path)


def read_csv(path):
    """Return the rows of a table.csv (as make_table gives them)."""
    rows = []
    with open(path, newline='') as stream:
        for line in csv.DictReader(stream):
            values = {int(k[5:]): float(v) for k, v in line.items()
                      if k.startswith('seed_') and v != ''}
            rows.append({'arena': line['arena'], 'preset': line['preset'],
                         'metric': line['metric'], 'timing': line['timing'] == '1',
                         'n': int(line['n']),
                         'mean': float(line['mean']), 'ci_low': float(line['ci_low']),
                         'ci_high': float(line['ci_high']), 'values': values})
    return rows


def _number(value):
    if not math.isfinite(value):
        return 'n/a'
    if value != 0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
        return f'{value:.3g}'
    return f'{value:.4g}' if abs(value) >= 100 else f'{value:.3f}'


def cell(row, runs=None):
    """Return 'mean ± half-width' (the mean alone without an interval; '(n=k)' if k < runs)."""
    if not math.isfinite(row['ci_high']):
        text = _number(row['mean'])
    else:
        text = f"{_number(row['mean'])} ± {_number((row['ci_high'] - row['ci_low']) / 2)}"
    return text + (f" (n={row['n']})" if runs is not None and row['n'] != runs else '')


def markdown(rows, title='Sweep'):
    """Return the table as Markdown: per arena, the presets side by side, mean ± half-width."""
    arenas = list(dict.fromkeys(r['arena'] for r in rows))
    lines = [f'# {title}', '',
             f'Mean ± half-width of the {CONFIDENCE:.0%} confidence interval over seeds '
             "(Student's t); n = runs (seeds), and a cell says its own n where fewer runs gave "
             'that number (n/a: none did). Headline metrics (bold) first; *timing* rows differ '
             'between machines and are left out when tables are compared.', '']
    for arena in arenas:
        mine = [r for r in rows if r['arena'] == arena]
        presets = list(dict.fromkeys(r['preset'] for r in mine))
        by = {(r['preset'], r['metric']): r for r in mine}
        runs = {p: len({s for r in mine if r['preset'] == p for s in r['values']})
                for p in presets}
        lines += [f'## {arena}', '',
                  '| metric | ' + ' | '.join(f'{p} (n={runs[p]})' for p in presets) + ' |',
                  '|---|' + '---:|' * len(presets)]
        for name in metric_order(r['metric'] for r in mine):
            label = f'**{name}**' if is_headline(name) else name
            label += ' *(timing)*' if is_timing(name) else ''
            cells = [cell(by[(p, name)], runs[p]) if (p, name) in by else '' for p in presets]
            lines.append(f'| {label} | ' + ' | '.join(cells) + ' |')
        lines.append('')
    return '\n'.join(lines)


def write_markdown(rows, path, title='Sweep'):
    """Write markdown(rows) to path; return the path."""
    pathlib.Path(path).write_text(markdown(rows, title))
    return pathlib.Path(path)


def compare_tables(a, b, rel_tol=1e-9, abs_tol=1e-12):
    """
    Return the differences between two tables (rows or table.csv paths), timing rows aside.

    Compared: which (arena, preset, metric) rows exist, n, and every per-seed value (so mean
    and interval too). [] means the same table.
    """
    a = read_csv(a) if isinstance(a, (str, pathlib.Path)) else a
    b = read_csv(b) if isinstance(b, (str, pathlib.Path)) else b
    index = [{(r['arena'], r['preset'], r['metric']): r for r in t if not r['timing']}
             for t in (a, b)]
    problems = [f'{k[0]}/{k[1]}: {k[2]} only in the {side} table'
                for side, mine, other in (('first', index[0], index[1]),
                                          ('second', index[1], index[0]))
                for k in sorted(set(mine) - set(other))]
    for key in sorted(set(index[0]) & set(index[1])):
        x, y = index[0][key], index[1][key]
        if x['n'] != y['n'] or set(x['values']) != set(y['values']):
            problems.append(f"{key[0]}/{key[1]}: {key[2]} has seeds {sorted(x['values'])} and "
                            f"{sorted(y['values'])}")
            continue
        for seed in sorted(x['values']):
            u, v = x['values'][seed], y['values'][seed]
            if not (math.isclose(u, v, rel_tol=rel_tol, abs_tol=abs_tol)
                    or (math.isnan(u) and math.isnan(v))):
                problems.append(f'{key[0]}/{key[1]}: {key[2]} of seed {seed} is {u!r} and {v!r}')
    return problems


def title(name):
    """Return a metric's name as a plot title: 'wac_ece' gives 'WAC ECE'."""
    words = [w.upper() if w in ('wac', 'ece', 'auroc', 'auc', 'ci') else w
             for w in name.split('_')]
    return ' '.join(words)


def write_plot(rows, path, metrics=None):
    """
    Plot the headline metrics per arena (one row of panels each), presets side by side.

    Bars are the means, whiskers the 95 % intervals, dots the seeds. Returns the path, or
    None when no row holds a headline metric.
    """
    import matplotlib
    matplotlib.use('Agg')
    from matplotlib import pyplot

    names = metrics or [m for m in metric_order(r['metric'] for r in rows) if is_headline(m)]
    arenas = list(dict.fromkeys(r['arena'] for r in rows))
    presets = list(dict.fromkeys(r['preset'] for r in rows))
    by = {(r['arena'], r['preset'], r['metric']): r for r in rows}
    if not names or not arenas:
        return None
    height = 2.6 * len(arenas) + 0.6
    figure, axes = pyplot.subplots(len(arenas), len(names), squeeze=False,
                                   figsize=(3.2 * len(names) + 0.8, height))
    colours = pyplot.get_cmap('tab10').colors
    jitter = np.random.default_rng(0)      # the dots' spread only, fixed so the plot is stable
    for i, arena in enumerate(arenas):
        for j, name in enumerate(names):
            ax = axes[i][j]
            for k, preset in enumerate(presets):
                row = by.get((arena, preset, name))
                if row is None:
                    continue
                colour = colours[k % len(colours)]
                err = None
                if math.isfinite(row['ci_high']):
                    err = [[row['mean'] - row['ci_low']], [row['ci_high'] - row['mean']]]
                ax.bar(k, row['mean'], 0.6, color=colour, alpha=0.45, yerr=err, capsize=4,
                       ecolor='black', label=preset)
                seeds = list(row['values'].values())
                ax.scatter(k + jitter.uniform(-0.15, 0.15, len(seeds)), seeds, s=14,
                           color=colour, edgecolors='black', linewidths=0.4, zorder=3)
            if not any(math.isfinite(v) for p in presets
                       for v in by.get((arena, p, name), {'values': {}})['values'].values()):
                ax.text(0.5, 0.5, 'n/a: no run gave it', transform=ax.transAxes,
                        ha='center', va='center', fontsize=8, color='grey')
            ax.set_xticks(range(len(presets)), presets, rotation=15, fontsize=8)
            ax.tick_params(axis='y', labelsize=8)
            ax.grid(axis='y', alpha=0.3)
            if i == 0:
                ax.set_title(title(name), fontsize=9)
            if j == 0:
                ax.set_ylabel(arena, fontsize=9)
    figure.suptitle('Sweep: mean over seeds, 95 % CI (whiskers), seeds (dots)', fontsize=10)
    figure.tight_layout(rect=(0, 0, 1, 1 - 0.45 / height))   # room for the suptitle
    figure.savefig(path, dpi=110)
    pyplot.close(figure)
    return pathlib.Path(path)
