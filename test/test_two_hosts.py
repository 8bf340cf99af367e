# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The graph across two hosts (issue 15): two network namespaces made here, joined by one veth pair.

The bridge runs on host a, the recorder, perception and curiosity on host b; each host has its
own /dev/shm, so that DDS between them crosses the veth as it would cross a LAN, and neither has
a route anywhere else (bench/hosts.py). Discovery is static peers with no multicast route (the
set-up where multicast is blocked, as on most Wi-Fi), with the project's Fast DDS profile. A
short run across the two must record the same turns as the same run on one host. Skipped, with
the reason, where namespaces cannot be made (not root, no iproute2). The loss, outage and
restart runs are `python bench/two_hosts.py` (docs/two_hosts.md).
"""

import json
import os
import signal
import subprocess
import sys
import time

from conftest import bench_module, DOMAIN_ID, ROOT
from curiosity_common import tcp_rto
import pytest

hosts = bench_module('hosts')
TURNS = 20


def test_a_run_across_two_hosts_records_the_one_host_runs_turns(ros_env, tmp_path):
    why = hosts.unavailable()
    if why:
        pytest.skip(f'two hosts cannot be made here: {why}')
    summary = tmp_path / 'two_hosts.json'
    out = subprocess.run([sys.executable, str(ROOT / 'bench' / 'two_hosts.py'), '--turns',
                          str(TURNS), '--setups', 'static_peers', '--conditions', 'clean',
                          '--domain-id', str(DOMAIN_ID), '--json', str(summary),
                          '--keep', str(tmp_path / 'runs'),
                          '--run-timeout', '300'],      # within this call's own time-out
                         env=ros_env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    (row,) = json.loads(summary.read_text())['rows']
    assert (row['recorded'], row['failed'], row['equal'], row['different']) == (
        TURNS, 0, TURNS, 0), out.stdout[-3000:]
    assert row['mb_crossed'] > 1.0, row     # the frames crossed the veth (~0.3 MB a turn)
    left = subprocess.run(['ip', 'netns', 'list'], capture_output=True, text=True).stdout
    assert not set(row['namespaces']) & set(left.split()), f'namespaces left behind: {left}'
    # Each node lowered the minimum TCP retransmission time-out of its connections (tcp_rto).
    try:
        tcp_rto.RtoTuner(tcp_rto.DEFAULT_MS)
    except tcp_rto.Unsupported:
        return
    for node in ('bridge', 'recorder', 'perception', 'curiosity'):
        log = tmp_path / 'runs' / 'static_peers' / 'clean-0' / 'logs' / f'{node}.log'
        assert 'TCP retransmission time-out' in log.read_text(), log.read_text()[-2000:]


@pytest.mark.parametrize('tcp', [False, True])
def test_the_discovery_server_script_starts_a_server(tmp_path, tcp):
    # The wheels' server binary has no library path of its own: the script gives it one.
    log = tmp_path / 'server.log'
    port = str((22000 if tcp else 21000) + DOMAIN_ID)
    with log.open('w') as out:
        server = subprocess.Popen(['bash', str(ROOT / 'ros2_ws' / 'discovery_server.sh'),
                                   *(['--tcp'] if tcp else []), '127.0.0.1', port],
                                  stdout=out, stderr=subprocess.STDOUT,
                                  start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while 'Server is running' not in log.read_text() and server.poll() is None:
            assert time.monotonic() < deadline, log.read_text()
            time.sleep(0.1)
        kind = 'TCPv4' if tcp else 'UDPv4'
        assert f'{kind}:[127.0.0.1]:{port}' in log.read_text(), log.read_text()
    finally:
        os.killpg(server.pid, signal.SIGINT)
        server.wait(timeout=30)
