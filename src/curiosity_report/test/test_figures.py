# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The polar plot's object areas (from the arena, else from the turns) and the two plots' keys."""

import itertools
import math
import sys
import types

from cozmo_bridge.sim.arena import SimArena
from cozmo_bridge.sim.camera import Renderer
from cozmo_bridge.sim.chance import chance_level
from cozmo_bridge.sim.layout import parse_layout, read_layout
from cozmo_bridge.sim.pose import Pose
from curiosity_bag.synthetic import curiosity_typestore, write_bag
from curiosity_common.ground_truth import NONE
from curiosity_common.motor import MOTOR_BOUNDS
from curiosity_report import figures, view_areas
from curiosity_report.bag import read_run
from curiosity_report.metrics import analyse
import numpy as np
import pytest
from test_report_run import _messages, _run_info

# A 160 mm square arena: from the centre, drives of 60 mm along y leave it (refused), and the
# object 70 mm to the left is in view from some headings.
SMALL = """\
arena:
  size_mm: [160, 160]
objects:
  - name: blocks
    look: blocks
    position_mm: [0, 70]
    size_mm: [40, 40]
"""
# The leaves of experiment 2, seed 0, 300 turns (rounded): three strips 2-4 mm high and 140 deg
# long end at the same right edge, where their numbers used to overlap.
SEED0_LEAVES = [
    (8, (-150.5, -9.9), (15.7, 34.4)), (9, (-180, 34.4), (-146.2, 80)),
    (13, (-146.2, 34.4), (15.7, 39.0)), (15, (-146.2, 39.0), (-122.4, 80)),
    (17, (-122.4, 39.0), (15.7, 41.0)), (18, (-122.4, 41.0), (15.7, 80)),
    (20, (-59.7, -80), (15.7, -9.9)), (21, (15.7, -14.3), (83.8, 80)),
    (22, (83.8, -14.3), (180, 80)), (23, (-180, -80), (-150.5, 0.2)),
    (24, (-180, 0.2), (-150.5, 34.4)), (25, (15.7, -80), (83.3, -14.3)),
    (26, (83.3, -80), (180, -14.3)), (27, (-150.5, -80), (-59.7, -62.1)),
    (28, (-150.5, -62.1), (-59.7, -9.9))]


def _sim_provider(layout_yaml, source):
    # What the simulator shows after a command applied exactly from the start pose: the steps
    # of sim.chance.chance_level, through the simulator's own classes.
    layout = parse_layout(layout_yaml, source)
    renderer, arena = Renderer(layout, noise=False), SimArena(layout)

    def view(rotation, distance):
        arena.pose = Pose().turned(rotation)
        if arena.check_drive(distance) is not None:
            return None
        seen = renderer.in_view(arena.pose.driven(distance))
        return [s.name for s in seen], [s.image_area_fraction for s in seen]
    return view


def _simulators_label(layout, renderer, rotation, distance):
    # The oracle: the simulator's chance level over a grid of this one command.
    chance = chance_level(layout, 1.0, 1.0, (rotation, rotation), (distance, distance),
                          renderer=renderer)
    if chance.refused:
        return None
    return next((n for n, share in chance.object_shares.items() if share == 1.0), NONE)


@pytest.fixture(scope='module')
def paper():
    layout, text = read_layout()
    areas = view_areas.arena_areas(text, layout.source, MOTOR_BOUNDS, _sim_provider, 'sim')
    return layout, text, areas


def test_the_areas_of_a_layout_are_the_simulators_own_view(paper):
    layout, _, areas = paper
    assert areas.source == 'arena' and areas.names() == ['elephant', 'toy_cat']
    assert (areas.rotations[0], areas.rotations[-1]) == (-180, 180) and areas.periodic
    assert (areas.distances[0], areas.distances[-1]) == (-80, 80)
    assert np.diff(areas.rotations).max() <= 1.0 and np.diff(areas.distances).max() <= 2.5
    # A tenth of the fine grid's views, or thereabouts: only where a boundary runs.
    assert areas.views < 0.2 * areas.labels.size
    renderer = Renderer(layout, noise=False)
    rng = np.random.default_rng(0)
    labels = areas.labels
    edge = np.zeros(labels.shape, bool)      # grid points beside another label: the hard ones
    edge[:, :-1] |= labels[:, :-1] != labels[:, 1:]
    edge[:-1, :] |= labels[:-1, :] != labels[1:, :]
    points = [tuple(p) for p in np.argwhere(edge)[rng.choice(int(edge.sum()), 60, False)]]
    points += [tuple(p) for p in np.argwhere(~edge)[rng.choice(int((~edge).sum()), 60, False)]]
    for i, j in points:
        rotation, distance = float(areas.rotations[j]), float(areas.distances[i])
        want = _simulators_label(layout, renderer, rotation, distance)
        assert labels[i, j] == want, (rotation, distance)
    # Between the grid points too: the nearest grid point's label, but at a boundary.
    agree = []
    for rotation, distance in rng.uniform((-180, -80), (180, 80), (150, 2)):
        i = np.abs(areas.distances - distance).argmin()
        j = np.abs(areas.rotations - rotation).argmin()
        agree.append(labels[i, j] == _simulators_label(layout, renderer, rotation, distance))
    assert np.mean(agree) >= 0.97


def test_a_refused_drive_is_its_own_area():
    areas = view_areas.arena_areas(SMALL, 'small.yaml', MOTOR_BOUNDS, _sim_provider,
                                   step=(15, 20), refine=2)
    layout = parse_layout(SMALL, 'small.yaml')
    renderer = Renderer(layout, noise=False)
    assert areas.refused.any() and not areas.refused.all()
    assert set(np.unique(areas.labels[areas.refused])) == {NONE}
    for i, j in itertools.product(range(len(areas.distances)), range(len(areas.rotations))):
        want = _simulators_label(layout, renderer, float(areas.rotations[j]),
                                 float(areas.distances[i]))
        assert areas.refused[i, j] == (want is None)
        assert want is None or areas.labels[i, j] == want


def test_the_refinement_finds_a_boundary_the_coarse_grid_straddles():
    def disc(rotation, distance):       # an object in view inside a disc of the motor space
        inside = math.hypot(rotation / 90.0, distance / 40.0) < 1.0
        return (['disc'], [0.1]) if inside else ([], [])

    rotations, distances, labels, views = view_areas.label_grid(
        disc, view_areas.grid_axis((-180, 180), 20), view_areas.grid_axis((-80, 80), 20), 4)
    full = np.array([[view_areas._label(disc, r, d) for r in rotations] for d in distances])
    assert (labels == full).all() and views < full.size / 2
    assert list(view_areas.grid_axis((0, 10), 4)) == pytest.approx([0, 10 / 3, 20 / 3, 10])
    with pytest.raises(ValueError, match='step'):
        view_areas.grid_axis((0, 10), 0)


def _arena(text, share=0.4):
    return {'source': 'paper_arena.yaml', 'layout_yaml': text, 'object_in_view_share': share}


def test_without_a_simulated_arena_or_a_provider_the_turns_estimate_the_areas(paper):
    _, text, _ = paper
    rot, dist = np.array([-179.5, 179.5]), np.array([-77.5, 77.5])
    turns = (rot, dist, np.array([['cat', NONE], [NONE, 'cat']], object))

    def broken(layout_yaml, source):
        raise ValueError('no such look')
    cases = [(None, None, 'no arena recorded'),
             (_arena(text, math.nan), [('sim', _sim_provider)], 'not simulated'),
             (_arena(''), [('sim', _sim_provider)], 'no layout text'),
             (_arena(text), [], 'no view provider is installed'),
             (_arena(text), [('broken', broken)], "view provider 'broken' failed on the layout "
                                                  '(ValueError: no such look)')]
    for arena, providers, why in cases:
        areas = view_areas.view_areas(arena, MOTOR_BOUNDS, turns, providers)
        assert areas.source == 'turns' and any(why in n for n in areas.notes), areas.notes
        # The estimate reaches the edges of the motor space, with the cells' labels.
        assert list(areas.rotations) == [-180, -179.5, 179.5, 180]
        assert list(areas.distances) == [-80, -77.5, 77.5, 80]
        assert areas.labels[0, 0] == 'cat' and areas.labels[-1, -1] == 'cat'
    assert view_areas.view_areas(None, MOTOR_BOUNDS, None) is None


def test_a_provider_is_found_by_its_entry_point(tmp_path, monkeypatch):
    (tmp_path / 'fake_views.py').write_text(
        'def provider(layout_yaml, source):\n'
        "    return lambda rotation, distance: (['thing'], [0.5 if rotation > 0 else 0.0])\n")
    info = tmp_path / 'fake_views-1.0.dist-info'
    info.mkdir()
    (info / 'METADATA').write_text('Metadata-Version: 2.1\nName: fake_views\nVersion: 1.0\n')
    (info / 'entry_points.txt').write_text(
        f'[{view_areas.VIEW_GROUP}]\n0-fake = fake_views:provider\n')
    monkeypatch.syspath_prepend(str(tmp_path))
    assert '0-fake' in [name for name, _ in view_areas.registered_providers()]
    areas = view_areas.view_areas(_arena('objects: []\n'), MOTOR_BOUNDS, None)
    assert areas.source == 'arena' and areas.provider == '0-fake' and not areas.notes
    assert (areas.labels[:, areas.rotations > 0] == 'thing').all()
    assert (areas.labels[:, areas.rotations <= 0] == NONE).all()
    sys.modules.pop('fake_views', None)


def _analysis(leaves=SEED0_LEAVES, turns=60, arena=None, view_map=None):
    goals = [(-170 + (37 * i) % 340, -75 + (23 * i) % 150) for i in range(turns)]
    ok = [types.SimpleNamespace(index=i, goal=g) for i, g in enumerate(goals)]
    rows = [{'category_id': c, 'lower_bounds': list(lo), 'upper_bounds': list(hi),
             'learning_progress': 0.01 * (c % 5)} for c, lo, hi in leaves]
    run = types.SimpleNamespace(name='thin-leaves', turns=ok, arena=arena)
    return types.SimpleNamespace(
        run=run, bounds=MOTOR_BOUNDS, leaves=rows, ok=ok, failed=[], view_map=view_map,
        labels={t.index: ('toy_cat' if t.goal[0] > 0 else NONE) for t in ok}, arena=None)


def _label_boxes(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0]
    texts = [t for t in ax.texts if t.get_gid() == figures.LEAF_LABEL_GID]
    return texts, [t.get_bbox_patch().get_window_extent(renderer) for t in texts], renderer


def _overlap(a, b):
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def _thin_leaves():
    # The right half cut into 14 strips 0.6-3 mm high, and 6 slivers 1 deg wide beside them.
    leaves, low, category = [(1, (-180, -80), (0, 80))], -80.0, 2
    for height in [0.6, 1, 3, 2, 0.8, 1.5, 3, 0.6, 2.5, 1, 0.7, 3, 1.2, 2]:
        leaves.append((category, (0, low), (170, low + height)))
        low, category = low + height, category + 1
    leaves.append((category, (0, low), (170, 80)))
    for k in range(6):
        leaves.append((category + 1 + k, (170 + k, -80), (171 + k, 80)))
    leaves.append((category + 7, (176, -80), (180, 80)))
    return leaves


@pytest.mark.parametrize('leaves', [SEED0_LEAVES, _thin_leaves()], ids=['seed0', 'thin'])
def test_the_grid_plots_numbers_do_not_overlap(leaves):
    fig = figures.grid_figure(_analysis(leaves))
    texts, boxes, renderer = _label_boxes(fig)
    legend = fig.axes[0].get_legend().get_window_extent(renderer)
    for (ta, a), (tb, b) in itertools.combinations(zip(texts, boxes), 2):
        assert not _overlap(a, b), (ta.get_text(), tb.get_text())
    assert not any(_overlap(b, legend) for b in boxes)
    numbered = sorted(int(t.get_text()) for t in texts)
    note = ' '.join(t.get_text() for t in fig.texts)
    missing = sorted({c for c, _, _ in leaves} - set(numbered))
    assert len(numbered) == len(set(numbered))
    if missing:
        assert f"no room to number categories {', '.join(map(str, missing))}" in note
    else:
        assert 'no room' not in note
    if leaves is SEED0_LEAVES:
        assert not missing           # every leaf of the real run has its number
    else:
        assert len(missing) <= len(leaves) // 3


def test_the_polar_plot_keys_recency_and_rings_off_the_centre(paper):
    _, text, areas = paper
    analysis = _analysis(turns=120, arena=_arena(text))
    fig = figures.polar_figure(analysis, areas)
    polar, bar = fig.axes[0], fig.axes[1]
    assert bar.get_xlabel() == 'turn of the goal (darker = more recent)'
    low, high = bar.get_xlim()
    assert (low, high) == (0, 119)
    # Darker (a higher Greys level) is later.
    cmap = polar.collections[-1].get_cmap()
    assert np.mean(cmap(0.0)[:3]) > np.mean(cmap(1.0)[:3])
    # -80 mm is a ring around an empty centre, not the centre.
    assert polar.get_rorigin() < -80 and polar.get_rmin() == -80 and polar.get_rmax() == 80
    fig.canvas.draw()
    assert [t.get_text() for t in polar.get_yticklabels()] == [
        '-80 mm', '-40 mm', '0 mm', '40 mm', '80 mm']
    legend = fig.legends[0]
    assert legend.get_title().get_text() == 'areas from the arena'
    assert [t.get_text() for t in legend.get_texts()] == ['elephant in view', 'toy_cat in view']


def test_the_rings_labels_go_where_the_goals_are_fewest():
    crowded = [(a, d) for a in range(-180, 180, 3) if not 20 <= a <= 70
               for d in range(-80, 81, 10)]
    angle = figures._quiet_angle(crowded, np.linspace(-80, 80, 5), -112)
    assert 25 <= angle <= 65 and min(angle % 45, -angle % 45) >= 10


def test_a_bag_without_an_arena_gets_the_turns_areas_said_so(tmp_path):
    bag = write_bag(tmp_path / 'old', curiosity_typestore(), _messages(),
                    custom_data=_run_info())
    analysis = analyse(read_run(bag))
    fig = figures.polar_figure(analysis)
    assert fig.legends[0].get_title().get_text() == (
        "areas estimated from the run's turns (nearest turn)\nno arena recorded in this bag")
    assert figures.polar_plot(analysis, tmp_path / 'polar.png').read_bytes()[:4] == b'\x89PNG'


def test_the_same_run_draws_the_same_bytes(paper, tmp_path):
    _, text, areas = paper
    analysis = _analysis(turns=80, arena=_arena(text))
    for name, draw in (('grid', figures.grid_plot),
                       ('polar', lambda a, p: figures.polar_plot(a, p, areas))):
        first, second = (draw(analysis, tmp_path / f'{name}{k}.png').read_bytes()
                         for k in (1, 2))
        assert first == second, name
