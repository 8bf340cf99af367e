# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The report's figures, as PNG files.

matplotlib's object API on the Agg canvas: no pyplot, no display, no global state. Each run
figure draws one metrics.RunAnalysis and computes nothing of its own, so it shows what the
metrics table counted.

- grid: the motor space (rotation x distance), the leaves of the last interest tree coloured by
  learning progress and numbered with their category id, the sampled goals as dots;
- polar: goals by rotation (angle) and distance (radius), darker = more recent, the areas where
  an object is in view shaded from the ground truth;
- progress: the learning progress of each turn's leaf, and the number of categories, over turns;
- object share: the share of recent turns that saw an object, against chance;
- comparison: the presets side by side.
"""

from curiosity_common.ground_truth import NONE
from matplotlib import cm, colors
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle
import numpy as np

OBJECT_COLOURS = ('#f4a259', '#8cb3d9', '#9bc59d', '#d291bc', '#e3d26f', '#a0a0a0')
DPI = 110


def _save(fig, path):
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=DPI)
    return path


def object_colours(labels):
    """Return {object name: colour} for the objects among labels, in name order."""
    names = sorted({n for n in labels if n not in (None, NONE)})
    return {n: OBJECT_COLOURS[i % len(OBJECT_COLOURS)] for i, n in enumerate(names)}


def grid_plot(analysis, path):
    """Draw the grid plot of a run's analysis into path; return path."""
    fig = Figure(figsize=(9.0, 5.2), layout='constrained')
    ax = fig.add_subplot()
    (r0, r1), (d0, d1) = analysis.bounds
    rows = analysis.leaves
    labels = analysis.labels
    progress = [r['learning_progress'] for r in rows] or [0.0]
    norm = colors.Normalize(0.0, max(max(progress), 1e-6))
    cmap = _colormap('viridis')
    for leaf in rows:
        (x0, y0), (x1, y1) = leaf['lower_bounds'], leaf['upper_bounds']
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=cmap(norm(
            leaf['learning_progress'])), edgecolor='white', linewidth=1.4, zorder=1))
        size = 7 if (x1 - x0) > 25 and (y1 - y0) > 12 else (5.5 if (x1 - x0) > 6 else 4)
        ax.text(x1 - 1.5, y0 + 1.5, str(leaf['category_id']), ha='right', va='bottom',
                fontsize=size, color='white', zorder=3,
                bbox=dict(boxstyle='round,pad=0.12', facecolor='black', alpha=0.45,
                          linewidth=0))
    ok = analysis.ok
    seen = [t for t in ok if labels.get(t.index) not in (None, NONE)]
    blank = [t for t in ok if labels.get(t.index) in (None, NONE)]
    for group, style in ((blank, dict(c='white', edgecolors='black', label='goal: nothing in '
                                      'view')),
                         (seen, dict(c='#e4572e', edgecolors='black', label='goal: object in '
                                     'view'))):
        if group:
            ax.scatter([t.goal[0] for t in group], [t.goal[1] for t in group], s=13,
                       linewidths=0.5, zorder=2, **style)
    failed = analysis.failed
    if failed:
        ax.scatter([t.goal[0] for t in failed], [t.goal[1] for t in failed], marker='x', s=18,
                   c='red', zorder=2, label='failed turn')
    ax.set_xlim(r0, r1)
    ax.set_ylim(d0, d1)
    ax.set_xlabel('rotation (deg)')
    ax.set_ylabel('linear distance (mm)')
    ax.set_xticks(np.linspace(r0, r1, 9))
    ax.set_title(f'{analysis.run.name}: {len(rows)} categories (leaves), '
                 f'{len(analysis.run.turns)} turns')
    bar = fig.colorbar(cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, pad=0.01)
    bar.set_label('learning progress of the leaf')
    if ok or failed:
        ax.legend(loc='upper left', fontsize=7, framealpha=0.85)
    return _save(fig, path)


def _light(colour, amount=0.5):
    # Opaque pastel instead of alpha: overlapping translucent cells would show seams.
    rgb = np.array(colors.to_rgb(colour))
    return tuple(rgb + (1.0 - rgb) * amount)


def _colormap(name):
    import matplotlib
    return matplotlib.colormaps[name]


def polar_plot(analysis, path):
    """Draw the polar plot of a run's analysis into path; return path."""
    fig = Figure(figsize=(6.4, 6.4), layout='constrained')
    ax = fig.add_subplot(projection='polar')
    ax.set_theta_zero_location('N')
    _, (d0, d1) = analysis.bounds
    grid = analysis.view_map
    palette = object_colours(analysis.labels.values())
    handles = []
    if grid is not None:
        rot, dist, names = grid
        codes = np.full(names.shape, np.nan)
        for i, name in enumerate(palette):
            codes[names == name] = i
        if palette:
            half = 0.5 * (rot[1] - rot[0]) if len(rot) > 1 else 0.5
            theta_edges = np.radians(np.append(rot - half, rot[-1] + half))
            r_edges = np.append(dist - 2.5, dist[-1] + 2.5) - d0
            ax.pcolormesh(theta_edges, r_edges, np.ma.masked_invalid(codes),
                          cmap=colors.ListedColormap([_light(c) for c in palette.values()]),
                          vmin=-0.5, vmax=len(palette) - 0.5, shading='flat', zorder=0,
                          edgecolors='none', antialiased=False, rasterized=True)
            handles = [Patch(facecolor=_light(c), label=f'{n} in view')
                       for n, c in palette.items()]
    turns = analysis.ok
    if turns:
        order = np.array([t.index for t in turns], float)
        # The oldest turns stay visible: the grey scale starts a quarter below them.
        lightest = order.min() - 0.25 * (np.ptp(order) + 1)
        ax.scatter(np.radians([t.goal[0] for t in turns]), [t.goal[1] - d0 for t in turns],
                   c=order, cmap=_colormap('Greys'), vmin=lightest, vmax=order.max(), s=14,
                   linewidths=0, zorder=2)
    ax.set_thetagrids(range(0, 360, 45),
                      ['0°', '45°', '90°', '135°', '±180°', '-135°', '-90°', '-45°'])
    ax.set_rlim(0, d1 - d0)
    ticks = np.linspace(0, d1 - d0, 5)
    ax.set_rticks(ticks)
    ax.set_yticklabels([f'{t + d0:.0f} mm' for t in ticks], fontsize=7)
    ax.set_rlabel_position(100)
    ax.set_title('goals by rotation and distance (darker = more recent)', fontsize=10)
    if handles:
        ax.legend(handles=handles, loc='lower left', bbox_to_anchor=(-0.08, -0.08), fontsize=8)
    return _save(fig, path)


def progress_plot(analysis, path):
    """Draw learning progress and the number of categories over turns; return path."""
    fig = Figure(figsize=(8.0, 4.0), layout='constrained')
    ax = fig.add_subplot()
    ok, turns = analysis.ok, analysis.run.turns
    if ok:
        x = [t.index for t in ok]
        y = np.array([t.learning_progress for t in ok])
        ax.scatter(x, y, s=6, c='#4c72b0', alpha=0.45, linewidths=0,
                   label="progress of the turn's leaf")
        window = analysis.progress_window
        ax.plot(x[window - 1:], analysis.progress_mean, c='#1f3b73', lw=1.8,
                label=f'mean of {window} turns')
        twin = ax.twinx()
        twin.step([t.index for t in turns], [t.region_count for t in turns],
                  where='post', c='#dd8452', lw=1.5, label='categories')
        twin.set_ylabel('categories (leaves)', color='#dd8452')
        twin.set_ylim(0, max(t.region_count for t in turns) + 1)
        lines = ax.get_legend_handles_labels()
        extra = twin.get_legend_handles_labels()
        fig.legend(lines[0] + extra[0], lines[1] + extra[1], loc='outside lower center',
                   ncols=3, fontsize=8)
    ax.set_xlabel('turn')
    ax.set_ylabel('learning progress')
    ax.set_title('learning progress over turns')
    return _save(fig, path)


def object_share_plot(analysis, path):
    """Draw the share of the last `window` turns that saw an object; return path."""
    fig = Figure(figsize=(8.0, 3.8), layout='constrained')
    ax = fig.add_subplot()
    ok, truth = analysis.ok, analysis.labelled
    space_share, window = analysis.metrics['object_space_share'], analysis.window
    if truth:
        ax.plot([t.index for t in truth], analysis.truth_share, c='#c44e52',
                lw=1.8, label='object in view (ground truth)')
    if ok:
        ax.plot([t.index for t in ok], analysis.perception_share,
                c='#55a868', lw=1.2, ls='--', label="object kept by perception")
    if space_share is not None:
        ax.axhline(space_share, c='grey', lw=1.2, ls=':',
                   label=f'chance: {100 * space_share:.0f} % of the motor space sees one')
    ax.set_ylim(0, 1.02)
    ax.set_xlabel('turn')
    ax.set_ylabel(f'share of the last {window} turns')
    ax.set_title('does exploration home in on objects?')
    ax.legend(loc='lower right', fontsize=8)
    return _save(fig, path)


COMPARED = (('leaf_purity', 'leaf purity'), ('leaf_ami', 'leaf/object AMI'),
            ('object_turn_share', 'turns on objects'),
            ('object_turn_share_last_third', 'turns on objects, last third'),
            ('object_space_share', 'motor space seeing an object'),
            ('wac_exact_accuracy', 'WAC exact accuracy'))


def comparison_plot(rows, path):
    """Draw grouped bars of the compared metrics, one group per run; return path."""
    fig = Figure(figsize=(10.0, 4.6), layout='constrained')
    ax = fig.add_subplot()
    width = 0.8 / len(COMPARED)
    palette = _colormap('tab10')
    x = np.arange(len(rows))
    for k, (key, name) in enumerate(COMPARED):
        values = [row['metrics'].get(key) for row in rows]
        heights = [np.nan if v is None else v for v in values]
        bars = ax.bar(x + (k - (len(COMPARED) - 1) / 2) * width, heights, width * 0.95,
                      color=palette(k), label=name)
        for bar, value in zip(bars, values):
            if value is not None:
                ax.text(bar.get_x() + bar.get_width() / 2, bar.get_height() + 0.01,
                        f'{value:.2f}', ha='center', va='bottom', fontsize=6.5, rotation=90)
    ax.set_xticks(x)
    ax.set_xticklabels([row['label'] for row in rows])
    ax.set_ylim(0, 1.15)
    ax.set_ylabel('share / score')
    ax.set_title('the presets side by side')
    ax.legend(fontsize=7.5, ncols=3, loc='upper center', bbox_to_anchor=(0.5, -0.08))
    return _save(fig, path)
