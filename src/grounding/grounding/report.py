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
    return '\n'.join(lines) + '\n'
