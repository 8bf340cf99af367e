# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Where each object is in view over the motor space: the polar plot's shaded areas.

From the arena itself when the bag records a simulated one (RunBag.arena: the layout text the
bridge ran, with a finite chance level) and a view provider (below) can show what a motor
command sees: on a grid of motor commands, each applied exactly from the start pose, the
provider's ground truth of the captured view goes through THE one rule,
curiosity_common.ground_truth.object_in_view, as the bridge's chance level does. These areas are
the arena's: they do not move with where the robot went. The grid is COARSE_STEP (edges
included), refined REFINE times along both axes inside every cell whose four corners disagree,
so that the boundaries are those of a 1 deg x 2.5 mm grid at a tenth of its views. A cell whose
four corners agree is taken to be uniform: an area thinner than 4 deg and 10 mm that no corner
sees can be missed.

Otherwise (an older bag, a real robot's, no provider, a layout the provider cannot read) the
areas are the run's own estimate, metrics.view_map: each cell takes the label of the nearest
turn. ViewAreas.source says which, and the figure says so.

View providers: the report does not depend on the simulator (cozmo_bridge is a leaf package,
only the bringup sits on it). A package that can show an arena's ground truth registers a
callable under the entry-point group VIEW_GROUP: provider(layout_yaml, source) -> view, where
view(rotation_deg, distance_mm) returns (object names, image-area fractions) of the frame
captured after that command from the start pose, or None where the arena refuses the drive
(nothing is seen: the turn fails); the provider raises ValueError for a layout it cannot read.
"""

from dataclasses import dataclass, field
from importlib import metadata
import math

from curiosity_common.ground_truth import NONE, object_in_view
import numpy as np

VIEW_GROUP = 'curiosity.arena_views'
COARSE_STEP = (4.0, 10.0)       # deg, mm between the grid's first views
REFINE = 4                      # -> 1 deg x 2.5 mm where an area's boundary runs
_UNSET = object()               # a fine grid point not yet labelled
_REFUSED = object()             # a command whose drive the arena refuses


@dataclass(frozen=True)
class ViewAreas:
    """Which object is in view at each point of a grid of motor commands."""

    source: str                 # 'arena' (from the layout) or 'turns' (nearest turn)
    rotations: np.ndarray       # deg, ascending: the grid's columns
    distances: np.ndarray       # mm, ascending: its rows
    labels: np.ndarray          # [distance, rotation]: object name or NONE
    refused: np.ndarray         # [distance, rotation]: the arena refuses the drive (bool)
    provider: str = ''          # the view provider's entry-point name ('arena' only)
    views: int = 0              # how many views the provider was asked for
    notes: list = field(default_factory=list)   # why the turns' estimate, when it is one

    @property
    def periodic(self):
        """Whether the grid's first and last rotations are one heading (a whole turn)."""
        return len(self.rotations) > 1 and abs(
            self.rotations[-1] - self.rotations[0] - 360.0) < 1e-6

    def names(self):
        """Return the objects in view somewhere on the grid, in name order."""
        return sorted({str(n) for n in np.unique(self.labels) if n != NONE})


def grid_axis(bounds, step):
    """Return grid points from low to high inclusive, spaced step or a little less."""
    low, high = (float(b) for b in bounds)
    if not (math.isfinite(low) and math.isfinite(high) and low <= high):
        raise ValueError(f'bounds {list(bounds)} are not [low, high] with low <= high')
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f'grid step {step!r} is not a positive number')
    return np.linspace(low, high, max(1, math.ceil((high - low) / step - 1e-9)) + 1)


def _label(view, rotation, distance):
    seen = view(float(rotation), float(distance))
    if seen is None:
        return _REFUSED
    names, areas = seen
    return object_in_view(names, areas)


def label_grid(view, rotations, distances, refine=REFINE):
    """
    Return (fine rotations, fine distances, labels [distance, rotation], views asked for).

    view: a provider's view function. The labels are object names, NONE, or _REFUSED; the
    given grid is refined `refine` times inside every cell whose four corners disagree.
    """
    count = [0]

    def label(rotation, distance):
        count[0] += 1
        return _label(view, rotation, distance)

    coarse = np.empty((len(distances), len(rotations)), object)
    for i, distance in enumerate(distances):
        for j, rotation in enumerate(rotations):
            coarse[i, j] = label(rotation, distance)
    k = max(1, int(refine))
    fine_r = _refined(rotations, k)
    fine_d = _refined(distances, k)
    fine = np.full((len(fine_d), len(fine_r)), _UNSET, object)
    fine[::k, ::k] = coarse
    if coarse.shape[0] > 1 and coarse.shape[1] > 1:
        corner = coarse[:-1, :-1]
        uniform = (_same(corner, coarse[1:, :-1]) & _same(corner, coarse[:-1, 1:])
                   & _same(corner, coarse[1:, 1:]))
        for i, j in zip(*np.nonzero(uniform)):
            block = fine[i * k:(i + 1) * k + 1, j * k:(j + 1) * k + 1]
            block[_unset(block)] = corner[i, j]
    for i, j in zip(*np.nonzero(_unset(fine))):
        fine[i, j] = label(fine_r[j], fine_d[i])
    return fine_r, fine_d, fine, count[0]


def _refined(axis, k):
    axis = np.asarray(axis, float)
    if len(axis) < 2:
        return axis
    steps = np.arange(k) / k
    inner = (axis[:-1, None] + np.diff(axis)[:, None] * steps[None, :]).ravel()
    return np.append(inner, axis[-1])


def _same(a, b):
    # Elementwise identity-or-equality over object arrays (the sentinels compare by identity).
    return np.frompyfunc(lambda x, y: x is y or (isinstance(x, str) and x == y), 2, 1)(
        a, b).astype(bool)


def _unset(grid):
    return np.frompyfunc(lambda x: x is _UNSET, 1, 1)(grid).astype(bool)


def arena_areas(layout_yaml, source, bounds, provider, name='', step=COARSE_STEP,
                refine=REFINE):
    """
    Return the ViewAreas of a layout from a view provider over the motor bounds.

    bounds: ((rot_lo, rot_hi), (dist_lo, dist_hi)). Raises what the provider raises.
    """
    (r_bounds, d_bounds) = bounds
    view = provider(layout_yaml, source)
    rotations, distances, grid, views = label_grid(
        view, grid_axis(r_bounds, step[0]), grid_axis(d_bounds, step[1]), refine)
    refused = np.frompyfunc(lambda x: x is _REFUSED, 1, 1)(grid).astype(bool)
    labels = np.where(refused, NONE, grid).astype(object)
    return ViewAreas(source='arena', rotations=rotations, distances=distances, labels=labels,
                     refused=refused, provider=name, views=views)


def turn_areas(view_map, bounds, notes=()):
    """
    Return the ViewAreas of metrics.view_map (the run's own estimate), or None without one.

    view_map's cells are centred; the bounds' edges take the labels of the cells beside them,
    so that its areas, like the arena's, reach the edges of the motor space.
    """
    if view_map is None:
        return None
    rotations, distances, labels = (np.asarray(v) for v in view_map)
    (r0, r1), (d0, d1) = bounds
    rotations = np.concatenate([[r0], rotations.astype(float), [r1]])
    distances = np.concatenate([[d0], distances.astype(float), [d1]])
    labels = np.pad(labels.astype(object), 1, mode='edge')
    return ViewAreas(source='turns', rotations=rotations, distances=distances, labels=labels,
                     refused=np.zeros(labels.shape, bool), notes=list(notes))


def registered_providers():
    """Return [(name, entry point)] of the view providers installed, in name order."""
    return sorted(((e.name, e) for e in metadata.entry_points(group=VIEW_GROUP)),
                  key=lambda pair: pair[0])


def simulated_layout(arena):
    """
    Return (layout_yaml, source) of a bag's arena (RunBag.arena) if it is a simulated one.

    None, with the reason, when there is no arena, no layout text, or no finite chance level
    (the real robot's bridge publishes NaN: the simulator's views would not be its camera's).
    """
    if not isinstance(arena, dict):
        return None, 'no arena recorded in this bag'
    text = arena.get('layout_yaml')
    if not isinstance(text, str) or not text.strip():
        return None, 'the arena recorded no layout text'
    share = arena.get('object_in_view_share')
    if isinstance(share, bool) or not isinstance(share, (int, float)) \
            or not math.isfinite(share):
        return None, 'the arena is not simulated (no chance level)'
    return (text, str(arena.get('source') or '<bag>')), None


def view_areas(arena, bounds, view_map, providers=None):
    """
    Return the ViewAreas to draw: the arena's own where possible, else the turns' estimate.

    arena: RunBag.arena (dict or None); bounds: the motor bounds; view_map: metrics.view_map.
    providers: [(name, entry point or callable)], default registered_providers(). None when
    neither exists. A provider that fails is said in the notes, never raised.
    """
    layout, why = simulated_layout(arena)
    notes = []
    if layout is not None:
        providers = registered_providers() if providers is None else providers
        if not providers:
            why = (f'no view provider is installed (entry-point group {VIEW_GROUP}: the '
                   'simulator registers one)')
        for name, provider in providers:
            try:
                if hasattr(provider, 'load'):
                    provider = provider.load()
                return arena_areas(*layout, bounds, provider, name)
            except Exception as error:  # noqa: B902 -- a plug-in's failure is a note
                notes.append(f'view provider {name!r} failed on the layout '
                             f'({type(error).__name__}: {error})')
                why = 'the view provider failed'
    return turn_areas(view_map, bounds, notes + [why])
