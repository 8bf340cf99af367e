# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Markdown rendering of an :class:`grounding.evaluation.Evaluation`."""


def _pct(value):
    return 'n/a' if value is None else f'{100.0 * value:.1f} %'


def _cell(value):
    return '' if value is None else str(value).replace('|', '\\|')


def table(header, rows):
    """Return a Markdown table: a header row, the separator, one line per row."""
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    lines += ['| ' + ' | '.join(_cell(v) for v in row) + ' |' for row in rows]
    return '\n'.join(lines)


def _interval(value, ci):
    if value is None:
        return 'n/a'
    if ci is None:
        return _pct(value)
    return f'{_pct(value)} [{100.0 * ci[0]:.1f}, {100.0 * ci[1]:.1f}]'


def _number(value, digits=3):
    return 'n/a' if value is None else f'{value:.{digits}f}'


def _nothing_seen(e):
    if e.nothing_seen_to_object_count is None:
        return 'n/a'
    k, n = e.nothing_seen_to_object_count
    return f'{k}/{n} = {_pct(e.nothing_seen_to_object)}' if n else '0/0'


def _options(options):
    if not options:
        return ''
    shown = []
    for name, value in options.items():
        if isinstance(value, (list, tuple)):
            value = '[' + ', '.join(f'{v:g}' for v in value) + ']'
        shown.append(f'{name} {value}')
    return 'WAC options: ' + ', '.join(shown) + '.'


def _matrix(title, data):
    if not data or not data['labels']:
        return []
    labels = [str(v) for v in data['labels']]
    rows = [[labels[i]] + list(counts) for i, counts in enumerate(data['matrix'])]
    return [f'## {title}', '', 'Rows: actual; columns: predicted.', '',
            table(['actual \\ predicted'] + labels, rows), '']


def _verdict(row):
    if row.actual == row.predicted:
        return 'exact'
    if row.actual_object is not None and row.actual_object == row.predicted_object:
        return 'same object'
    return 'miss'


def render_markdown(evaluation, title='WAC evaluation'):
    """Return the report: summary metrics, the paper's table, then the categories."""
    e = evaluation
    evaluated = e.evaluated_categories
    k = len(evaluated)
    counts = e.exemplar_counts()
    n_scored = len(e.predictions)
    at_turn = '' if e.turn_index is None else f' at turn {e.turn_index}'
    lines = [f'# {title}{at_turn}', '',
             f'Seed {e.seed}; per category {100 * (1 - e.test_fraction):.0f} / '
             f'{100 * e.test_fraction:.0f} train / held-out split.', '']
    if e.options:
        lines += [_options(e.options), '']
    summary = [
        ('categories (with exemplars)', len(e.categories)),
        ('categories evaluated (with a classifier)', k),
        ('exemplars', sum(c.exemplars for c in e.categories)),
        ('exemplars per category (min / mean / max)',
         'n/a' if counts is None else f'{counts[0]} / {counts[1]:.2f} / {counts[2]}'),
        ('paper-style exact (first held-out exemplar per category)', f'{e.paper_exact_hits}/{k}'),
        ('paper-style same object', 'n/a' if e.paper_same_object_hits is None
         else f'{e.paper_same_object_hits}/{k}'),
        (f'exact accuracy (all {n_scored} held-out)', _pct(e.exact_accuracy)),
        ('same-object accuracy (all held-out)', _pct(e.same_object_accuracy)),
        ('category purity', _pct(e.purity)),
        ('random baseline (1 / categories evaluated)',
         'n/a' if e.random_baseline is None else f'1/{k} = {_pct(e.random_baseline)}'),
        ('shuffled-prediction baseline, exact', _pct(e.shuffled_exact_accuracy)),
        ('shuffled-prediction baseline, same object', _pct(e.shuffled_same_object_accuracy)),
        ('exact accuracy, 95 % Wilson interval',
         _interval(e.exact_accuracy, e.exact_accuracy_ci)),
        ('same-object accuracy, 95 % Wilson interval',
         _interval(e.same_object_accuracy, e.same_object_accuracy_ci)),
        ('expected calibration error (10 bins)', _number(e.expected_calibration_error)),
        ('the same, of a perfectly calibrated confidence (its floor at this n)',
         _number(e.ece_if_calibrated)),
        ('AUROC of confidence, right vs wrong', _number(e.auroc_right_vs_wrong)),
        ('accuracy of the 80 % most confident', _pct(e.accuracy_at_80_coverage)),
        ("'nothing seen' exemplars put in an object's category", _nothing_seen(e)),
        ('exemplars without ground truth', e.exemplars_without_ground_truth),
        ('tree points whose turn never arrived', e.missing_exemplars),
    ]
    lines += [table(('metric', 'value'), summary), '']
    lines += ['## Paper table (one held-out exemplar per category)', '',
              table(('actual category', 'predicted category', 'confidence', 'actual object',
                     'predicted object', 'verdict'),
                    [(r.actual, r.predicted, f'{r.confidence:.3f}', r.actual_object,
                      r.predicted_object, _verdict(r)) for r in e.paper_table]), '']
    lines += ['## Categories', '',
              table(('category', 'exemplars', 'train', 'held out', 'object', 'purity',
                     'held-out hits', 'classifier'),
                    [(c.category_id, c.exemplars, c.train, c.test, c.object,
                      None if c.purity is None else f'{c.purity:.2f}',
                      f'{c.hits}/{c.test}' if c.trained else '',
                      'yes' if c.trained else 'no: ' + e.skipped.get(c.category_id, ''))
                     for c in e.categories])]
    lines.append('')
    if any(b['count'] for b in e.reliability):
        lines += ['## Reliability (the 10 confidence bins that hold predictions; exact hits)', '',
                  table(('confidence', 'predictions', 'mean confidence', 'accuracy'),
                        [(f"[{b['low']:.1f}, {b['high']:.1f}{']' if b['high'] >= 1 else ')'}",
                          b['count'], _number(b['mean_confidence']), _pct(b['accuracy']))
                         for b in e.reliability if b['count']]), '']
    lines += _matrix('Confusion (categories)', e.confusion)
    lines += _matrix('Confusion (majority objects)', e.object_confusion)
    return '\n'.join(lines).rstrip('\n') + '\n'
