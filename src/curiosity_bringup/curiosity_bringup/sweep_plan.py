# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The plan of a sweep, pure: the grid of runs, their folders, which are done, their domain ids.

The grid is arena x preset x seed. A run is one `ros2 run curiosity_bringup experiment` with
`--out OUT/runs/<arena>/<preset>/s<seed>`: the experiment writes its bag at that folder's
`<run-id>/` (with `experiment.yaml` and `report/metrics.json`). A run is *done* when one bag
there has an experiment.yaml with a 'report' and no 'error' and its metrics.json exists; a done
run is never run again, so running the same sweep command again (after a crash, a Ctrl-C, a
failed run) runs only what is missing. The folder of a run that is not done is moved aside to
`s<seed>.failed-<n>` (never deleted: its logs say what went wrong) before the run starts again.

Domain ids. Two runs on one ROS_DOMAIN_ID drive each other's robots, so every run that runs at
the same time gets its own id. They come from the experiment runner's own range, 200-231
(`DOMAIN_BASE`): clear of 0 (users' default) and of the tests' 100-199, and below 233, since
Fast DDS refuses domain ids above 232 (its port formula overflows). A local sweep gives the
run in concurrency slot k the id `base + k`, so `--jobs` is at most 32. On Dask, each task takes
the lowest free slot of its host (a lock file per slot), so two tasks on one host never share
an id while both run, whatever the workers' thread counts.
"""

from dataclasses import dataclass
import math
import pathlib
import re
import shutil

import yaml

DOMAIN_BASE = 200          # the experiment runner's range (experiment_plan.DOMAIN_BASE)
DOMAIN_MAX = 232           # Fast DDS's largest domain id
MAX_JOBS = 32              # 200..231
EXPERIMENT = ('ros2', 'run', 'curiosity_bringup', 'experiment')
RESULT_FILE = 'experiment.yaml'
METRICS_FILE = pathlib.Path('report') / 'metrics.json'
LOG_FILE = 'sweep.log'


@dataclass(frozen=True)
class Run:
    """One run of the grid: a preset on an arena with a seed, and its folder."""

    arena: str              # the arena's name (its layout file's stem)
    preset: str
    seed: int
    layout: str             # the arena's layout file
    folder: pathlib.Path    # OUT/runs/<arena>/<preset>/s<seed> (the experiment's --out)

    @property
    def key(self):
        """Return (arena, preset, seed)."""
        return (self.arena, self.preset, self.seed)

    @property
    def label(self):
        """Return 'arena/preset/s<seed>'."""
        return f'{self.arena}/{self.preset}/s{self.seed}'


def parse_seeds(text):
    """Return the seeds of '0-4', '0,2,7' or '0-2,10-12' in order; ValueError naming the fault."""
    seeds = []
    for part in str(text).split(','):
        part = part.strip()
        match = re.fullmatch(r'(\d+)(?:-(\d+))?', part)
        if not match:
            raise ValueError(f"seeds '{text}': '{part}' is not a seed (N) or a range (N-M) of "
                             'non-negative integers')
        first = int(match.group(1))
        last = int(match.group(2)) if match.group(2) is not None else first
        if last < first:
            raise ValueError(f"seeds '{text}': the range '{part}' ends before it starts")
        seeds += [s for s in range(first, last + 1) if s not in seeds]
    return seeds


def parse_presets(text, known):
    """Return the presets of 'experiment2,ours'; ValueError naming an unknown one."""
    presets = []
    for name in (p.strip() for p in str(text).split(',')):
        if name not in known:
            raise ValueError(f"preset '{name}' is not one of {', '.join(known)}")
        if name not in presets:
            presets.append(name)
    return presets


def resolve_arenas(text, shipped):
    """
    Return {name: layout file} for 'all', shipped names ('paper_arena,close_pair') or files.

    shipped: {name: path} of the shipped arenas. A file's arena is named by its stem; two
    arenas of one name are refused (their runs would share folders).
    """
    arenas = {}
    for item in (a.strip() for a in str(text).split(',')):
        if item == 'all':
            if not shipped:
                raise ValueError("arenas 'all': no shipped arena found")
            pairs = list(shipped.items())
        elif item in shipped:
            pairs = [(item, shipped[item])]
        elif pathlib.Path(item).is_file():
            pairs = [(pathlib.Path(item).stem, pathlib.Path(item))]
        else:
            raise ValueError(f"arena '{item}' is neither a file nor a shipped arena "
                             f"({', '.join(shipped) or 'none found'})")
        for name, path in pairs:
            path = pathlib.Path(path).resolve()
            if name in arenas and arenas[name] != path:
                raise ValueError(f"two arenas are named '{name}' ({arenas[name]} and {path}): "
                                 'rename one of the files')
            arenas[name] = path
    return arenas


def run_folder(out, arena, preset, seed):
    """Return OUT/runs/<arena>/<preset>/s<seed>."""
    return pathlib.Path(out) / 'runs' / arena / preset / f's{seed}'


def make_grid(presets, arenas, seeds, out):
    """Return the runs of presets x arenas ({name: file}) x seeds, by arena, preset, seed."""
    return [Run(arena, preset, int(seed), str(layout), run_folder(out, arena, preset, seed))
            for arena, layout in arenas.items() for preset in presets for seed in seeds]


def _read_result(path):
    try:
        result = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError):
        return None
    return result if isinstance(result, dict) else None


def finished_bag(folder):
    """Return the bag folder of a finished run inside a run folder, or None."""
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        return None
    for bag in sorted(p for p in folder.iterdir() if p.is_dir()):
        result = _read_result(bag / RESULT_FILE)
        if result and result.get('report') and not result.get('error') \
                and not result.get('interrupted') and (bag / METRICS_FILE).is_file():
            return bag
    return None


def done(run):
    """Whether a run finished: experiment.yaml with a report and no error, and metrics.json."""
    return finished_bag(run.folder) is not None


def metrics_path(run):
    """Return the metrics.json of a done run, or None."""
    bag = finished_bag(run.folder)
    return None if bag is None else bag / METRICS_FILE


def set_aside(folder):
    """
    Move a run folder that is not done to '<folder>.failed-<n>' (smallest free n); return it.

    Returns None when there is no folder. Nothing is deleted: the logs tell why it failed.
    """
    folder = pathlib.Path(folder)
    if not folder.exists():
        return None
    n = 1
    while folder.with_name(f'{folder.name}.failed-{n}').exists():
        n += 1
    target = folder.with_name(f'{folder.name}.failed-{n}')
    shutil.move(str(folder), str(target))
    return target


def check_concurrency(jobs, base=DOMAIN_BASE):
    """Raise ValueError unless `jobs` runs at once get ids base .. base+jobs-1 within 0..232."""
    if jobs < 1:
        raise ValueError(f'jobs must be >= 1 (got {jobs})')
    if jobs > MAX_JOBS:
        raise ValueError(f'jobs must be <= {MAX_JOBS}: each concurrent run needs a ROS_DOMAIN_ID '
                         f'of its own from a range of {MAX_JOBS} (got {jobs})')
    if base < 0 or base + jobs - 1 > DOMAIN_MAX:
        raise ValueError(f'domain ids {base}..{base + jobs - 1} leave 0..{DOMAIN_MAX} (the ids '
                         'Fast DDS accepts): lower the domain base or the jobs')


def domain_id(slot, base=DOMAIN_BASE):
    """Return the ROS_DOMAIN_ID of concurrency slot `slot` (0-based): base + slot."""
    if slot < 0 or slot >= MAX_JOBS or base + slot > DOMAIN_MAX or base < 0:
        raise ValueError(f'no domain id for slot {slot} from base {base} (0..{DOMAIN_MAX}, '
                         f'at most {MAX_JOBS} slots)')
    return base + slot


def slot_count(base=DOMAIN_BASE):
    """Return how many slots a host has from `base`: min(32, 233 - base)."""
    return max(0, min(MAX_JOBS, DOMAIN_MAX + 1 - base))


def experiment_argv(run, turns, domain, out=None, layout=None, extra=()):
    """
    Return the experiment command of a run on a domain id.

    out: the experiment's --out (default the run's folder; a Dask task gives its temporary one);
    layout: the layout file to pass (default the run's; '' passes none: the paper's arena).
    """
    layout = run.layout if layout is None else layout
    argv = [*EXPERIMENT, '--preset', run.preset, '--seed', str(run.seed), '--turns', str(turns),
            '--out', str(run.folder if out is None else out), '--domain-id', str(domain)]
    if layout:
        argv += ['--layout', str(layout)]
    return argv + list(extra)


def eta_s(durations, running_ages, left, concurrency):
    """
    Return the seconds left: the mean duration of the finished runs, over the concurrency.

    running_ages: seconds each running run has run; left: runs not started. None before any run
    finished (no mean yet).
    """
    if not durations:
        return None
    mean = sum(durations) / len(durations)
    work = sum(max(mean - age, 0.0) for age in running_ages) + left * mean
    return work / max(1, concurrency)


def clock(seconds):
    """Return '1h02m03s', '2m03s' or '3s' ('?' for None)."""
    if seconds is None or not math.isfinite(seconds):
        return '?'
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f'{h}h{m:02d}m{s:02d}s' if h else (f'{m}m{s:02d}s' if m else f'{s}s')


def progress_line(done_count, running, failed, left, elapsed, eta):
    """Return the progress line: runs done / running / failed / left, elapsed, time left."""
    return (f'sweep: {done_count} done, {running} running, {failed} failed, {left} left | '
            f'elapsed {clock(elapsed)} | time left {clock(eta)}')
