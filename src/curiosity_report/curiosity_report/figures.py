# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The report's figures, as PNG files.

matplotlib's object API on the Agg canvas: no pyplot, no display, no global state. Each run
figure draws one metrics.RunAnalysis and computes nothing of its own, so it shows what the
metrics table counted; the one exception is the polar plot's arena areas (view_areas: from the
bag's layout, which no metric counts).

- grid: the motor space (rotation x distance), the leaves of the last interest tree coloured by
  learning progress and numbered with their category id (numbers placed clear of each other),
  the sampled goals as dots;
- polar: goals by rotation (angle) and distance (radius, the lowest distance at a ring around
  an empty centre), darker = more recent (a colour bar), over the areas where each object is
  in view: the arena's own, else the run's estimate from its turns (view_areas);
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
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrow, Patch, Rectangle
from matplotlib.transforms import Bbox
import numpy as np
from PIL import Image, ImageDraw, ImageFont
from scipy.ndimage import gaussian_filter

from .view_areas import view_areas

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
    return _save(grid_figure(analysis), path)


def grid_figure(analysis):
    """
    Return the grid plot's Figure (on an Agg canvas, laid out, its leaves numbered).

    Each leaf's number sits inside its cell, at the largest size (7, 6, 5 pt) and the first
    corner where it fits clear of the other numbers and the legend; a leaf too thin for any
    gets its number beside it, on a leader line, where that is clear. A leaf left without one
    (no room at all) is named under the plot.
    """
    fig = Figure(figsize=(9.0, 5.2), dpi=DPI, layout='constrained')
    FigureCanvasAgg(fig)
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
    ok = analysis.ok
    seen = [t for t in ok if labels.get(t.index) not in (None, NONE)]
    blank = [t for t in ok if labels.get(t.index) in (None, NONE)]
    for group, style in ((blank, {'c': 'white', 'edgecolors': 'black', 'label': 'goal: nothing in '
                                  'view'}),
                         (seen, {'c': '#e4572e', 'edgecolors': 'black', 'label': 'goal: object in '
                                 'view'})):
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
    legend = ax.legend(loc='upper left', fontsize=7, framealpha=0.85) if ok or failed else None
    # Numbers are placed by their drawn size: the layout must be final first. A note under the
    # axes (unnumbered leaves) is a figure text, which the fixed layout leaves where it is.
    fig.draw_without_rendering()
    fig.set_layout_engine('none')
    unnumbered = _number_leaves(fig, ax, rows, [legend] if legend else [])
    if unnumbered:
        fig.text(0.01, 0.005, 'no room to number categories '
                 + ', '.join(str(c) for c in unnumbered), fontsize=7, color='#555555',
                 va='bottom')
    return fig


LEAF_LABEL_GID = 'leaf-number'
LEAF_LABEL_SIZES = (7.0, 6.0, 5.0)      # pt, tried in turn inside the cell
LEADER_SIZE = 5.5                       # pt of a number beside its cell
LEADER_REACH_PX = (24, 36, 50, 66)      # how far from its cell a number may go
INSET_PX = 1.5                          # gap between a number's box and its cell's edge
LABEL_PAD = 0.12                        # the number's rounded box: pad, in font sizes


class _Boxes:
    """The label boxes placed so far, and what a label of each size measures (px)."""

    def __init__(self, ax, renderer, obstacles):
        self.ax, self.renderer = ax, renderer
        self.taken = [o.get_window_extent(renderer) for o in obstacles]
        self._sizes = {}

    def size(self, text, fontsize):
        """Return (width, height) of a number's box, padding included (measured once)."""
        key = (text, fontsize)
        if key not in self._sizes:
            probe = self.ax.text(0, 0, text, fontsize=fontsize)
            extent = probe.get_window_extent(self.renderer)
            probe.remove()
            pad = 2 * LABEL_PAD * fontsize * self.ax.figure.dpi / 72.0
            self._sizes[key] = (extent.width + pad, extent.height + pad)
        return self._sizes[key]

    def clear(self, box, within):
        """Whether box (x0, y0, x1, y1) lies in within and off every box placed (1 px apart)."""
        x0, y0, x1, y1 = box
        if x0 < within[0] or y0 < within[1] or x1 > within[2] or y1 > within[3]:
            return False
        return not any(x0 < t.x1 + 1 and t.x0 < x1 + 1 and y0 < t.y1 + 1 and t.y0 < y1 + 1
                       for t in self.taken)

    def line_clear(self, start, end, samples=24):
        """Whether the segment start-end crosses no box placed so far."""
        t = np.linspace(0.0, 1.0, samples)
        xs, ys = start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1])
        return not any(np.any((xs > b.x0) & (xs < b.x1) & (ys > b.y0) & (ys < b.y1))
                       for b in self.taken)

    def place(self, box, text, fontsize):
        """Draw the number centred in box (pixels; kept in data coordinates) and take box."""
        self.taken.append(Bbox([box[:2], box[2:]]))
        x, y = self.ax.transData.inverted().transform(((box[0] + box[2]) / 2,
                                                       (box[1] + box[3]) / 2))
        return self.ax.text(x, y, text, ha='center', va='center', fontsize=fontsize,
                            color='white', zorder=4, gid=LEAF_LABEL_GID, clip_on=False,
                            bbox={'boxstyle': f'round,pad={LABEL_PAD}', 'facecolor': 'black',
                                  'alpha': 0.55, 'linewidth': 0})


def _number_leaves(fig, ax, leaves, obstacles):
    """Give each leaf its number where it fits clear of the others; return those left out."""
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    frame = (frame.x0, frame.y0, frame.x1, frame.y1)
    boxes = _Boxes(ax, renderer, obstacles)
    cells = {}
    for leaf in leaves:
        (x0, y0), (x1, y1) = ax.transData.transform([leaf['lower_bounds'],
                                                     leaf['upper_bounds']])
        cells[leaf['category_id']] = (max(x0, frame[0]), max(y0, frame[1]),
                                      min(x1, frame[2]), min(y1, frame[3]))
    # Large cells first: they have room at any size; thin ones then take what is left.
    order = sorted(cells, key=lambda c: (-(cells[c][2] - cells[c][0])
                                         * (cells[c][3] - cells[c][1]), c))
    left = [c for c in order if not _number_inside(boxes, c, cells[c])]
    return sorted(c for c in left if not _number_beside(boxes, c, cells[c], frame))


def _number_inside(boxes, category, cell):
    x0, y0, x1, y1 = cell
    text = str(category)
    for size in LEAF_LABEL_SIZES:
        w, h = boxes.size(text, size)
        # Bottom right first (where the numbers always were), then the other corners.
        right, top = x1 - INSET_PX - w, y1 - INSET_PX - h
        for left, bottom in ((right, y0 + INSET_PX), (right, top), (x0 + INSET_PX, y0 + INSET_PX),
                             (x0 + INSET_PX, top)):
            box = (left, bottom, left + w, bottom + h)
            if boxes.clear(box, cell):
                boxes.place(box, text, size)
                return True
    return False


def _number_beside(boxes, category, cell, frame):
    x0, y0, x1, y1 = cell
    text = str(category)
    w, h = boxes.size(text, LEADER_SIZE)
    # The leader starts at the cell's right end, halfway up (its visible part).
    anchor = (max(x0, x1 - 6.0), (y0 + y1) / 2)
    for reach in LEADER_REACH_PX:
        for dx, dy in ((-reach, reach), (-reach, -reach), (0, reach), (0, -reach),
                       (reach, reach), (reach, -reach), (-2 * reach, 0), (2 * reach, 0)):
            cx, cy = anchor[0] + dx, anchor[1] + dy
            box = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
            if boxes.clear(box, frame) and boxes.line_clear(anchor, (cx, cy)):
                boxes.place(box, text, LEADER_SIZE)
                ends = boxes.ax.transData.inverted().transform([anchor, (cx, cy)])
                boxes.ax.add_line(Line2D(ends[:, 0], ends[:, 1], color='white', lw=0.8,
                                         zorder=3, solid_capstyle='round'))
                return True
    return False


def _light(colour, amount=0.5):
    # Opaque pastel instead of alpha: overlapping translucent cells would show seams.
    rgb = np.array(colors.to_rgb(colour))
    return tuple(rgb + (1.0 - rgb) * amount)


def _colormap(name):
    import matplotlib
    return matplotlib.colormaps[name]


POLAR_HOLE = 0.2                # the centre's empty disc, as a share of the distance range
RECENCY_RANGE = (0.3, 1.0)      # the part of Greys the turns span: the oldest stay visible
# Where the rings' labels may go: every 5 deg, clear of the spokes (multiples of 45 deg).
RING_LABEL_ANGLES = tuple(a for a in range(-175, 180, 5) if min(a % 45, -a % 45) >= 10)
RING_LABEL_CLEARANCE = 0.08     # of the radius: how near a goal crowds a ring's label
AREA_SMOOTHING = 1.0            # grid steps (Gaussian sigma): an area's edge, not its steps


def _quiet_angle(goals, rings, origin):
    """
    Return the allowed ray where the rings' labels have the fewest goals near them.

    goals: (rotation deg, distance mm); rings: the labelled distances; origin: the distance at
    the centre. Nearness is measured on the drawing (radius = distance - origin); the first
    ray wins a tie.
    """
    scale = (max(rings) - origin) * RING_LABEL_CLEARANCE
    goals = np.asarray(goals, float).reshape(-1, 2)
    radius = goals[:, 1] - origin
    points = np.column_stack([radius * np.cos(np.radians(goals[:, 0])),
                              radius * np.sin(np.radians(goals[:, 0]))])

    def crowd(angle):
        at = np.radians(angle)
        labels = np.array([[(r - origin) * np.cos(at), (r - origin) * np.sin(at)]
                           for r in rings])
        near = np.linalg.norm(points[:, None, :] - labels[None, :, :], axis=2) < scale
        return int(np.sum(near.any(axis=1)))
    return min(RING_LABEL_ANGLES, key=crowd)


def _area_field(mask, periodic):
    """Return a smoothed 0/1 mask: its 0.5 contour follows the edge without the grid's steps."""
    field = np.asarray(mask, float)
    if periodic:
        # The last column is the first heading again: smooth around the turn, then repeat it.
        core = gaussian_filter(field[:, :-1], AREA_SMOOTHING, mode=('nearest', 'wrap'))
        return np.column_stack([core, core[:, :1]])
    return gaussian_filter(field, AREA_SMOOTHING, mode='nearest')


def polar_plot(analysis, path, areas=None):
    """Draw the polar plot of a run's analysis into path; return path."""
    return _save(polar_figure(analysis, areas), path)


def polar_figure(analysis, areas=None):
    """
    Return the polar plot's Figure: goals by rotation (angle) and distance (radius).

    areas: a view_areas.ViewAreas; by default the arena's own when the bag and an installed
    view provider allow it, else the run's estimate from its turns (said in the legend).
    The radius runs from the inner ring (the lowest distance, around an empty centre) to the
    rim, so negative distances do not fold through the centre; the rings' labels sit where
    there are fewest goals. A colour bar keys the turns' order.
    """
    if areas is None:
        areas = view_areas(getattr(analysis.run, 'arena', None), analysis.bounds,
                           analysis.view_map)
    fig = Figure(figsize=(6.4, 7.2), dpi=DPI, layout='constrained')
    ax = fig.add_subplot(projection='polar')
    ax.set_theta_zero_location('N')
    (r0, r1), (d0, d1) = analysis.bounds
    arena_names = [o['name'] for o in (analysis.arena or {}).get('objects', [])]
    names = areas.names() if areas is not None else []
    palette = object_colours([*arena_names, *names, *analysis.labels.values()])
    handles = []
    if areas is not None and len(areas.rotations) > 1 and len(areas.distances) > 1:
        theta, radius = np.meshgrid(np.radians(areas.rotations), areas.distances)
        for name in names:
            inside = _area_field(areas.labels == name, areas.periodic)
            ax.contourf(theta, radius, inside, levels=[0.5, 1.5], colors=[_light(
                palette[name])], antialiased=True, zorder=0)
            handles.append(Patch(facecolor=_light(palette[name]), label=f'{name} in view'))
        if areas.refused.any():
            ax.contourf(theta, radius, _area_field(areas.refused, areas.periodic),
                        levels=[0.5, 1.5],
                        colors=['none'], hatches=['////'], zorder=0)
            handles.append(Patch(facecolor='white', edgecolor='#777777', hatch='////',
                                 label='drive refused: nothing seen'))
    turns = analysis.ok
    recency = colors.LinearSegmentedColormap.from_list(
        'recency', _colormap('Greys')(np.linspace(*RECENCY_RANGE, 256)))
    first, last = ((min(t.index for t in turns), max(t.index for t in turns)) if turns
                   else (0, 1))
    norm = colors.Normalize(first, max(last, first + 1))
    if turns:
        ax.scatter(np.radians([t.goal[0] for t in turns]), [t.goal[1] for t in turns],
                   c=[t.index for t in turns], cmap=recency, norm=norm, s=14, linewidths=0,
                   zorder=2)
    ax.set_thetagrids(range(0, 360, 45),
                      ['0°', '45°', '90°', '135°', '±180°', '-135°', '-90°', '-45°'])
    origin = d0 - POLAR_HOLE * (d1 - d0)
    ax.set_rorigin(origin)
    ax.set_rlim(d0, d1)
    ticks = np.linspace(d0, d1, 5)
    ax.set_rticks(ticks)
    ax.set_yticklabels([f'{t:.0f} mm' for t in ticks], fontsize=7,
                       bbox={'boxstyle': 'round,pad=0.1', 'facecolor': 'white', 'alpha': 0.8,
                             'linewidth': 0})
    ax.set_rlabel_position(_quiet_angle([t.goal for t in turns], ticks, origin))
    ax.set_title('goals by rotation (angle) and linear distance (radius:\n'
                 f'{d0:.0f} mm at the inner ring, {d1:.0f} mm at the rim)', fontsize=10)
    bar = fig.colorbar(cm.ScalarMappable(norm=norm, cmap=recency), ax=ax,
                       orientation='horizontal', fraction=0.035, pad=0.06, aspect=40)
    bar.set_label('turn of the goal (darker = more recent)', fontsize=8)
    bar.ax.tick_params(labelsize=7)
    if handles:
        title = 'areas from the arena'
        if areas.source != 'arena':
            # And why not the arena's own: an old bag, a real robot, no simulator installed.
            title = "areas estimated from the run's turns (nearest turn)" + ''.join(
                f'\n{note}' for note in areas.notes)
        fig.legend(handles=handles, loc='outside lower center', ncols=min(3, len(handles)),
                   fontsize=8, title=title, title_fontsize=7.5, frameon=False)
    return fig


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
                c='#55a868', lw=1.2, ls='--', label='object kept by perception')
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
                bbox={'boxstyle': 'round,pad=0.15', 'facecolor': 'white', 'alpha': 0.8, 'lw': 0})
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
    floor = metrics.get('wac_ece_if_calibrated')
    auroc = metrics.get('wac_auroc_right_vs_wrong')
    ax.set_title('WAC reliability: ECE '
                 + ('not measured' if ece is None else f'{ece:.3f}')
                 + ('' if ece is None or floor is None else f' (calibrated: {floor:.3f})')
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
