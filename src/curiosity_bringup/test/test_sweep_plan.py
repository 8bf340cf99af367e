# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The sweep's plan: the grid, the run folders, done runs skipped, failed ones set aside."""

import json
import pathlib

from curiosity_bringup.sweep_plan import (check_concurrency, clock, domain_id, done, eta_s,
                                          experiment_argv, make_grid, metrics_path,
                                          parse_presets, parse_seeds, resolve_arenas, Run,
                                          run_folder, set_aside, slot_count)
import pytest
import yaml

KNOWN = ('baseline', 'experiment1', 'experiment2', 'experiment3')


def _arenas(tmp_path, *names):
    paths = {}
    for name in names:
        paths[name] = tmp_path / 'arenas' / f'{name}.yaml'
        paths[name].parent.mkdir(exist_ok=True)
        paths[name].write_text('arena: {}\n')
    return paths


def finish(run, result=None, metrics=True, run_id='20261217T000000Z_x_s0'):
    """Write what the experiment writes for a run: experiment.yaml and report/metrics.json."""
    bag = run.folder / run_id
    (bag / 'report').mkdir(parents=True)
    result = {'report': str(bag / 'report' / 'index.md')} if result is None else result
    (bag / 'experiment.yaml').write_text(yaml.safe_dump(result))
    if metrics:
        (bag / 'report' / 'metrics.json').write_text(json.dumps({'metrics': {'turns': 3}}))
    return bag


def test_seeds_and_presets_parse_and_bad_ones_are_named():
    assert parse_seeds('0-4') == [0, 1, 2, 3, 4]
    assert parse_seeds('3, 0-1,3,10-11') == [3, 0, 1, 10, 11]
    for bad, word in (('4-2', 'ends before'), ('a', "'a'"), ('-1', "'-1'"), ('', "''")):
        with pytest.raises(ValueError, match=word):
            parse_seeds(bad)
    got = parse_presets('experiment2,baseline,experiment2', KNOWN)
    assert got == ['experiment2', 'baseline']
    with pytest.raises(ValueError, match="preset 'nope' is not one of baseline"):
        parse_presets('experiment2,nope', KNOWN)


def test_arenas_all_names_and_files(tmp_path):
    shipped = _arenas(tmp_path, 'paper_arena', 'close_pair')
    own = tmp_path / 'mine' / 'wide.yaml'
    own.parent.mkdir()
    own.write_text('arena: {}\n')
    assert list(resolve_arenas('all', shipped)) == ['paper_arena', 'close_pair']
    assert resolve_arenas(f'close_pair,{own}', shipped) == {
        'close_pair': shipped['close_pair'].resolve(), 'wide': own.resolve()}
    with pytest.raises(ValueError, match="arena 'moon' is neither a file nor a shipped arena "
                       r'\(paper_arena, close_pair\)'):
        resolve_arenas('paper_arena,moon', shipped)
    clash = tmp_path / 'mine' / 'close_pair.yaml'
    clash.write_text('arena: {}\n')
    with pytest.raises(ValueError, match="two arenas are named 'close_pair'"):
        resolve_arenas(f'all,{clash}', shipped)


def test_grid_has_a_folder_per_arena_preset_seed(tmp_path):
    arenas = {'paper_arena': '/a/paper_arena.yaml', 'close_pair': '/a/close_pair.yaml'}
    grid = make_grid(['experiment2', 'baseline'], arenas, [0, 1, 2], tmp_path / 'sw')
    assert len(grid) == 12
    assert [r.key for r in grid[:4]] == [('paper_arena', 'experiment2', 0),
                                         ('paper_arena', 'experiment2', 1),
                                         ('paper_arena', 'experiment2', 2),
                                         ('paper_arena', 'baseline', 0)]
    assert grid[-1].folder == tmp_path / 'sw' / 'runs' / 'close_pair' / 'baseline' / 's2'
    assert grid[-1].layout == '/a/close_pair.yaml'
    assert len({r.folder for r in grid}) == 12
    argv = experiment_argv(grid[0], 30, 201, extra=['--stall-timeout', '20'])
    assert argv == ['ros2', 'run', 'curiosity_bringup', 'experiment', '--preset', 'experiment2',
                    '--seed', '0', '--turns', '30', '--out',
                    str(run_folder(tmp_path / 'sw', 'paper_arena', 'experiment2', 0)),
                    '--domain-id', '201', '--layout', '/a/paper_arena.yaml',
                    '--stall-timeout', '20']
    # No layout: the experiment's default arena (the paper's); another --out for Dask.
    assert experiment_argv(grid[0], 30, 201, out='/tmp/x', layout='')[11:] == [
        '/tmp/x', '--domain-id', '201']


def test_done_needs_a_report_no_error_and_metrics(tmp_path):
    runs = [Run('a', 'experiment2', s, '', tmp_path / f's{s}') for s in range(6)]
    assert not done(runs[0])                                   # no folder
    finish(runs[1])
    finish(runs[2], result={'report': 'r', 'error': 'the bag holds 2 of the 3 turns'})
    finish(runs[3], metrics=False)
    finish(runs[4], result={'error': 'no bag'})
    finish(runs[5], result={'report': 'r', 'interrupted': True})
    assert [done(r) for r in runs] == [False, True, False, False, False, False]
    assert metrics_path(runs[1]) == runs[1].folder / '20261217T000000Z_x_s0' / 'report' / \
        'metrics.json'
    assert metrics_path(runs[2]) is None


def test_resume_skips_done_runs_and_sets_failed_ones_aside(tmp_path):
    grid = make_grid(['experiment2'], {'paper_arena': ''}, [0, 1, 2], tmp_path)
    finish(grid[0])
    finish(grid[1], result={'error': 'curiosity exited with code 1'})
    (grid[1].folder / 'sweep.log').write_text('the log of the failure')
    assert [r.seed for r in grid if not done(r)] == [1, 2]
    first = set_aside(grid[1].folder)
    assert first == grid[1].folder.with_name('s1.failed-1')
    assert (first / 'sweep.log').read_text() == 'the log of the failure'   # kept, not deleted
    assert not grid[1].folder.exists()
    grid[1].folder.mkdir()
    assert set_aside(grid[1].folder).name == 's1.failed-2'
    assert set_aside(grid[2].folder) is None                           # nothing to move
    assert done(grid[0]) and metrics_path(grid[0]).is_file()


def test_domain_slots_stay_in_the_runner_range_and_fast_dds_limit():
    assert [domain_id(k) for k in (0, 1, 31)] == [200, 201, 231]
    assert domain_id(1, base=161) == 162
    check_concurrency(32)
    check_concurrency(2, base=161)
    for jobs, base, word in ((0, 200, '>= 1'), (33, 200, '<= 32'), (4, 230, '232')):
        with pytest.raises(ValueError, match=word):
            check_concurrency(jobs, base)
    for slot, base in ((32, 200), (-1, 200), (3, 230)):
        with pytest.raises(ValueError, match='no domain id'):
            domain_id(slot, base)
    assert slot_count(200) == 32 and slot_count(230) == 3 and slot_count(233) == 0


def test_eta_from_finished_runs_and_concurrency():
    assert eta_s([], [5.0], 3, 2) is None
    # mean 10 s; a run 4 s in has 6 s left; 3 runs left: (6 + 30) / 2.
    assert eta_s([8.0, 12.0], [4.0], 3, 2) == pytest.approx(18.0)
    assert eta_s([10.0], [25.0], 0, 1) == 0.0
    assert (clock(None), clock(5), clock(125), clock(3725)) == ('?', '5s', '2m05s', '1h02m05s')


def test_folders_are_paths():
    assert isinstance(run_folder('x', 'a', 'p', 3), pathlib.Path)
    assert str(run_folder('x', 'a', 'p', 3)) == 'x/runs/a/p/s3'
