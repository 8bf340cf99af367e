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
  space where an object is in view (the chance level of uniform sampling). The latter is
  estimated from the run's own ground truth: each cell of a 1 deg x 5 mm grid takes the label
  of the nearest turn in (rotation, distance), both scaled to [0, 1], the rotation periodic.
- Learning progress, categories, exemplars per category, throughput, and where a turn's time
  goes (motion, perception, model: the Turn's stage times, when filled).
"""

from dataclasses import dataclass, field

from curiosity_common.ground_truth import NONE, object_in_view
from curiosity_common.motor import MOTOR_BOUNDS
from curiosity_common.status import STATUS_OK
import numpy as np
from scipy.spatial import cKDTree
from sklearn.metrics import adjusted_mutual_info_score, normalized_mutual_info_score

from .ground_truth import pair_truths

GRID_STEP = (1.0, 5.0)          # deg, mm
ROLLING_WINDOW = 30
PROGRESS_WINDOW = 20            # turns in the progress figure's running mean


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
            rows.append(dict(category_id=leaf['category_id'], turns=0, label=None, purity=None))
            continue
        names, counts = np.unique(seen, return_counts=True)
        best = int(np.argmax(counts))
        rows.append(dict(category_id=leaf['category_id'], turns=len(seen),
                         label=str(names[best]), purity=counts[best] / len(seen)))
        leaf_of += [leaf['category_id']] * len(seen)
        label_of += seen
    out = dict(leaves=rows, purity=None, ami=None, nmi=None,
               object_leaves=sum(1 for r in rows if r['label'] not in (None, NONE)))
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


def _evaluation_summary(evaluation):
    if not isinstance(evaluation, dict):
        return {}
    table = evaluation.get('paper_table') or []
    out = dict(wac_categories=len(evaluation.get('evaluated_categories') or []),
               wac_paper_hits=evaluation.get('paper_exact_hits'), wac_paper_rows=len(table),
               wac_exact_accuracy=evaluation.get('exact_accuracy'),
               wac_same_object_accuracy=evaluation.get('same_object_accuracy'),
               wac_random_baseline=evaluation.get('random_baseline'),
               wac_shuffled_exact_accuracy=evaluation.get('shuffled_exact_accuracy'))
    return out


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
    if run.turns and not run.truths:
        notes.append('The bag holds no /cozmo/ground_truth (not the simulator?): the metrics '
                     'that need what was in view are n/a.')
    return RunAnalysis(
        run=run, ok=ok, failed=failed, labels=labels, labelled=labelled, leaves=leaf_rows,
        bounds=bounds, alignment=alignment, view_map=grid, window=window,
        truth_share=rolling_share(in_view, window),
        perception_share=rolling_share([t.object_present for t in ok], window),
        progress_window=progress_window, progress_mean=progress_mean,
        metrics=_metrics(run, ok, labels, labelled, in_view, leaf_rows, alignment, grid,
                         window),
        notes=notes)


def _metrics(run, ok, labels, labelled, in_view, leaf_rows, alignment, grid, window):
    sizes = [r['point_count'] for r in leaf_rows]
    space_share = None if grid is None else float(np.mean(grid[2] != NONE))
    turn_share = _share(in_view)
    third = len(in_view) // 3
    times = np.array([t.times for t in ok], float).reshape(-1, 3)
    log_times = [t.log_time_s for t in run.turns]
    span = (max(log_times) - min(log_times)) if len(log_times) > 1 else 0.0
    out = dict(
        turns=len(run.turns), ok_turns=len(ok), failed_turns=len(run.turns) - len(ok),
        snapshots=run.tree_count, categories=len(leaf_rows),
        exemplars_min=min(sizes) if sizes else None,
        exemplars_mean=float(np.mean(sizes)) if sizes else None,
        exemplars_max=max(sizes) if sizes else None,
        paired_turns=len(labels),
        object_turn_share=turn_share,
        object_turn_share_first_third=_share(in_view[:third]) if third else None,
        object_turn_share_last_third=_share(in_view[-third:]) if third else None,
        object_space_share=space_share,
        concentration=(turn_share / space_share if turn_share is not None and space_share
                       else None),
        perception_object_share=_share(t.object_present for t in ok),
        perception_agreement=_share(t.object_present == (labels[t.index] != NONE)
                                    for t in labelled),
        leaf_purity=alignment['purity'], leaf_ami=alignment['ami'], leaf_nmi=alignment['nmi'],
        object_leaves=alignment['object_leaves'],
        mean_learning_progress=_share(t.learning_progress for t in ok),
        random_goal_share=_share(t.goal_was_random for t in run.turns),
        turns_per_s=(len(run.turns) - 1) / span if span > 0 else None,
        motion_time_s=float(times[:, 0].mean()) if len(times) else None,
        perception_time_s=float(times[:, 1].mean()) if len(times) else None,
        model_time_s=float(times[:, 2].mean()) if len(times) else None,
        encoder=ok[0].encoder_name if ok else None,
        seed=run.turns[0].seed if run.turns else None,
        split_rule=(run.tree or {}).get('split_rule'),
        rolling_window=window,
    )
    out.update(_evaluation_summary(run.evaluation))
    return out
