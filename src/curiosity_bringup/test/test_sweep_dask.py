# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The sweep on Dask: a LocalCluster of 2 workers on 127.0.0.1 runs a fake run function (no ROS).

The fake writes what an experiment writes; the run folders come back as tar bytes.
"""

import io
import json
import pathlib
import sys
import tarfile
import time

import cloudpickle
from curiosity_bringup import sweep
from curiosity_bringup.sweep_plan import done, make_grid
import pytest
import yaml

HOLD_S = 0.3       # each fake run lasts at least this long
BARRIER_S = 30.0   # the first two runs wait this long at most for each other


def fake_run(argv, env, log_path, should_stop):
    """Write a finished run into --out as the experiment would, with the domain it was given."""
    args = dict(zip(argv[4::2], argv[5::2]))
    seed, out = int(args['--seed']), pathlib.Path(args['--out'])
    started = time.time()
    layout = pathlib.Path(args['--layout']).read_text()
    # The first two runs wait for each other (a barrier of files), so they surely overlap.
    barrier = pathlib.Path(yaml.safe_load(layout)['barrier'])
    (barrier / str(seed)).touch()
    deadline = time.monotonic() + BARRIER_S
    while seed < 2 and len(list(barrier.iterdir())) < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(HOLD_S)
    bag = out / f"20261217T000000Z_{args['--preset']}_s{seed}"
    (bag / 'report').mkdir(parents=True)
    metrics = {'wac_exact_accuracy': 0.1 * (seed + 1), 'turns': int(args['--turns']),
               'domain': int(env['ROS_DOMAIN_ID']), 'started': started, 'ended': time.time(),
               'layout_chars': len(layout)}
    (bag / 'report' / 'metrics.json').write_text(json.dumps({'metrics': metrics}))
    (bag / 'experiment.yaml').write_text(yaml.safe_dump({
        'report': str(bag / 'report' / 'index.md'),
        'discovery': env['ROS_AUTOMATIC_DISCOVERY_RANGE'], 'peers': env['ROS_STATIC_PEERS']}))
    with open(log_path, 'a') as log:
        log.write(' '.join(argv) + '\n')
    return 0 if seed != 3 else 1                 # seed 3 fails: its folder is set aside


@pytest.fixture(scope='module')
def client():
    """Yield a Dask client of a LocalCluster: 2 worker processes on 127.0.0.1."""
    from distributed import Client
    # The workers cannot import this test module: ship its functions by value.
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    cluster = sweep.local_cluster(2)
    with Client(cluster) as dask_client:
        yield dask_client
    cluster.close()


def test_pack_round_trip(tmp_path):
    source = tmp_path / 'src'
    (source / 'bag' / 'report').mkdir(parents=True)
    (source / 'bag' / 'report' / 'metrics.json').write_text('{"metrics": {}}')
    (source / 'bag' / 'data.mcap').write_bytes(bytes(range(256)) * 40)
    (source / 'sweep.log').write_text('log')
    data = sweep.pack(source)
    assert isinstance(data, bytes)
    back = sweep.unpack(data, tmp_path / 'back' / 's0')
    assert sorted(str(p.relative_to(back)) for p in back.rglob('*')) == [
        'bag', 'bag/data.mcap', 'bag/report', 'bag/report/metrics.json', 'sweep.log']
    assert (back / 'bag' / 'data.mcap').read_bytes() == bytes(range(256)) * 40
    # A tar whose member would leave the folder is refused.
    evil = io.BytesIO()
    with tarfile.open(fileobj=evil, mode='w') as tar:
        info = tarfile.TarInfo('../outside')
        info.size = 1
        tar.addfile(info, io.BytesIO(b'x'))
    with pytest.raises(tarfile.OutsideDestinationError):
        sweep.unpack(evil.getvalue(), tmp_path / 'evil')
    assert not (tmp_path / 'outside').exists()


def test_host_slots_never_share_a_domain(tmp_path):
    with sweep.host_slot(161, lock_dir=tmp_path) as first:
        with sweep.host_slot(161, lock_dir=tmp_path) as second:
            assert (first, second) == (161, 162)
        with sweep.host_slot(161, lock_dir=tmp_path) as again:
            assert again == 162                            # free again once released
    with sweep.host_slot(161, lock_dir=tmp_path) as after:
        assert after == 161


def test_local_cluster_runs_come_back_and_make_the_table(client, tmp_path):
    assert all(address.startswith('tcp://127.0.0.1:') for address in client.nthreads())
    assert client.scheduler.address.startswith('tcp://127.0.0.1:')
    layout = tmp_path / 'close_pair.yaml'
    (tmp_path / 'barrier').mkdir()
    layout.write_text(f"arena: {{size_mm: [600, 400]}}\nbarrier: {tmp_path / 'barrier'}\n")
    grid = make_grid(['experiment2'], {'close_pair': str(layout)}, [0, 1, 2, 3], tmp_path / 'sw')
    tracker = sweep.Tracker(len(grid), 2, stream=io.StringIO())
    sweep.run_dask(grid, 30, client, tracker, domain_base=161, run_fn=fake_run)

    assert [done(r) for r in grid] == [True, True, True, False]
    assert (tracker.done, tracker.failed, tracker.left) == (3, 1, 0)
    assert grid[3].folder.with_name('s3.failed-1').is_dir()         # set aside, kept
    metrics = [json.loads(next(r.folder.glob('*/report/metrics.json')).read_text())['metrics']
               for r in grid[:3]]
    assert [m['wac_exact_accuracy'] for m in metrics] == [0.1, 0.2, pytest.approx(0.3)]
    assert all(m['turns'] == 30 and m['layout_chars'] == len(layout.read_text())
               for m in metrics)
    assert all(161 <= m['domain'] <= 192 for m in metrics)
    # Two runs that ran at the same time on one host never had one domain id.
    for a in metrics:
        for b in metrics:
            if a is not b and a['started'] < b['ended'] and b['started'] < a['ended']:
                assert a['domain'] != b['domain']
    assert any(a is not b and a['started'] < b['ended'] and b['started'] < a['ended']
               for a in metrics for b in metrics), 'the two workers never ran at once'
    result = yaml.safe_load(next(grid[0].folder.glob('*/experiment.yaml')).read_text())
    assert (result['discovery'], result['peers']) == ('LOCALHOST', '127.0.0.1')
    assert 'sweep.log' in [p.name for p in grid[0].folder.iterdir()]
    assert '--domain-id' in (grid[0].folder / 'sweep.log').read_text()

    rows, _ = sweep.write_tables(grid, tmp_path / 'sw')
    exact = next(r for r in rows if r['metric'] == 'wac_exact_accuracy')
    assert (exact['n'], exact['mean']) == (3, pytest.approx(0.2))
    assert '3 done, 0 running, 1 failed, 0 left' in tracker.stream.getvalue()
