# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The plan of one experiment run, pure: which processes, with which arguments, where the logs go.

An experiment is the node graph of the paper on the simulator, each node its own `ros2 run`
process: bridge (sim), perception (the preset's back-ends, or the defaults when the local
checkpoints they need are not given), curiosity (the preset's params file + seed + turns),
recorder and wac. The run's id ('<UTC time>_<preset>_s<seed>') is decided here and given to the
curiosity node, which tells it to the recorder (RunInfo), so the bag folder is known in advance.
Perception per preset (the paper's set-ups; the algorithm side of a preset is
curiosity_core.presets):

| preset      | paper's perception | here without checkpoints        |
|-------------|--------------------|---------------------------------|
| baseline    | YOLO presence      | threshold detector, presence    |
| experiment1 | YOLO + CLIP+       | threshold detector, efficientnet |
| experiment2 | YOLO + CLIP+       | threshold detector, efficientnet |
| experiment3 | SAM + DINOv2       | threshold detector, efficientnet |

Ours, experiment2_grounding: experiment 2's perception plus OUR_PERCEPTION, and the wac node
with OUR_WAC (every other preset runs wac with its defaults, the paper's protocol).

`--set NODE.NAME=VALUE` overrides (any node's parameter) come last, after the preset's.
"""

from dataclasses import dataclass, field
import os
import pathlib

from curiosity_bag.bag_layout import TOPICS
from curiosity_common.run_id import make_run_id
from curiosity_core.presets import PRESET_NAMES

# The recorder's contract: the topics every run bag holds.
BAG_TOPICS = tuple(TOPICS)
RECORDERS = ('node', 'bag')
NODES = ('recorder', 'wac', 'bridge', 'perception', 'curiosity')
# The options of ours (experiment2_grounding), chosen by a sweep on development seeds:
# docs/grounding.md says which sweep and what each option gave.
OUR_PERCEPTION = {'positional_features': True, 'nothing_seen': 'embed_frame', 'view_layout': True}
# negative_ratio 50: up to 50 negatives a positive, so a category of 6 or more exemplars learns
# against every exemplar of every other category (a run has ~300), the paper's as many as its own.
OUR_WAC = {'scale_features': True, 'negatives': 'all', 'negative_ratio': 50.0,
           'confidence': 'calibrated'}
# Domains the runner picks from when none is given: clear of 0 (users' default) and of the
# tests' 100-199; Fast DDS accepts up to 232.
DOMAIN_BASE, DOMAIN_SPAN = 200, 32


@dataclass
class Checkpoints:
    """Local model files; empty = not available (nothing is downloaded)."""

    clip_model: str = ''
    sam_checkpoint: str = ''
    dinov2_model: str = ''
    yolo_cfg: str = ''
    yolo_weights: str = ''


@dataclass
class Plan:
    """Everything needed to start one run."""

    preset: str
    seed: int
    turns: int
    run_id: str
    out: pathlib.Path
    params_file: str
    perception: dict                              # perception parameters
    notes: list = field(default_factory=list)     # fallbacks, said in the output and report
    recorder: str = 'node'
    layout: str = ''                              # the arena's layout file ('' = the paper's)
    wac: dict = field(default_factory=dict)       # wac parameters past its defaults
    overrides: dict = field(default_factory=dict)  # {node: {name: value}} from --set

    @property
    def bag(self):
        """Return the run's bag folder (the recorder writes it)."""
        return self.out / self.run_id

    @property
    def logs(self):
        """Return the folder of the process logs while the run goes (moved into the bag)."""
        return self.out / f'{self.run_id}.logs'


def perception_for(preset, checkpoints, embedder=''):
    """
    Return (perception parameters, notes) for a preset given the local checkpoints.

    embedder: an explicit embedder that overrides the preset's (e.g. 'presence' for speed).
    """
    c, notes = checkpoints, []
    params = {'detector': 'threshold', 'embedder': 'efficientnet'}
    if c.yolo_cfg and c.yolo_weights and preset != 'experiment3':
        params.update(detector='yolo', yolo_cfg=c.yolo_cfg, yolo_weights=c.yolo_weights)
    elif preset != 'experiment3':
        notes.append("The paper's YOLO detector needs local darknet files (--yolo-cfg, "
                     "--yolo-weights): perception runs the 'threshold' detector instead.")
    if preset == 'baseline':
        params['embedder'] = 'presence'
    elif preset in ('experiment1', 'experiment2', 'experiment2_grounding'):
        if c.clip_model:
            params.update(embedder='clip', clip_model=c.clip_model)
        else:
            notes.append('CLIP+ needs a local CLIP checkpoint (--clip-model): perception runs '
                         "its default embedder 'efficientnet' instead.")
    elif preset == 'experiment3':
        if c.sam_checkpoint:
            params.update(detector='sam', sam_checkpoint=c.sam_checkpoint)
        else:
            notes.append('SAM needs a local checkpoint (--sam-checkpoint): perception runs its '
                         "default detector 'threshold' instead.")
        if c.dinov2_model:
            params.update(embedder='dinov2', dinov2_model=c.dinov2_model)
        else:
            notes.append('DINOv2 needs a local checkpoint (--dinov2-model): perception runs its '
                         "default embedder 'efficientnet' instead.")
    if preset == 'experiment2_grounding':
        params.update(OUR_PERCEPTION)
    if embedder and embedder != params['embedder']:
        notes = [n for n in notes if 'embedder' not in n]
        notes.append(f"Embedder '{embedder}' asked for (--embedder) instead of the preset's "
                     f"'{params['embedder']}'.")
        params['embedder'] = embedder
    return params, notes


def shipped_layouts():
    """Return {name: path} of the arenas the bridge ships (its config/ folder)."""
    from cozmo_bridge.sim.layout import default_layout_path
    folder = default_layout_path().parent
    return {path.stem: path.resolve() for path in sorted(folder.glob('*.yaml'))}


def resolve_layout(layout):
    """
    Return the absolute path of a layout: a file, or the name of a shipped arena.

    The file is read and checked here (with the bridge's own parser), so that a mistake in it
    stops the runner before any process starts; raises ValueError naming the problem.
    """
    from cozmo_bridge.sim.layout import LayoutError, load_layout
    if not layout:
        return ''
    path = pathlib.Path(layout)
    shipped = shipped_layouts()
    if not path.is_file() and layout in shipped:
        path = shipped[layout]
    elif not path.is_file():
        raise ValueError(f"layout '{layout}' is neither a file nor a shipped arena "
                         f"({', '.join(shipped)})")
    path = path.resolve()
    try:
        load_layout(path)
    except LayoutError as error:
        raise ValueError(str(error)) from None
    return str(path)


def parse_overrides(items):
    """
    Return {node: {name: value}} of --set NODE.NAME=VALUE items; ValueError when malformed.

    VALUE is read as a YAML scalar (true, 3, 0.5, text), as `ros2 param set` reads it.
    """
    import yaml
    out = {}
    for item in items:
        target, sep, text = item.partition('=')
        node, dot, name = target.partition('.')
        if not sep or not dot or not name or node not in NODES:
            raise ValueError(f"--set '{item}': expected NODE.NAME=VALUE with NODE one of "
                             f"{', '.join(NODES)}")
        try:
            value = yaml.safe_load(text) if text else ''
        except yaml.YAMLError:
            value = text
        if isinstance(value, (dict, list)) or value is None:
            value = text
        out.setdefault(node, {})[name] = value
    return out


def unique_run_id(out, run_id):
    """Return run_id, or run_id-<n> with the smallest n whose bag folder does not exist yet."""
    candidate, n = run_id, 1
    while (pathlib.Path(out) / candidate).exists() or \
            (pathlib.Path(out) / f'{candidate}.logs').exists():
        candidate, n = f'{run_id}-{n}', n + 1
    return candidate


def default_domain_id(pid=None):
    """Return a ROS_DOMAIN_ID for a run of this process."""
    return DOMAIN_BASE + (os.getpid() if pid is None else pid) % DOMAIN_SPAN


def make_plan(preset, seed, turns, out, params_file, checkpoints=None, embedder='',
              recorder='node', run_id=None, layout='', overrides=None):
    """Return the Plan of one run; ValueError on a bad preset, seed, turn count or layout."""
    if preset not in PRESET_NAMES:
        raise ValueError(f"preset '{preset}' is not one of {', '.join(PRESET_NAMES)}")
    if seed < 0 or turns < 1:
        raise ValueError(f'seed must be >= 0 and turns >= 1 (got seed {seed}, turns {turns})')
    params, notes = perception_for(preset, checkpoints or Checkpoints(), embedder)
    return Plan(preset=preset, seed=seed, turns=turns, out=pathlib.Path(out),
                run_id=run_id or make_run_id(preset, seed), params_file=str(params_file),
                perception=params, notes=notes, recorder=recorder,
                layout=resolve_layout(layout),
                wac=dict(OUR_WAC) if preset == 'experiment2_grounding' else {},
                overrides=dict(overrides or {}))


def _ros_args(params):
    out = ['--ros-args']
    for key, value in params.items():
        if isinstance(value, bool):
            value = str(value).lower()
        out += ['-p', f'{key}:={value}']
    return out


def commands(plan):
    """Return [(name, argv)] of the run's processes, in start order."""
    if plan.recorder == 'bag':
        recorder = ['ros2', 'bag', 'record', '-o', str(plan.bag), *BAG_TOPICS]
    else:
        recorder = ['ros2', 'run', 'curiosity_bag', 'recorder', *_ros_args(
            {'bag_root': str(plan.out)})]
    extra = {node: _ros_args(values)[1:] for node, values in plan.overrides.items()}
    if plan.recorder == 'bag' and extra.get('recorder'):
        raise ValueError("--set recorder.*: the 'bag' recorder (`ros2 bag record`) has no "
                         'parameters')
    layout = {'layout_file': plan.layout} if plan.layout else {}
    # Nothing reads the bridge's 15 Hz camera stream during a run (each turn's frame comes in
    # the motion's result): off, unless --set bridge.camera_rate_hz=... asks for it.
    layout['camera_rate_hz'] = 0.0
    return [
        ('recorder', recorder + extra.get('recorder', [])),
        ('wac', ['ros2', 'run', 'grounding', 'wac', *_ros_args(dict(seed=plan.seed, **plan.wac)),
                 *extra.get('wac', [])]),
        ('bridge', ['ros2', 'run', 'cozmo_bridge', 'bridge', *_ros_args(dict(
            backend='sim', seed=plan.seed, **layout)), *extra.get('bridge', [])]),
        ('perception', ['ros2', 'run', 'perception', 'perception', *_ros_args(plan.perception),
                        *extra.get('perception', [])]),
        ('curiosity', ['ros2', 'run', 'curiosity', 'curiosity', '--ros-args',
                       '--params-file', plan.params_file, '-p', f'seed:={plan.seed}',
                       '-p', f'turns:={plan.turns}', '-p', f'run_id:={plan.run_id}',
                       *extra.get('curiosity', [])]),
    ]
