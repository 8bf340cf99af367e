# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The Markdown pages: one run's report, and the comparison of several runs (the presets).

A run's page is written from its metrics.RunAnalysis alone (the table's values, the leaves and
their alignment), the comparison from the metrics dicts of the runs.
"""

from curiosity_common.ground_truth import NONE

SHARES = {'object_turn_share', 'object_turn_share_first_third', 'object_turn_share_last_third',
          'object_space_share', 'object_view_chance', 'perception_object_share',
          'perception_agreement', 'leaf_purity', 'random_goal_share', 'wac_exact_accuracy',
          'wac_same_object_accuracy', 'wac_random_baseline', 'wac_shuffled_exact_accuracy',
          'wac_exact_accuracy_ci_low', 'wac_exact_accuracy_ci_high',
          'wac_same_object_accuracy_ci_low', 'wac_same_object_accuracy_ci_high',
          'wac_accuracy_at_80_coverage', 'wac_nothing_seen_to_object'}
NOT_MEASURED = 'not measured'
CHANCE_SOURCES = {'arena': "from the arena (the simulator's ground truth over a grid of motor "
                           'commands)',
                  'turns': "estimated from the run's own turns (no arena share in this bag)"}
METRICS = (
    ('turns', 'turns recorded'),
    ('failed_turns', 'turns that failed (motion or perception; not learned from)'),
    ('categories', 'categories: leaves of the last interest tree'),
    ('exemplars_mean', 'exemplars per category, mean (min / max beside)'),
    ('paired_turns', 'turns paired with their ground truth'),
    ('leaf_purity', "leaf purity: share of a leaf's turns that saw its majority object "
     '(or nothing), weighted by turns'),
    ('leaf_ami', 'adjusted mutual information, leaf vs object in view (0 chance, 1 exact)'),
    ('object_leaves', 'leaves whose majority saw an object'),
    ('object_turn_share', 'turns that saw an object (ground truth)'),
    ('object_turn_share_first_third', '... in the first third of the run'),
    ('object_turn_share_last_third', '... in the last third of the run'),
    ('object_view_chance', 'chance: share of the motor space from which an object is in view'),
    ('object_view_concentration', 'turns on objects / chance (> 1: exploration homes in)'),
    ('object_space_share', "... that share estimated from the run's turns (nearest turn)"),
    ('concentration', 'turns on objects / that estimate'),
    ('perception_object_share', 'turns where perception kept an object'),
    ('perception_agreement', 'perception agrees with the ground truth (object or not)'),
    ('mean_learning_progress', "mean learning progress of the turn's leaf"),
    ('random_goal_share', 'goals drawn at random (epsilon)'),
    ('turns_per_s', 'turns per second (recorded turn times)'),
    ('motion_time_s', 'mean motion time per turn, s'),
    ('perception_time_s', 'mean perception time per turn, s'),
    ('model_time_s', 'mean model time per turn, s'),
    ('wac_paper_hits', "WAC, the paper's table: exact hits (of the rows beside)"),
    ('wac_exact_accuracy', 'WAC exact accuracy over every held-out exemplar'),
    ('wac_same_object_accuracy', 'WAC same-object accuracy'),
    ('wac_random_baseline', 'WAC random baseline (1 / categories)'),
    ('wac_expected_calibration_error', 'WAC expected calibration error (10 bins)'),
    ('wac_auroc_right_vs_wrong', 'WAC AUROC of confidence, right vs wrong'),
)
CALIBRATION = (
    ('wac_exact_accuracy', 'exact accuracy over every held-out exemplar', 'wac_exact_accuracy'),
    ('wac_same_object_accuracy', 'same-object accuracy', 'wac_same_object_accuracy'),
    ('wac_expected_calibration_error', 'expected calibration error (10 equal-width bins; '
     '0 = confidence is accuracy)', None),
    ('wac_ece_if_calibrated', 'the same for a perfectly calibrated confidence with these '
     'values (its floor at this many predictions)', None),
    ('wac_auroc_right_vs_wrong', 'AUROC: confidence separates right from wrong (0.5 = not '
     'at all)', None),
    ('wac_accuracy_at_80_coverage', 'accuracy of the 80 % most confident predictions', None),
    ('wac_mean_confidence_right', 'mean confidence of right predictions (exact)', None),
    ('wac_mean_confidence_wrong', 'mean confidence of wrong predictions', None),
    ('wac_nothing_seen_to_object', '"nothing seen" exemplars assigned to an object category',
     None),
)
FIGURES = (('grid.png', 'Grid plot: leaves of the interest tree over the motor space'),
           ('polar.png', 'Polar plot: goals by rotation and distance'),
           ('progress.png', 'Learning progress over turns'),
           ('object_share.png', 'Share of recent turns that saw an object'))


def fmt(key, value):
    """Return a metric value as text: shares in %, counts as integers, None as n/a."""
    if value is None:
        return 'n/a'
    if key in SHARES:
        return f'{100.0 * value:.1f} %'
    if isinstance(value, bool) or isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f'{value:.3g}' if abs(value) < 1000 else f'{value:.0f}'
    return str(value).replace('|', '\\|')


def table(header, rows):
    """Return a Markdown table."""
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    lines += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    return '\n'.join(lines)


def measured(key, value):
    """Return fmt(key, value), or 'not measured' when the value is absent."""
    return NOT_MEASURED if value is None else fmt(key, value)


def _metric_rows(m):
    rows = []
    for key, what in METRICS:
        value = fmt(key, m.get(key))
        if key == 'object_view_chance' and m.get(key) is not None:
            value += f" ({m.get('object_view_chance_source')})"
        if key.startswith('wac_') and key not in ('wac_paper_hits',) and m.get(key) is None:
            value = NOT_MEASURED
        if key == 'exemplars_mean' and m.get(key) is not None:
            value += f" ({m['exemplars_min']} / {m['exemplars_max']})"
        if key == 'wac_paper_hits' and m.get(key) is not None:
            value = f"{m[key]} / {m.get('wac_paper_rows')}"
        rows.append((what, value))
    return rows


def _grounding(evaluation):
    if not isinstance(evaluation, dict):
        return ['No WAC evaluation in this bag (/grounding/evaluation absent: the wac node was '
                'not running, or /grounding/evaluate was not called before the bag closed).']
    text = evaluation.get('markdown')
    if text:
        # Its headings one level down, under this page's "Grounding" section.
        return [line if not line.startswith('#') else '##' + line
                for line in text.rstrip().splitlines()]
    rows = [(r.get('turn_index'), r.get('actual'), r.get('predicted'),
             fmt('', r.get('confidence')), r.get('actual_object'), r.get('predicted_object'))
            for r in evaluation.get('paper_table') or []]
    return [table(('turn', 'actual', 'predicted', 'confidence', 'actual object',
                   'predicted object'), rows)]


def _interval(m, key):
    low, high = m.get(f'{key}_ci_low'), m.get(f'{key}_ci_high')
    if low is None or high is None:
        return NOT_MEASURED
    return f'{fmt(key, low)} - {fmt(key, high)}'


def _calibration(analysis):
    m = analysis.metrics
    rows = []
    for key, what, ci in CALIBRATION:
        rows.append((what, measured(key, m.get(key)),
                     _interval(m, ci) if ci else ''))
    lines = [table(('WAC, held-out exemplars', 'value', '95 % interval (Wilson)'), rows), '']
    if analysis.reliability:
        lines += ['**Reliability diagram: accuracy against confidence, per bin**', '',
                  '![WAC reliability diagram](reliability.png)', '']
    else:
        lines += [f'Reliability diagram: {NOT_MEASURED} (the evaluation recorded no bins).', '']
    confusion = analysis.confusion or analysis.object_confusion
    if confusion:
        source = ('' if confusion['source'] == 'wac' else
                  ' (counted by the report from the held-out predictions)')
        lines += [f'**Confusion matrices{source}: rows actual, columns predicted**', '',
                  '![WAC confusion matrices](confusion.png)', '']
    else:
        lines += [f'Confusion matrix: {NOT_MEASURED} (no held-out predictions).', '']
    return lines


def _arena(analysis):
    arena, m = analysis.arena, analysis.metrics
    chance = m.get('object_view_chance')
    said = (f"{fmt('object_view_chance', chance)}, "
            f"{CHANCE_SOURCES.get(m.get('object_view_chance_source'), '')}"
            if chance is not None else NOT_MEASURED)
    if arena is None:
        return ['No arena in this bag (recorded before /cozmo/arena): its layout is unknown '
                f'here. Chance level: {said}.', '']
    lines = [table(('', ''), [('layout file', f"`{arena['file']}`" if arena['file'] else
                               NOT_MEASURED),
                              ('sha256', f"`{arena['sha256'][:12]}`" if arena['sha256'] else
                               NOT_MEASURED),
                              ('size', '{:.0f} x {:.0f} mm'.format(*arena['size_mm'])),
                              ('chance level', said)]), '']
    rows = []
    for obj in arena['objects']:
        look = obj['look'] + (f" (`{obj['image']}`)" if obj['image'] else '')
        rows.append((obj['name'], look, obj['where'],
                     '{:.0f} x {:.0f} mm'.format(*obj['size_mm']),
                     measured('object_view_chance', analysis.object_chance.get(obj['name'])),
                     measured('object_turn_share', analysis.object_turns.get(obj['name']))))
    if rows:
        lines += [table(('object', 'look', 'where', 'size (w x h)', 'chance it is in view',
                         'turns that saw it'), rows), '']
    else:
        lines += ['No object in this arena: every turn should see nothing.', '']
    lines += ['**The arena from above**', '', '![the arena from above](arena.png)', '']
    return lines


def run_page(analysis, notes=()):
    """Return the Markdown report of one run from its analysis; notes: the caller's, said first."""
    run, metrics, alignment = analysis.run, analysis.metrics, analysis.alignment
    meta = run.metadata
    lines = [f'# Run {run.name}', '']
    facts = [('bag', f'`{run.path}`')]
    for key in ('preset', 'seed', 'turns_requested', 'detector', 'embedder', 'split_rule',
                'competence', 'wall_time_s', 'started'):
        if key in meta:
            facts.append((key, fmt(key, meta[key])))
    if 'split_rule' not in meta and metrics.get('split_rule'):
        facts.append(('split_rule', metrics['split_rule']))
    if 'embedder' not in meta and metrics.get('encoder'):
        facts.append(('encoder', metrics['encoder']))
    lines += [table(('', ''), facts), '']
    for note in (list(meta.get('notes') or []) + list(notes) + list(analysis.notes)
                 + list(run.problems)):
        lines.append(f'> **Note.** {note}')
        lines.append('')
    lines += ['## Arena', ''] + _arena(analysis)
    lines += ['## Figures', '']
    for name, caption in FIGURES:
        lines += [f'**{caption}**', '', f'![{caption}]({name})', '']
    lines += ['## Metrics', '', 'Computed from the bag alone (`ros2 run curiosity_report report '
              f'{run.path}`).', '', table(('metric', 'value'), _metric_rows(metrics)), '']
    lines += ['## Categories', '', 'Each leaf of the last interest tree, with what its turns '
              'saw (ground truth).', '']
    by_id = {r['category_id']: r for r in analysis.leaves}
    rows = []
    for row in sorted(alignment['leaves'], key=lambda r: r['category_id']):
        leaf = by_id.get(row['category_id'], {})
        rows.append((row['category_id'], leaf.get('point_count', ''), row['label'] or 'n/a',
                     fmt('leaf_purity', row['purity']),
                     fmt('', leaf.get('learning_progress')),
                     _box(leaf)))
    lines += [table(('category', 'turns', 'majority view', 'purity', 'learning progress',
                     'box: rotation deg x distance mm'), rows), '']
    if any(r['turns'] for r in analysis.sheet):
        lines += ['**Contact sheet: frames of each category, evenly spread over its '
                  'exemplars**', '', '![contact sheet of the categories](categories.png)', '']
    else:
        lines += ['Contact sheet: no frame of the categories in this bag (/curiosity/frame).',
                  '']
    lines += ['## Grounding (WAC)', ''] + _grounding(run.evaluation) + ['']
    lines += ['### WAC calibration and confusion', ''] + _calibration(analysis)
    lines += ['## Bag', '', table(('topic', 'type', 'messages'),
                                  [(t, k, n) for t, (k, n) in sorted(run.topics.items())]), '']
    return '\n'.join(lines) + '\n'


def _box(leaf):
    if not leaf:
        return ''
    (a, b), (c, d) = leaf['lower_bounds'], leaf['upper_bounds']
    return f'[{a:.0f}, {c:.0f}) x [{b:.0f}, {d:.0f})'


COMPARED = ('categories', 'exemplars_mean', 'leaf_purity', 'leaf_ami', 'object_leaves',
            'object_turn_share', 'object_turn_share_last_third', 'object_view_chance',
            'object_view_concentration', 'wac_paper_hits', 'wac_exact_accuracy',
            'wac_same_object_accuracy', 'wac_expected_calibration_error', 'turns_per_s')


def claims(by_preset):
    """
    Return (claim, verdict) rows: the paper's claims, checked on the measured runs.

    by_preset: {preset name: metrics}. A claim whose runs are missing is 'not measured'.
    """
    def get(name, key):
        return (by_preset.get(name) or {}).get(key)

    rows = []
    e1, e2 = get('experiment1', 'leaf_ami'), get('experiment2', 'leaf_ami')
    b = get('baseline', 'leaf_ami')
    if e1 is not None and e2 is not None:
        verdict = 'holds' if e2 > e1 else 'does not hold'
        rows.append(('Variance-of-cosine splitting (experiment2) aligns regions with objects '
                     'better than best-interest splitting (experiment1)',
                     f'{verdict}: leaf/object AMI {e2:.3f} vs {e1:.3f}; purity '
                     f"{fmt('leaf_purity', get('experiment2', 'leaf_purity'))} vs "
                     f"{fmt('leaf_purity', get('experiment1', 'leaf_purity'))}"))
    if b is not None and e2 is not None:
        rows.append(('... and better than the baseline (presence, Euclidean, best interest)',
                     f"{'holds' if e2 > b else 'does not hold'}: AMI {e2:.3f} vs {b:.3f}"))
    c2 = get('experiment2', 'object_view_concentration')
    if c2 is not None:
        first = get('experiment2', 'object_turn_share_first_third')
        last = get('experiment2', 'object_turn_share_last_third')
        trend = ('' if first is None or last is None else
                 f"; first third {fmt('object_turn_share', first)}, last third "
                 f"{fmt('object_turn_share', last)}")
        rows.append(('Experiment2: turns concentrate on objects (more than chance)',
                     f"{'holds' if c2 > 1 else 'does not hold'}: "
                     f"{fmt('object_turn_share', get('experiment2', 'object_turn_share'))} of "
                     'turns vs '
                     f"{fmt('object_view_chance', get('experiment2', 'object_view_chance'))} "
                     f"of the motor space ({get('experiment2', 'object_view_chance_source')}; "
                     f'x{c2:.2f}){trend}'))
    c3 = get('experiment3', 'object_view_concentration')
    if c2 is not None and c3 is not None:
        rows.append(('Experiment3 homes in on objects less than experiment2',
                     f"{'holds' if c3 < c2 else 'does not hold'}: x{c3:.2f} vs x{c2:.2f}"))
    for name, paper in (('experiment2', '5/16'), ('experiment3', '6/16')):
        hits, n = get(name, 'wac_paper_hits'), get(name, 'wac_paper_rows')
        if hits is not None:
            rows.append((f'WAC exact hits, {name} (paper: {paper}, random 1/16)',
                         f'{hits}/{n} measured; exact accuracy over all held-out exemplars '
                         f"{fmt('wac_exact_accuracy', get(name, 'wac_exact_accuracy'))}, "
                         f"random {fmt('wac_random_baseline', get(name, 'wac_random_baseline'))}"))
    return rows


def comparison_page(rows, notes=()):
    """
    Return the Markdown comparison of runs.

    rows: [{'label', 'report' (relative link to its page), 'metrics'}], one per run.
    """
    header = ['run'] + [dict(METRICS).get(k, k).split(':')[0].split(' (')[0] for k in COMPARED]
    body = []
    for row in rows:
        m = row['metrics']
        cells = [f"[{row['label']}]({row['report']})"]
        for key in COMPARED:
            value = fmt(key, m.get(key))
            if key == 'wac_paper_hits' and m.get(key) is not None:
                value = f"{m[key]}/{m.get('wac_paper_rows')}"
            cells.append(value)
        body.append(cells)
    by_preset = {row.get('preset', row['label']): row['metrics'] for row in rows}
    lines = ['# The presets side by side', '']
    for note in notes:
        lines += [f'> **Note.** {note}', '']
    lines += [table(header, body), '', '![the presets side by side](comparison.png)', '',
              "## The paper's claims, measured", '',
              table(('claim', 'measured'), claims(by_preset) or [('(no run to compare)', '')]),
              '', 'One seed per preset: a difference smaller than the spread between seeds '
              'means nothing; rerun with other seeds (`--seed`) before reading much into it.',
              '', f"Labels: each turn's view is its largest object in view or '{NONE}'.", '']
    return '\n'.join(lines) + '\n'
