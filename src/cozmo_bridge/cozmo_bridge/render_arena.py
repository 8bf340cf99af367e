# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 run cozmo_bridge render_arena LAYOUT.yaml -o OUT.png`: a picture of an arena, for docs.

Left, the arena from above: walls, each object as a coloured segment (its base) with its name,
the robot at the centre with its camera's field of view at heading 0 and the range of its drives
(a disc of the largest distance of the motor space). Right, what the camera sees from the centre
at a few headings, rendered by the simulator without noise, each titled with its object in view
(curiosity_common.ground_truth's rule). The title gives the arena's chance level (sim.chance).
"""

import argparse
import math
import pathlib
import sys

from curiosity_common.ground_truth import object_in_view
from curiosity_common.motor import DISTANCE_BOUNDS_MM

from .sim.camera import Renderer
from .sim.chance import chance_level
from .sim.layout import LayoutError, read_layout
from .sim.pose import Pose

DEFAULT_HEADINGS = (0.0, 45.0, 90.0, 135.0, 180.0, -135.0, -90.0, -45.0)


def _top_view(axes, layout, colours):
    from matplotlib.patches import Circle, Rectangle, Wedge
    half_x, half_y = layout.arena.size_mm[0] / 2, layout.arena.size_mm[1] / 2
    floor = [c / 255 for c in layout.arena.floor_rgb]
    axes.add_patch(Rectangle((-half_x, -half_y), 2 * half_x, 2 * half_y, facecolor=floor,
                             edgecolor='0.25', linewidth=3))
    reach = max(abs(b) for b in DISTANCE_BOUNDS_MM)
    axes.add_patch(Circle((0, 0), reach, fill=False, linestyle='--', edgecolor='0.35',
                          linewidth=1))
    axes.text(0, -reach - 6, f'drive range +-{reach:g} mm', ha='center', va='top', fontsize=7,
              color='0.3')
    fov = layout.camera.horizontal_fov_deg
    axes.add_patch(Wedge((0, 0), min(half_x, half_y) * 0.9, -fov / 2, fov / 2, alpha=0.25,
                         facecolor='tab:blue', edgecolor='tab:blue'))
    axes.add_patch(Circle((0, 0), layout.robot.radius_mm, facecolor='0.85', edgecolor='0.1'))
    axes.annotate('', xy=(layout.robot.radius_mm * 1.6, 0), xytext=(0, 0),
                  arrowprops={'arrowstyle': '->', 'color': '0.1'})
    for obj, colour in zip(layout.objects, colours):
        facing = math.radians(obj.facing_deg)
        across = (-math.sin(facing), math.cos(facing))
        x, y = obj.position_mm
        half = obj.size_mm[0] / 2
        axes.plot([x - across[0] * half, x + across[0] * half],
                  [y - across[1] * half, y + across[1] * half], color=colour, linewidth=5,
                  solid_capstyle='butt')
        # The name on the side of the centre, running away from the nearer end wall.
        out = math.hypot(x, y) or 1.0
        tx, ty = x - 22 * x / out, y - 22 * y / out
        align = 'left' if x < -half_x / 3 else ('right' if x > half_x / 3 else 'center')
        axes.text(tx, ty, obj.name + (' (marker)' if obj.marker else ''), ha=align,
                  va='center', fontsize=8, color=colour, fontweight='bold')
    if not layout.objects:
        axes.text(0, half_y * 0.55, 'no objects', ha='center', fontsize=9, color='0.3')
    axes.set_xlim(-half_x - 15, half_x + 15)
    axes.set_ylim(-half_y - 15, half_y + 15)
    axes.set_aspect('equal')
    axes.set_xlabel('x, mm (heading 0)', fontsize=8)
    axes.set_ylabel('y, mm', fontsize=8)
    axes.tick_params(labelsize=7)


def render_figure(layout, chance, name, headings=DEFAULT_HEADINGS):
    """Return a matplotlib Figure: the top view beside the camera views at headings."""
    import matplotlib
    matplotlib.use('Agg')
    from matplotlib import pyplot

    colours = [pyplot.get_cmap('tab10')(i % 10) for i in range(len(layout.objects))]
    colour_of = {obj.name: c for obj, c in zip(layout.objects, colours)}
    renderer = Renderer(layout, noise=False)
    columns = max(1, math.ceil(len(headings) / 2))
    figure = pyplot.figure(figsize=(4.2 + 2.0 * columns, 4.0), dpi=100)
    grid = figure.add_gridspec(2, columns + 2, width_ratios=[1.05, 1.05] + [1] * columns,
                               wspace=0.08, hspace=0.25, left=0.05, right=0.99, top=0.86,
                               bottom=0.1)
    _top_view(figure.add_subplot(grid[:, :2]), layout, colours)
    for k, heading in enumerate(headings):
        axes = figure.add_subplot(grid[k // columns, 2 + k % columns])
        frame = renderer.render(Pose(heading_deg=float(heading)))
        seen = object_in_view([i.name for i in frame.in_view],
                              [i.image_area_fraction for i in frame.in_view])
        axes.imshow(frame.rgb)
        axes.set_xticks([])
        axes.set_yticks([])
        axes.set_title(f'{heading:+.0f} deg: {seen}', fontsize=8,
                       color=colour_of.get(seen, '0.3'))
    shares = ', '.join(f'{n} {100 * s:.1f} %' for n, s in chance.object_shares.items())
    figure.suptitle(
        f'{name}: an object is in view from {100 * chance.object_in_view_share:.1f} % of the '
        f'motor space' + (f' ({shares})' if shares else '') + '\n'
        f'grid of {chance.commands} commands ({chance.rotation_step_deg:g} deg x '
        f'{chance.distance_step_mm:g} mm) from the centre; views from the centre, no noise',
        fontsize=9)
    return figure


def main(argv=None):
    """Render LAYOUT into OUT (PNG); return the exit code."""
    parser = argparse.ArgumentParser(
        prog='render_arena', description='Draw an arena layout from above beside camera views '
        'at a few headings, with its chance level in the title (for docs).')
    parser.add_argument('layout', help="arena layout YAML (e.g. the bridge's config/*.yaml)")
    parser.add_argument('-o', '--output', required=True, help='PNG file to write')
    parser.add_argument('--headings', type=float, nargs='+', default=list(DEFAULT_HEADINGS),
                        metavar='DEG', help='headings of the camera views, 4-8 of them '
                        '(default: every 45 deg)')
    parser.add_argument('--name', default='', help='title (default: the file name)')
    args = parser.parse_args(argv)
    if not 1 <= len(args.headings) <= 8:
        parser.error(f'--headings: give 1 to 8 headings, not {len(args.headings)}')
    try:
        # Image paths relative to the working directory, as the bridge reads them.
        layout, _ = read_layout(args.layout)
    except LayoutError as error:
        print(f'render_arena: {error}', file=sys.stderr)
        return 1
    chance = chance_level(layout)
    figure = render_figure(layout, chance, args.name or pathlib.Path(args.layout).stem,
                           args.headings)
    output = pathlib.Path(args.output)
    try:
        output.parent.mkdir(parents=True, exist_ok=True)
        figure.savefig(output, format='png')
    except OSError as error:
        print(f'render_arena: cannot write {output}: {error}', file=sys.stderr)
        return 1
    print(f'{output}: {args.layout}, chance {100 * chance.object_in_view_share:.1f} %')
    return 0


if __name__ == '__main__':
    sys.exit(main())
