# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Per-run metrics that answer the paper's claims, from the bag alone.

analyse(run) reduces a run once into a RunAnalysis: the metrics dict and everything the
figures and the page draw (labels, leaves, bounds, view map, rolling shares).

- Region/object alignment: each leaf of the last interest tree holds turns; each turn saw one
  object or none (ground truth, curiosity_common.ground_truth.object_in_view). *Purity* =
  share of a leaf's turns showing its majority label, averaged over leaves weighted by their
  turns; *AMI* = adjusted mutual information between leaf and label (scikit-learn; 0 =
  chance, 1 = leaves are exactly the objects), which, unlike purity, does not reward many
  small leaves.
- Concentration on objects: share of turns that saw an object against the share of the motor
  space where an object is in view (the chance level of uniform sampling). That chance level
  (object_view_chance) is the arena's own when the bag records it (/cozmo/arena: the bridge's
  simulator ground truth over a uniform grid of motor commands, the same for every run in that
  arena); for older bags, or a real robot's, it is estimated from the run's own ground truth
  (object_space_share): each cell of a 1 deg x 5 mm grid takes the label of the nearest turn in
  (rotation, distance), both scaled to [0, 1], the rotation periodic -- an estimate that moves
  with where the robot went.
- WAC: the evaluation's accuracies with their 95 % intervals, its calibration (expected
  calibration error, reliability bins, AUROC of confidence for right vs wrong, accuracy at 80 %
  coverage) and confusion matrices, taken from the evaluation JSON where it has them (a field
  an older wac did not write is None: "not measured"); the mean confidence of right and wrong
  predictions, and the confusion matrices when absent, from its held-out predictions.
- Contact sheets: per category (leaf), up to 8 of its turns evenly spread, whose frames show
  what the category holds.
- Learning progress, categories, exemplars per category, throughput, and where a turn's time
  goes (motion, perception, model: the Turn's stage times, when filled).
"""

from dataclasses import dataclass, field
import math
import pathlib
from types import SimpleNamespace

from curiosity_common.calibration import ece_if_calibrated
from curiosity_common.ground_truth import NONE, object_in_view
from curiosity_common.motor import MOTOR_BOUNDS
from curiosity_common.slow_turns import SlowTurns
from curiosity_common.status import STATUS_OK
import numpy as np
from scipy.spatial import cKDTree
from sklearn.metrics import (adjusted_mutual_info_score, confusion_matrix,
                             normalized_mutual_info_score)

from .ground_truth import pair_truths

GRID_STEP = (1.0, 5.0)          # deg, mm
ROLLING_WINDOW = 30
PROGRESS_WINDOW = 20            # turns in the progress figure's running mean
SHEET_FRAMES = 8                # frames per category on the contact sheet
ARENA_SIZE_MM = (762.0, 508.0)  # the simulator's default arena (a layout without `arena`)


@dataclass(frozen=True)
class RunAnalysis:
    """
    One run reduced once: what the metrics table, the figures and the page are drawn from.

    The figures and the page read these fields only, so a figure cannot disagree with the
    table about a turn's label, the bounds or the view map.
    """

    run: object                 # the bag's records (bag.Run)
    ok: list                    # TurnRecords with STATUS_OK, by index
    failed: list                # the others
    labels: dict                # turn index -> object in view or NONE (OK turns with a truth)
    labelled: list              # the OK turns that have a label, by index
    leaves: list                # leaf regions of the last tree
    bounds: tuple               # ((rot_lo, rot_hi), (dist_lo, dist_hi))
    alignment: dict             # leaf_alignment(): per-leaf rows and the scores
    view_map: object            # (rotation centres, distance centres, label grid) or None
    window: int                 # turns of the rolling shares
    truth_share: object         # rolling share of labelled turns that saw an object
    perception_share: object    # rolling share of OK turns where perception kept one
    progress_window: int        # turns of the learning-progress running mean
    progress_mean: object       # that running mean, aligned on ok[progress_window - 1:]
    metrics: dict               # the table's values (metrics.json)
    notes: list = field(default_factory=list)   # what the page should say about the data
    arena: object = None        # arena_summary(): the layout's objects, its chance; or None
    object_chance: dict = field(default_factory=dict)   # object -> chance share (per source)
    object_turns: dict = field(default_factory=dict)    # object -> share of labelled turns
    confusion: object = None    # {'labels', 'names', 'matrix', 'source'} of categories, or None
    object_confusion: object = None     # the same over objects, or None
    reliability: object = None  # [{low, high, count, mean_confidence, accuracy}] or None
    sheet: list = field(default_factory=list)   # contact_sheet() rows


def leaves(tree):
    """Return the leaf regions of a tree snapshot dict (empty without one)."""
    return [r for r in (tree or {}).get('regions', []) if r['is_leaf']]


def motor_bounds(tree):
    """Return ((rot_lo, rot_hi), (dist_lo, dist_hi)) from the tree's root, or the paper's."""
    regions = (tree or {}).get('regions') or []
    if regions and len(regions[0]['lower_bounds']) == 2:
        root = regions[0]
        return tuple(zip(root['lower_bounds'], root['upper_bounds']))
    return MOTOR_BOUNDS


def turn_labels(ok, truths, problems=None):
    """
    Return {turn index: label} of the OK turns that have ground truth (NONE or an object).

    A GroundTruth whose lists disagree in length labels nothing; it is said in problems.
    """
    labels = {}
    for turn, truth in zip(ok, pair_truths(ok, truths)):
        if truth is None:
            continue
        try:
            labels[turn.index] = object_in_view(truth.object_names, truth.image_area_fractions)
        except ValueError as error:
            if problems is not None:
                problems.append(f'ground truth of frame {truth.frame_index} (turn '
                                f'{turn.index}): {error}; the turn is left unlabelled')
    return labels


def leaf_alignment(leaf_rows, labels):
    """
    Return the alignment of leaves with what their turns saw.

    {'leaves': [{category_id, turns, label, purity}], 'purity', 'ami', 'nmi', 'object_leaves'};
    the three scores are None when fewer than two labelled turns fall in the leaves.
    """
    rows, leaf_of, label_of = [], [], []
    for leaf in leaf_rows:
        seen = [labels[i] for i in leaf['point_turn_indices'] if i in labels]
        if not seen:
            rows.append({'category_id': leaf['category_id'], 'turns': 0, 'label': None,
                         'purity': None})
            continue
        names, counts = np.unique(seen, return_counts=True)
        best = int(np.argmax(counts))
        rows.append({'category_id': leaf['category_id'], 'turns': len(seen),
                     'label': str(names[best]), 'purity': counts[best] / len(seen)})
        leaf_of += [leaf['category_id']] * len(seen)
        label_of += seen
    out = {'leaves': rows, 'purity': None, 'ami': None, 'nmi': None,
           'object_leaves': sum(1 for r in rows if r['label'] not in (None, NONE))}
    if len(label_of) >= 2:
        weights = np.array([r['turns'] for r in rows if r['turns']], float)
        purities = np.array([r['purity'] for r in rows if r['turns']], float)
        out['purity'] = float(np.sum(weights * purities) / np.sum(weights))
        out['ami'] = float(adjusted_mutual_info_score(label_of, leaf_of))
        out['nmi'] = float(normalized_mutual_info_score(label_of, leaf_of))
    return out


def view_map(points, names, bounds, step=GRID_STEP):
    """
    Return (rotation_centres, distance_centres, label grid) by 1-nearest labelled turn.

    points: (n, 2) executed (rotation_deg, distance_mm); names: their labels. The grid is
    indexed [distance, rotation]; None when there is no point.
    """
    points = np.asarray(points, float).reshape(-1, 2)
    if not len(points):
        return None
    (r0, r1), (d0, d1) = bounds
    rot = np.arange(r0 + step[0] / 2, r1, step[0])
    dist = np.arange(d0 + step[1] / 2, d1, step[1])
    scale = np.array([r1 - r0, d1 - d0])
    # The rotation wraps around: copies one turn either side make the nearest search periodic.
    shifted = [points + [k * (r1 - r0), 0.0] for k in (-1, 0, 1)]
    tree = cKDTree(np.concatenate(shifted) / scale)
    rr, dd = np.meshgrid(rot, dist)
    _, nearest = tree.query(np.column_stack([rr.ravel(), dd.ravel()]) / scale)
    labels = np.asarray(list(names) * 3, dtype=object)[nearest].reshape(rr.shape)
    return rot, dist, labels


def rolling_share(flags, window=ROLLING_WINDOW):
    """Return the share of True over the last `window` entries at each position."""
    flags = np.asarray(flags, float)
    if not len(flags):
        return flags
    sums = np.cumsum(np.concatenate([[0.0], flags]))
    ends = np.arange(1, len(flags) + 1)
    starts = np.maximum(0, ends - window)
    return (sums[ends] - sums[starts]) / (ends - starts)


def _share(values):
    values = list(values)
    return float(np.mean(values)) if values else None


def finite(value):
    """Return value as a float when it is a finite number (not a bool), else None."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.number)):
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def interval(value):
    """Return (low, high) of a [low, high] list or a {'low', 'high'} dict; (None, None) else."""
    if isinstance(value, dict):
        value = (value.get('low'), value.get('high'))
    if isinstance(value, (list, tuple)) and len(value) == 2:
        low, high = finite(value[0]), finite(value[1])
        if low is not None and high is not None:
            return low, high
    return None, None


def _share_field(value):
    # nothing_seen_to_object: a share, or {'share': ..., 'count': ...}.
    return finite(value.get('share')) if isinstance(value, dict) else finite(value)


def _confidences(predictions):
    return [c for c in (finite(row.get('confidence')) for row in predictions or []
                        if isinstance(row, dict)) if c is not None]


def mean_confidence(predictions):
    """Return (mean confidence of right predictions, of wrong ones): exact category match."""
    right, wrong = [], []
    for row in predictions or []:
        if not isinstance(row, dict):
            continue
        confidence = finite(row.get('confidence'))
        if confidence is None or row.get('actual') is None:
            continue
        (right if row.get('predicted') == row.get('actual') else wrong).append(confidence)
    return (float(np.mean(right)) if right else None, float(np.mean(wrong)) if wrong else None)


def _evaluation_summary(evaluation):
    if not isinstance(evaluation, dict):
        return {}
    table = evaluation.get('paper_table') or []
    out = {'wac_categories': len(evaluation.get('evaluated_categories') or []),
           'wac_paper_hits': evaluation.get('paper_exact_hits'), 'wac_paper_rows': len(table),
           'wac_exact_accuracy': evaluation.get('exact_accuracy'),
           'wac_same_object_accuracy': evaluation.get('same_object_accuracy'),
           'wac_random_baseline': evaluation.get('random_baseline'),
           'wac_shuffled_exact_accuracy': evaluation.get('shuffled_exact_accuracy')}
    for name in ('exact_accuracy', 'same_object_accuracy'):
        low, high = interval(evaluation.get(f'{name}_ci'))
        out[f'wac_{name}_ci_low'], out[f'wac_{name}_ci_high'] = low, high
    for name in ('expected_calibration_error', 'auroc_right_vs_wrong',
                 'accuracy_at_80_coverage'):
        out[f'wac_{name}'] = finite(evaluation.get(name))
    out['wac_nothing_seen_to_object'] = _share_field(evaluation.get('nothing_seen_to_object'))
    right, wrong = mean_confidence(evaluation.get('predictions'))
    out.update(wac_mean_confidence_right=right, wac_mean_confidence_wrong=wrong)
    # From the predictions, so that a bag recorded before the evaluation carried it has it too.
    out['wac_ece_if_calibrated'] = ece_if_calibrated(_confidences(evaluation.get('predictions')))
    return out


def _where(obj):
    if obj.get('position_mm') is not None:
        x, y = obj['position_mm']
        return f'at ({x:.0f}, {y:.0f}) mm'
    return f"bearing {obj['bearing_deg']:.0f} deg, {obj['distance_mm']:.0f} mm"


def _layout_object(raw):
    # The layout file's object entry -> where it stands and faces (the bridge's rules: a
    # position or a bearing and distance; facing the centre unless facing_deg says otherwise).
    if raw.get('position_mm') is not None:
        x, y = (float(v) for v in raw['position_mm'])
    else:
        bearing, distance = float(raw['bearing_deg']), float(raw['distance_mm'])
        x, y = distance * math.cos(math.radians(bearing)), distance * math.sin(
            math.radians(bearing))
    facing = raw.get('facing_deg')
    facing = math.degrees(math.atan2(-y, -x)) if facing is None else float(facing)
    width, height = (float(v) for v in raw['size_mm'])
    return {'name': str(raw['name']), 'look': str(raw.get('look', '')), 'position': (x, y),
            'facing_deg': facing, 'size_mm': (width, height), 'where': _where(raw),
            'image': str(raw.get('image') or ''), 'marker': bool(raw.get('marker', False))}


def arena_summary(arena, notes=None):
    """
    Return what the report shows of a bag's arena (RunBag.arena), or None without one.

    {'source', 'file', 'sha256', 'size_mm', 'objects': [{name, look, position, facing_deg,
    size_mm, where, image, marker}], 'chance' (finite or None), 'object_shares', 'grid'}. An
    object entry the report cannot place is left out and said in notes.
    """
    if not isinstance(arena, dict):
        return None
    layout = arena.get('layout') if isinstance(arena.get('layout'), dict) else {}
    size = (layout.get('arena') or {}).get('size_mm') if isinstance(
        layout.get('arena'), dict) else None
    try:
        size = tuple(float(v) for v in size) if size is not None else ARENA_SIZE_MM
        if len(size) != 2:
            raise ValueError
    except (TypeError, ValueError):
        if notes is not None:
            notes.append(f"The arena layout's arena.size_mm {size!r} is not [x, y]: drawn "
                         'at the default size.')
        size = ARENA_SIZE_MM
    objects = []
    for i, raw in enumerate(layout.get('objects') or []):
        try:
            objects.append(_layout_object(raw))
        except (KeyError, TypeError, ValueError, AttributeError) as error:
            if notes is not None:
                notes.append(f'Arena layout object {i + 1} cannot be placed '
                             f'({type(error).__name__}: {error}): left out of the arena figure.')
    shares = arena.get('object_shares')
    shares = {str(k): finite(v) for k, v in shares.items()} if isinstance(shares, dict) else {}
    source = str(arena.get('source') or '')
    return {'source': source, 'file': pathlib.PurePath(source).name if source else '',
            'sha256': str(arena.get('sha256') or ''), 'size_mm': size, 'objects': objects,
            'chance': finite(arena.get('object_in_view_share')),
            'object_shares': {k: v for k, v in shares.items() if v is not None},
            'grid': arena.get('grid') if isinstance(arena.get('grid'), dict) else {}}


def view_chance(arena, grid):
    """
    Return (chance, source, {object: chance}): the share of the motor space seeing an object.

    source 'arena': the bag's recorded arena (its simulator ground truth over a grid of motor
    commands); 'turns': estimated from the run's turns (view_map), for a bag without a finite
    arena share; None when neither is there.
    """
    if arena is not None and arena['chance'] is not None:
        return arena['chance'], 'arena', dict(arena['object_shares'])
    if grid is None:
        return None, None, {}
    names = grid[2]
    per_object = {str(n): float(np.mean(names == n)) for n in np.unique(names) if n != NONE}
    return float(np.mean(names != NONE)), 'turns', per_object


def category_objects(evaluation, alignment):
    """Return {category id: majority object}: the WAC evaluation's, else the report's leaves."""
    out = {r['category_id']: r['label'] for r in alignment['leaves'] if r['label']}
    for row in (evaluation or {}).get('categories') or []:
        if isinstance(row, dict) and row.get('category_id') is not None and row.get('object'):
            out[int(row['category_id'])] = str(row['object'])
    return out


def _given_matrix(value, what, notes):
    if value is None:
        return None
    try:
        labels = list(value['labels'])
        matrix = np.asarray(value['matrix'], float)
        if matrix.shape != (len(labels), len(labels)) or not np.all(np.isfinite(matrix)):
            raise ValueError(f'a {matrix.shape} matrix for {len(labels)} labels')
    except (KeyError, TypeError, ValueError) as error:
        notes.append(f"The WAC evaluation's {what} is unusable ({error}): computed from its "
                     'predictions instead.')
        return None
    return labels, matrix.astype(int)


def _predicted_pairs(evaluation, actual, predicted):
    pairs = []
    for row in (evaluation or {}).get('predictions') or []:
        if isinstance(row, dict) and row.get(actual) is not None \
                and row.get(predicted) is not None:
            pairs.append((row[actual], row[predicted]))
    return pairs


def _confusion(evaluation, field, actual, predicted, cast, order, notes):
    """
    Return (labels, matrix, source) of the evaluation's `field`, else counted from predictions.

    cast and order make the labels of the predictions' (actual, predicted) pairs; None when
    there is neither.
    """
    given = _given_matrix(evaluation.get(field), field, notes)
    if given is not None:
        return (*given, 'wac')
    pairs = [(cast(a), cast(p)) for a, p in _predicted_pairs(evaluation, actual, predicted)]
    if not pairs:
        return None
    labels = sorted({v for pair in pairs for v in pair}, key=order)
    matrix = confusion_matrix([a for a, _ in pairs], [p for _, p in pairs], labels=labels)
    return labels, matrix, 'predictions'


def category_confusion(evaluation, majority, notes):
    """
    Return the WAC confusion matrix of categories (rows actual, columns predicted), or None.

    {'labels': category ids, 'names': their majority objects, 'matrix', 'source': 'wac' (the
    evaluation's `confusion`) or 'predictions' (counted here from its held-out predictions)}.
    """
    if evaluation is None:
        return None
    found = _confusion(evaluation, 'confusion', 'actual', 'predicted', int, None, notes)
    if found is None:
        return None
    labels, matrix, source = found
    return {'labels': labels, 'names': [majority.get(int(c), '?') if _is_int(c) else '?'
                                        for c in labels], 'matrix': matrix, 'source': source}


def _is_int(value):
    try:
        int(value)
    except (TypeError, ValueError):
        return False
    return True


def object_confusion(evaluation, notes):
    """Return the WAC confusion matrix over objects (actual object vs predicted), or None."""
    if evaluation is None:
        return None
    # Objects by name, 'nothing seen' last.
    found = _confusion(evaluation, 'object_confusion', 'actual_object', 'predicted_object', str,
                       lambda n: (n == NONE, n), notes)
    if found is None:
        return None
    labels, matrix, source = found
    return {'labels': [str(v) for v in labels], 'names': [str(v) for v in labels],
            'matrix': matrix, 'source': source}


BIN_KEYS = ('low', 'high', 'count', 'mean_confidence', 'accuracy')


def reliability_bins(evaluation, notes):
    """Return the evaluation's reliability bins as dicts of BIN_KEYS, or None when absent."""
    bins = (evaluation or {}).get('reliability')
    if not isinstance(bins, (list, tuple)) or not bins:
        return None
    out = []
    for entry in bins:
        if isinstance(entry, (list, tuple)) and len(entry) == len(BIN_KEYS):
            entry = dict(zip(BIN_KEYS, entry))
        if not isinstance(entry, dict) or finite(entry.get('low')) is None \
                or finite(entry.get('high')) is None:
            notes.append(f"The WAC evaluation's reliability bin {entry!r} is not "
                         '{low, high, count, mean_confidence, accuracy}: no reliability diagram.')
            return None
        out.append({'low': finite(entry['low']), 'high': finite(entry['high']),
                    'count': int(finite(entry.get('count')) or 0),
                    'mean_confidence': finite(entry.get('mean_confidence')),
                    'accuracy': finite(entry.get('accuracy'))})
    return out


def spread(items, count=SHEET_FRAMES):
    """Return up to count of items evenly spread over them, first and last included."""
    items = list(items)
    if len(items) <= count:
        return items
    return [items[i] for i in np.unique(np.linspace(0, len(items) - 1, count).round().astype(int))]


def contact_sheet(leaf_rows, majority, frames, count=SHEET_FRAMES):
    """
    Return one row per leaf (by category id): the turns whose frames show it on the sheet.

    [{'category_id', 'object' (majority, or None), 'exemplars' (the leaf's points), 'turns'
    (up to count of its turns that have a frame, evenly spread over them, in turn order)}].
    """
    rows = []
    for leaf in sorted(leaf_rows, key=lambda r: r['category_id']):
        with_frame = sorted(i for i in leaf['point_turn_indices'] if i in frames)
        rows.append({'category_id': leaf['category_id'],
                     'object': majority.get(leaf['category_id']),
                     'exemplars': leaf['point_count'], 'turns': spread(with_frame, count)})
    return rows


def _running_mean(values, window):
    window = max(1, min(window, len(values)))
    if not len(values):
        return window, np.zeros(0)
    return window, np.convolve(values, np.ones(window) / window, mode='valid')


def missing_turns(indices):
    """Return the [first, last] runs of turn indices absent between 0 and the largest one."""
    present, gaps, start = set(indices), [], None
    for index in range(max(present) + 1 if present else 0):
        if index not in present and start is None:
            start = index
        elif index in present and start is not None:
            gaps.append((start, index - 1))
            start = None
    return gaps


def interruptions(turns, most=10):
    """Return lines naming the run's bridge restarts, stretches of failed turns and stalls."""
    turns = sorted(turns, key=lambda t: t.index)
    if not turns:
        return []
    start = turns[0].stamp_s

    def when(turn):
        return f'{turn.stamp_s - start:.1f} s into the run'

    restarts, stretches, stalls = [], [], []
    watch = SlowTurns()
    for turn in turns:
        if 'the bridge restarted' in turn.status_message:
            restarts.append(f'The bridge restarted before turn {turn.index} ({when(turn)}).')
        if turn.status != STATUS_OK:
            if stretches and stretches[-1][-1].index == turn.index - 1:
                stretches[-1].append(turn)
            else:
                stretches.append([turn])
        motion, perception, model = turn.times
        slow = watch.check(SimpleNamespace(index=turn.index, status=turn.status,
                                           motion_time_s=motion, perception_time_s=perception,
                                           model_time_s=model))
        if slow:
            stalls.append(f'A stall: {slow} ({when(turn)}).')
    lines = restarts[:most]
    for stretch in stretches[:most]:
        first, last = stretch[0], stretch[-1]
        span = (f'Turn {first.index}' if first is last
                else f'Turns {first.index}-{last.index}')
        why = first.status_message.split('; the bridge restarted')[0] or 'no message'
        lines.append(f'{span} failed ({when(first)}): {why}. An outage of the bridge or the '
                     'link?')
    lines += stalls[:most]
    more = max(0, len(restarts) - most) + max(0, len(stretches) - most) + max(
        0, len(stalls) - most)
    if more:
        lines.append(f'... and {more} more restarts, failed stretches or stalls.')
    return lines


def analyse(run, window=ROLLING_WINDOW):
    """Reduce a run (bag.Run) once into the RunAnalysis the table, figures and page share."""
    notes = []
    ok = [t for t in run.turns if t.status == STATUS_OK]
    failed = [t for t in run.turns if t.status != STATUS_OK]
    labels = turn_labels(ok, run.truths, notes)
    labelled = [t for t in ok if t.index in labels]
    leaf_rows = leaves(run.tree)
    bounds = motor_bounds(run.tree)
    alignment = leaf_alignment(leaf_rows, labels)
    grid = view_map([t.executed for t in labelled], [labels[t.index] for t in labelled], bounds)
    in_view = [labels[t.index] != NONE for t in labelled]
    progress_window, progress_mean = _running_mean(
        np.array([t.learning_progress for t in ok], float), PROGRESS_WINDOW)
    if not run.turns:
        notes.append('The bag holds no /curiosity/turn message: the figures are empty.')
    gaps = missing_turns(t.index for t in run.turns)
    if gaps:
        shown = ', '.join(f'{a}' if a == b else f'{a}-{b}' for a, b in gaps[:10])
        count = sum(b - a + 1 for a, b in gaps)
        notes.append(f'{count} turns are missing from the bag (indices {shown}'
                     f"{', ...' if len(gaps) > 10 else ''}): a lost or left-out storage file? "
                     'The metrics cover the turns that are there.')
    notes.extend(interruptions(run.turns))
    if run.turns and not run.truths:
        notes.append('The bag holds no /cozmo/ground_truth (not the simulator?): the metrics '
                     'that need what was in view are n/a.')
    arena = arena_summary(getattr(run, 'arena', None), notes)
    metrics = _metrics(run, ok, labels, labelled, in_view, leaf_rows, alignment, grid, window)
    chance, source, object_chance = view_chance(arena, grid)
    turn_share = metrics['object_turn_share']
    metrics.update(object_view_chance=chance, object_view_chance_source=source,
                   object_view_concentration=(turn_share / chance if turn_share is not None
                                              and chance else None))
    object_turns = {}
    if labelled:
        names = [labels[t.index] for t in labelled]
        for name in sorted(set(names) | set(object_chance)):
            if name != NONE:
                object_turns[name] = names.count(name) / len(names)
    evaluation = run.evaluation if isinstance(run.evaluation, dict) else None
    majority = category_objects(evaluation, alignment)
    return RunAnalysis(
        run=run, ok=ok, failed=failed, labels=labels, labelled=labelled, leaves=leaf_rows,
        bounds=bounds, alignment=alignment, view_map=grid, window=window,
        truth_share=rolling_share(in_view, window),
        perception_share=rolling_share([t.object_present for t in ok], window),
        progress_window=progress_window, progress_mean=progress_mean,
        metrics=metrics, notes=notes, arena=arena, object_chance=object_chance,
        object_turns=object_turns,
        confusion=category_confusion(evaluation, majority, notes),
        object_confusion=object_confusion(evaluation, notes),
        reliability=reliability_bins(evaluation, notes),
        sheet=contact_sheet(leaf_rows, majority, getattr(run, 'frames', {}) or {}))


def _metrics(run, ok, labels, labelled, in_view, leaf_rows, alignment, grid, window):
    sizes = [r['point_count'] for r in leaf_rows]
    space_share = None if grid is None else float(np.mean(grid[2] != NONE))
    turn_share = _share(in_view)
    third = len(in_view) // 3
    times = np.array([t.times for t in ok], float).reshape(-1, 3)
    log_times = [t.log_time_s for t in run.turns]
    span = (max(log_times) - min(log_times)) if len(log_times) > 1 else 0.0
    out = {
        'turns': len(run.turns), 'ok_turns': len(ok), 'failed_turns': len(run.turns) - len(ok),
        'snapshots': run.tree_count, 'categories': len(leaf_rows),
        'exemplars_min': min(sizes) if sizes else None,
        'exemplars_mean': float(np.mean(sizes)) if sizes else None,
        'exemplars_max': max(sizes) if sizes else None,
        'paired_turns': len(labels),
        'object_turn_share': turn_share,
        'object_turn_share_first_third': _share(in_view[:third]) if third else None,
        'object_turn_share_last_third': _share(in_view[-third:]) if third else None,
        'object_space_share': space_share,
        'concentration': (turn_share / space_share if turn_share is not None and space_share
                          else None),
        'perception_object_share': _share(t.object_present for t in ok),
        'perception_agreement': _share(t.object_present == (labels[t.index] != NONE)
                                       for t in labelled),
        'leaf_purity': alignment['purity'], 'leaf_ami': alignment['ami'],
        'leaf_nmi': alignment['nmi'],
        'object_leaves': alignment['object_leaves'],
        'mean_learning_progress': _share(t.learning_progress for t in ok),
        'random_goal_share': _share(t.goal_was_random for t in run.turns),
        'turns_per_s': (len(run.turns) - 1) / span if span > 0 else None,
        'motion_time_s': float(times[:, 0].mean()) if len(times) else None,
        'perception_time_s': float(times[:, 1].mean()) if len(times) else None,
        'model_time_s': float(times[:, 2].mean()) if len(times) else None,
        'encoder': ok[0].encoder_name if ok else None,
        'seed': run.turns[0].seed if run.turns else None,
        'split_rule': (run.tree or {}).get('split_rule'),
        'rolling_window': window,
    }
    out.update(_evaluation_summary(run.evaluation))
    return out
