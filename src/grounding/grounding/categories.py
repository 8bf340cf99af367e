# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The categories a grounder holds, as a table a person reads before teaching words.

A category id is the id of a leaf of the interest tree, and a leaf that splits is no category any
more (its children are, with new ids): the ids of a run's end are not those of its start. So the
table lists the current ones: id, word (its own or, in brackets, an ancestor's), the motor region
(rotation and distance bounds), exemplars, and the object most of its exemplars show with that
share (the simulator's ground truth; the evaluation's majority-object rule).
"""

from collections import Counter

from .report import table


def category_rows(grounder):
    """Return one dict per category: id, word, inherited, lower, upper, exemplars, object."""
    rows = []
    if grounder.tree is None:
        return rows
    tree = grounder.tree
    for category in tree.category_ids:
        turns = tree.turns_of(category)
        seen = Counter(o for o in (grounder.truth_of_turn(t) for t in turns) if o is not None)
        name, share = None, None
        if seen:
            name, count = min(seen.items(), key=lambda item: (-item[1], item[0]))
            share = count / sum(seen.values())
        own = grounder.lexicon.word_for(category)
        word = grounder.lexicon.word_for(category, tree.ancestors(category))
        lower, upper = grounder.bounds.get(category, (None, None))
        rows.append({'category_id': category, 'word': word, 'inherited': bool(word) and not own,
                     'lower': lower, 'upper': upper, 'exemplars': len(turns),
                     'object': name, 'object_share': share})
    return rows


def _span(row, axis, digits):
    if row['lower'] is None or len(row['lower']) <= axis:
        return 'n/a'
    return f"{row['lower'][axis]:.{digits}f} .. {row['upper'][axis]:.{digits}f}"


def render_categories(rows, turn_index=None, where=''):
    """Return the Markdown of category_rows: a title line, then the table."""
    at = '' if turn_index is None else f' at turn {turn_index}'
    title = f'# {len(rows)} categories{at}' + (f' ({where})' if where else '')
    if not rows:
        return f'{title}\n\nNo interest tree yet: no categories.\n'
    body = [(r['category_id'],
             (f"({r['word']})" if r['inherited'] else r['word']) or '',
             _span(r, 0, 1), _span(r, 1, 0), r['exemplars'],
             'n/a' if r['object'] is None else
             f"{r['object']} ({100 * r['object_share']:.0f} %)")
            for r in rows]
    return '\n'.join([title, '', table(('category', 'word', 'rotation (deg)', 'distance (mm)',
                                        'exemplars', 'object in view (share)'), body),
                      '', 'Label one: ros2 service call /grounding/label_category '
                      'curiosity_msgs/srv/LabelCategory "{category_id: ID, word: WORD}"']) + '\n'
