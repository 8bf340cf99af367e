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
- arena: the arena from above (walls, objects facing their way, the robot at the centre);
- confusion: WAC's confusion matrices, of categories and of objects;
- reliability: WAC's reliability diagram, its expected calibration error in the title;
- categories: the contact sheet, a row of frames per category;
- comparison: the presets side by side.
"""

import math

from curiosity_common.ground_truth import NONE
import cv2
from matplotlib import cm, colors, font_manager
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrow, Patch, Rectangle
import numpy as np
from PIL import Image, ImageDraw, ImageFont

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
    space_share, window = analysis.metrics['object_view_chance'], analysis.window
    source = ('the arena' if analysis.metrics['object_view_chance_source'] == 'arena'
              else 'estimated from the turns')
    if truth:
        ax.plot([t.index for t in truth], analysis.truth_share, c='#c44e52',
                lw=1.8, label='object in view (ground truth)')
    if ok:
        ax.plot([t.index for t in ok], analysis.perception_share,
                c='#55a868', lw=1.2, ls='--', label="object kept by perception")
    if space_share is not None:
        ax.axhline(space_share, c='grey', lw=1.2, ls=':',
                   label=f'chance: {100 * space_share:.0f} % of the motor space sees one '
                   f'({source})')
    ax.set_ylim(0, 1.02)
    ax.set_xlabel('turn')
    ax.set_ylabel(f'share of the last {window} turns')
    ax.set_title('does exploration home in on objects?')
    ax.legend(loc='lower right', fontsize=8)
    return _save(fig, path)


def _placeholder(path, text, size=(6.0, 1.6)):
    fig = Figure(figsize=size)
    fig.text(0.5, 0.5, text, ha='center', va='center', fontsize=11, color='#555555', wrap=True)
    return _save(fig, path)


def arena_plot(analysis, path):
    """Draw the arena from above: walls, objects (short segments facing their way), robot."""
    arena = analysis.arena
    if arena is None:
        return _placeholder(path, 'no arena recorded in this bag (not measured)')
    width, depth = arena['size_mm']
    fig = Figure(figsize=(6.4, 6.4 * depth / width + 0.9), layout='constrained')
    ax = fig.add_subplot()
    ax.add_patch(Rectangle((-width / 2, -depth / 2), width, depth, facecolor='#f6f1ee',
                           edgecolor='#5a4a44', linewidth=2.5, zorder=0))
    palette = object_colours(o['name'] for o in arena['objects'])
    for obj in arena['objects']:
        (x, y), facing = obj['position'], math.radians(obj['facing_deg'])
        half = obj['size_mm'][0] / 2
        dx, dy = -math.sin(facing) * half, math.cos(facing) * half
        ax.plot([x - dx, x + dx], [y - dy, y + dy], lw=5, c=palette[obj['name']],
                solid_capstyle='butt', zorder=2)
        # Its name in front of it (towards where it faces): inside the arena, clear of walls.
        tx, ty = x + 42 * math.cos(facing), y + 42 * math.sin(facing)
        share = analysis.object_chance.get(obj['name'])
        label = obj['name'] + (' (marker)' if obj['marker'] else '') + (
            '' if share is None else f'\n{100 * share:.0f} % of commands')
        ax.text(tx, ty, label, fontsize=7.5, ha='center', va='center', zorder=3,
                bbox=dict(boxstyle='round,pad=0.15', facecolor='white', alpha=0.8, lw=0))
        ax.add_patch(FancyArrow(x, y, 14 * math.cos(facing), 14 * math.sin(facing),
                                width=1.5, head_width=8, head_length=6, color='#5a4a44',
                                zorder=2))
    _, (d0, d1) = analysis.bounds
    reach = max(abs(d0), abs(d1))
    ax.add_patch(Circle((0, 0), reach, fill=False, ls=':', ec='#888888', lw=1, zorder=1,
                        label=f'reachable: |distance| <= {reach:.0f} mm'))
    ax.add_patch(Circle((0, 0), 30, facecolor='#4c72b0', edgecolor='black', zorder=4,
                        label='robot (start pose)'))
    ax.add_patch(FancyArrow(0, 0, 45, 0, width=3, head_width=14, head_length=10,
                            color='black', zorder=5))
    ax.set_xlim(-width / 2 - 20, width / 2 + 20)
    ax.set_ylim(-depth / 2 - 20, depth / 2 + 20)
    ax.set_aspect('equal')
    ax.set_xlabel('x (mm), heading 0 deg to the right')
    ax.set_ylabel('y (mm)')
    chance = analysis.metrics.get('object_view_chance')
    title = arena['file'] or 'arena'
    if chance is not None:
        title += (f': an object in view from {100 * chance:.1f} % of the motor commands '
                  f'({analysis.metrics["object_view_chance_source"]})')
    ax.set_title(title, fontsize=10)
    ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.13), ncols=2, fontsize=7,
              frameon=False)
    return _save(fig, path)


def _matrix_axis(ax, confusion, title, tick_labels, size):
    matrix = np.asarray(confusion['matrix'], float)
    rows = matrix.sum(axis=1, keepdims=True)
    # Colour by the row's share (what became of each actual label); count in the cell.
    share = np.divide(matrix, rows, out=np.zeros_like(matrix), where=rows > 0)
    image = ax.imshow(share, cmap=_colormap('Blues'), vmin=0, vmax=1, aspect='auto')
    n = len(tick_labels)
    for (i, j), count in np.ndenumerate(matrix):
        if count:
            ax.text(j, i, f'{count:.0f}', ha='center', va='center', fontsize=size,
                    color='white' if share[i, j] > 0.6 else 'black')
    ax.set_xticks(range(n))
    ax.set_yticks(range(n))
    ax.set_xticklabels(tick_labels, rotation=90, fontsize=size)
    ax.set_yticklabels(tick_labels, fontsize=size)
    ax.set_xlabel('predicted', fontsize=9)
    ax.set_ylabel('actual', fontsize=9)
    ax.set_title(title, fontsize=9)
    return image


def confusion_plot(analysis, path):
    """Draw WAC's confusion matrices, categories and objects side by side; return path."""
    panels = [c for c in (analysis.confusion, analysis.object_confusion) if c is not None]
    if not panels:
        return _placeholder(path, 'no WAC predictions in this bag: confusion not measured')
    sides = [max(3.0, 0.3 * len(c['labels'])) for c in panels]
    count = len(panels[0]['labels'])
    size = 8 if count <= 12 else (7 if count <= 24 else 5.5)
    # A fixed layout, not constrained layout: it is the slow part of drawing many labels.
    margin_w, margin_h, gap, top = 1.3, 1.4, 1.4, 0.9
    width = margin_w + sum(sides) + gap * len(panels) + 0.6
    height = max(sides) + margin_h + top
    fig = Figure(figsize=(width, height))
    x, image = margin_w, None
    for confusion, side in zip(panels, sides):
        # Tops aligned: a small object matrix beside a large category one.
        bottom = margin_h + max(sides) - side
        ax = fig.add_axes([x / width, bottom / height, side / width, side / height])
        x += side + gap
        if confusion is analysis.confusion:
            ticks = [f'{c} {n}' for c, n in zip(confusion['labels'], confusion['names'])]
            title = 'categories (id, majority object)'
        else:
            ticks = list(confusion['labels'])
            title = 'objects (categories by majority object)'
        if confusion['source'] == 'predictions':
            title += '\ncounted from the held-out predictions'
        image = _matrix_axis(ax, confusion, title, ticks, size)
    bar = fig.add_axes([(x - gap + 0.15) / width, (margin_h + max(sides) - sides[-1]) / height,
                        0.15 / width, sides[-1] / height])
    fig.colorbar(image, cax=bar).set_label("share of the actual row's exemplars", fontsize=8)
    fig.suptitle('WAC confusion over the held-out exemplars: rows actual, columns predicted',
                 fontsize=10, y=1 - 0.2 / height)
    return _save(fig, path)


def reliability_plot(analysis, path):
    """Draw WAC's reliability diagram (accuracy against confidence per bin); return path."""
    bins = analysis.reliability
    if not bins:
        return _placeholder(path, 'the WAC evaluation recorded no reliability bins: '
                                  'calibration not measured')
    metrics = analysis.metrics
    fig = Figure(figsize=(6.0, 5.2), layout='constrained')
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], ls=':', c='grey', lw=1.2, label='perfectly calibrated')
    filled = [b for b in bins if b['count'] and b['accuracy'] is not None]
    lows = [b['low'] for b in filled]
    widths = [b['high'] - b['low'] for b in filled]
    ax.bar(lows, [b['accuracy'] for b in filled], widths, align='edge', color='#4c72b0',
           edgecolor='white', label='accuracy of the bin')
    gaps = [b for b in filled if b['mean_confidence'] is not None]
    if gaps:
        ax.scatter([b['mean_confidence'] for b in gaps], [b['accuracy'] for b in gaps],
                   marker='D', s=18, c='#dd8452', zorder=3,
                   label='(mean confidence, accuracy)')
    for b in bins:
        top = b['accuracy'] if b['accuracy'] is not None and b['count'] else 0.0
        ax.text((b['low'] + b['high']) / 2, min(top, 0.93) + 0.02, f"n={b['count']}",
                ha='center', va='bottom', fontsize=7, rotation=90)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.08)
    ax.set_xlabel('confidence of the prediction')
    ax.set_ylabel('share of right predictions (exact category)')
    ece = metrics.get('wac_expected_calibration_error')
    auroc = metrics.get('wac_auroc_right_vs_wrong')
    ax.set_title('WAC reliability: ECE '
                 + ('not measured' if ece is None else f'{ece:.3f}')
                 + ', AUROC right vs wrong '
                 + ('not measured' if auroc is None else f'{auroc:.2f}'), fontsize=10)
    ax.legend(loc='upper left', fontsize=8)
    return _save(fig, path)


SHEET_FRAME_WIDTH = 120     # px of a frame on the contact sheet (a 320 x 240 frame: 120 x 90)
SHEET_GAP = 4           # px between frames on the contact sheet
SHEET_LABEL_PX = 150    # px of the label column
SHEET_TITLE_PX = 26


def _font(size):
    # matplotlib's own DejaVu Sans: the same type as the other figures, always installed.
    return ImageFont.truetype(font_manager.findfont('DejaVu Sans'), size)


def contact_sheet_plot(analysis, path):
    """
    Draw the contact sheet: per category a row of its frames, labelled; return path.

    Composed with numpy and PIL at the frames' own size (no resampling, no matplotlib layout:
    fast), saved as a 256-colour PNG so that the file stays well under 1 MB.
    """
    rows = analysis.sheet
    frames = analysis.run.frames
    shown = [r for r in rows if r['turns']]
    if not shown:
        return _placeholder(path, 'no frames of the categories in this bag (/curiosity/frame): '
                                  'no contact sheet')
    first = next(frames[i] for r in shown for i in r['turns'])
    width = min(SHEET_FRAME_WIDTH, first.shape[1])
    height = max(1, round(first.shape[0] * width / first.shape[1]))
    per_row = max(len(r['turns']) for r in shown)
    step_x, step_y = width + SHEET_GAP, height + SHEET_GAP
    top, left = SHEET_TITLE_PX, SHEET_LABEL_PX
    sheet = np.full((top + len(rows) * step_y, left + per_row * step_x, 3), 255, np.uint8)
    for k, row in enumerate(rows):
        for j, turn in enumerate(row['turns']):
            image = cv2.resize(frames[turn], (width, height), interpolation=cv2.INTER_AREA)
            y, x = top + k * step_y, left + j * step_x
            sheet[y:y + image.shape[0], x:x + image.shape[1]] = image
    picture = Image.fromarray(sheet)
    draw = ImageDraw.Draw(picture)
    font, bold = _font(12), _font(13)
    draw.text((sheet.shape[1] // 2, top // 2), f'categories: up to {per_row} frames each, '
              'evenly spread over its exemplars in turn order', fill='black', font=bold,
              anchor='mm')
    for k, row in enumerate(rows):
        text = (f"category {row['category_id']}\n{row['object'] or 'n/a'}\n"
                f"{row['exemplars']} exemplars" + ('' if row['turns'] else '\n(no frame)'))
        draw.multiline_text((6, top + k * step_y + height // 2), text, fill='black', font=font,
                            anchor='lm', spacing=3)
    # 256 colours (fast octree): the simulator's frames lose nothing that matters, the file
    # stays a few hundred kB for 16 categories.
    picture.quantize(256, method=Image.Quantize.FASTOCTREE).save(path)
    return path


COMPARED = (('leaf_purity', 'leaf purity'), ('leaf_ami', 'leaf/object AMI'),
            ('object_turn_share', 'turns on objects'),
            ('object_turn_share_last_third', 'turns on objects, last third'),
            ('object_view_chance', 'chance: motor space seeing an object'),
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
