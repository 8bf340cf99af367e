# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Two hosts: experiment 2 with the bridge on one host and the rest on the other.

    source ros2_ws/setup.bash
    sudo -E python bench/two_hosts.py [--turns 100] [--seed 0] [--setups static_peers,subnet]
        [--conditions clean,loss1,loss5,outage5,outage30,restart] [--repeats 1]
        [--transport default|LARGE_DATA|UDPv4|...] [--profile FILE] [--drop-at ingress|egress]
        [--json FILE] [--keep DIR]

The two hosts are two network namespaces joined by one veth pair (bench/hosts.py: no route
anywhere else, each host its own /dev/shm, so DDS between them crosses the veth as a LAN). Host
a runs the bridge (the laptop by the robot); host b runs the recorder, perception and curiosity
(the desktop). First the same run on one host (this machine's own namespace, localhost
discovery): the reference. Then, for each discovery setup and condition, the run across the
two hosts, compared turn by turn with the reference (bench/kill_resume.py's comparison):

- setups: `static_peers` (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, ROS_STATIC_PEERS the other
  host; no multicast route, as where multicast is blocked), `subnet` (SUBNET, multicast on the
  veth), `discovery_server` (a Fast DDS discovery server on host b, ROS_DISCOVERY_SERVER on both),
  `discovery_server_tcp` (the same over TCP: ROS_DISCOVERY_SERVER=TCPv4:[b]:42100);
- conditions: `clean`; `loss1`, `loss5` (1 % or 5 % of the packets crossing the veth either way
  dropped by nftables); `outage5`, `outage30` (every packet dropped for 5 or 30 s after turn
  30); `restart` (the bridge SIGKILLed after turn 50 and started again 5 s later);
  `outage30_restart` (the 30 s outage, then the bridge restarted 15 s after it). Packets are
  dropped as they arrive (`--drop-at ingress`, the default: a link that loses them, the sender
  learns nothing) or as they leave (`egress`: the sender's own stack sees the failed sends, as
  when its interface drops them).

The nodes lower the minimum TCP retransmission time-out of their sockets themselves
(curiosity_common.tcp_rto; CURIOSITY_TCP_RTO_MIN_MS=0 in this command's environment keeps the
kernel's 200 ms, as before commit ad2db19); `--tcp-rto-min-ms` sets the hosts' sysctl instead.

Prints one line per run: turns recorded, failed, equal to the one-host run, the loop's wall
time (first to last turn) and what the nodes logged of waits and restarts; then the table. Needs
root (namespaces); nft for loss and outages.
"""

import argparse
import importlib.util
import json
import os
import pathlib
import re
import shutil
import signal
import statistics
import sys
import tempfile
import time

from curiosity_bag.bag_reader import RunBag
from curiosity_bringup.experiment_plan import commands, make_plan
from curiosity_common import tcp_rto
from curiosity_common.discovery import LOCAL_PROFILE, WIDE_PROFILE

HERE = pathlib.Path(__file__).resolve().parent


def _load(name):
    # From its file: bench/ on sys.path would shadow packages (bench/perception.py).
    spec = importlib.util.spec_from_file_location(f'cc_bench_{name}', HERE / f'{name}.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


hosts = _load('hosts')
kill_resume = _load('kill_resume')

SETUPS = ('static_peers', 'subnet', 'discovery_server', 'discovery_server_tcp')
CONDITIONS = {'clean': {}, 'loss1': {'loss': 1}, 'loss5': {'loss': 5},
              'outage5': {'outage_s': 5.0}, 'outage30': {'outage_s': 30.0},
              'restart': {'restart_down_s': 5.0},
              # The remedy docs/two_hosts.md gives for a link that stays broken: a new bridge.
              'outage30_restart': {'outage_s': 30.0, 'restart_after_outage_s': 15.0,
                                   'restart_down_s': 5.0}}
OUTAGE_AFTER, RESTART_AFTER = 30, 50
ON_A = ('bridge',)
ON_B = ('recorder', 'perception', 'curiosity')
DS_PORT, DS_TCP_PORT = 11811, 42100
START_TIMEOUT_S = 90.0     # start-up and discovery across the hosts
STAMP = re.compile(r'\[(\d+\.\d+)\] \[curiosity\]: turn (\d+)/')


def host_env(base, pair, host, setup, transport, profile):
    """Return the environment of a process on host for a discovery setup."""
    env = {k: v for k, v in base.items() if k not in (
        'ROS_AUTOMATIC_DISCOVERY_RANGE', 'ROS_STATIC_PEERS', 'ROS_DISCOVERY_SERVER',
        'FASTDDS_BUILTIN_TRANSPORTS', 'ROS_SUPER_CLIENT')}
    if setup == 'static_peers':
        env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS=pair.peer(host))
    elif setup == 'subnet':
        env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='SUBNET')
    elif setup == 'discovery_server':
        env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='SUBNET',
                   ROS_DISCOVERY_SERVER=f"{pair.address['b']}:{DS_PORT}")
    elif setup == 'discovery_server_tcp':
        env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='SUBNET',
                   ROS_DISCOVERY_SERVER=f"TCPv4:[{pair.address['b']}]:{DS_TCP_PORT}")
    if transport != 'default':
        env['FASTDDS_BUILTIN_TRANSPORTS'] = transport
    # The profile setup.bash would export for this setup, unless one is named.
    workspace = HERE.parent / 'ros2_ws'
    env['FASTRTPS_DEFAULT_PROFILES_FILE'] = str(profile or workspace / (
        LOCAL_PROFILE if setup == 'discovery_server' else WIDE_PROFILE))
    return env


class TwoHostGraph(kill_resume.Graph):
    """The run's processes, each on its host."""

    def __init__(self, pair, envs, logs):
        super().__init__(None, logs)
        self.pair, self.envs = pair, envs

    def start_on(self, host, name, argv, log_name=None):
        self.env = self.envs[host]
        return self.start(name, self.pair.argv(host, argv), log_name)


def loop_seconds(log):
    """Return (seconds from the first to the last turn line, turns logged) of a curiosity log."""
    stamps = [float(m.group(1)) for m in STAMP.finditer(log)]
    if len(stamps) < 2:
        return None, len(stamps)
    return stamps[-1] - stamps[0], len(stamps)


def run_once(plan, graph, condition, timeout_s=900.0, hook='ingress'):
    """Run plan on the graph under condition; return what the logs said."""
    planned = dict(commands(plan))
    events = {}
    verbose = ['-p', 'log_every_n_turns:=1', '-p', 'wait_for_turn_subscribers:=1']
    try:
        if 'start_server' in graph.envs:
            server = graph.start_on('b', 'discovery_server', graph.envs['start_server'])
            # The nodes start once it listens, as a user starts it first.
            graph.wait_for('discovery_server', 'Server is running', 30, server)
        for name in ON_A:
            graph.start_on('a', name, planned[name])
        for name in ON_B[:-1]:
            graph.start_on('b', name, planned[name])
        curiosity = graph.start_on('b', 'curiosity', planned['curiosity'] + verbose)
        if not graph.wait_for('curiosity', 'starting the loop', START_TIMEOUT_S, curiosity):
            events.update(curiosity_rc='the nodes never found each other', loop_s=None,
                          turns_logged=0)
            condition, timeout_s = {}, 0.1      # stop at once
        if condition.get('outage_s') or condition.get('restart_down_s'):
            after = OUTAGE_AFTER if condition.get('outage_s') else RESTART_AFTER
            # A turn line, or its failure's (a graph that never got a goal through).
            if graph.wait_for('curiosity', rf'turn {after}(/| failed)', timeout_s, curiosity):
                if condition.get('outage_s'):
                    graph.pair.lose(100, hook)
                    events['outage_at'] = time.time()
                    time.sleep(condition['outage_s'])
                    graph.pair.lose(condition.get('loss', 0), hook)
                    if condition.get('restart_down_s'):
                        time.sleep(condition['restart_after_outage_s'])
                if condition.get('restart_down_s'):
                    graph.kill('bridge')
                    events['bridge_killed_at'] = time.time()
                    time.sleep(condition['restart_down_s'])
                    graph.start_on('a', 'bridge', planned['bridge'], log_name='bridge-again')
        try:
            events['curiosity_rc'] = curiosity.wait(timeout=timeout_s)
            graph.procs.pop('curiosity', None)
        except Exception:  # noqa: B902 - a stuck run is a result too (stop_all ends it)
            events.setdefault('curiosity_rc', 'timed out')
        recorder = graph.procs.get('recorder')
        if recorder is not None:
            try:
                recorder.wait(timeout=1 if 'turns_logged' in events else 60)
                graph.procs.pop('recorder')
            except Exception:  # noqa: B902
                pass
    finally:
        graph.stop_all()
    log = graph.log('curiosity')
    if 'turns_logged' not in events:
        events['loop_s'], events['turns_logged'] = loop_seconds(log)
    events['warnings'] = [line for line in log.splitlines() if '[WARN]' in line
                          or '[ERROR]' in line or 'waiting for' in line][:12]
    return events


def summarise(bag, reference_bag):
    """Return turns recorded, failed and equal to the reference, read from the bags."""
    if not pathlib.Path(bag).exists():
        return {'recorded': 0, 'failed': 0, 'equal': 0}
    turns = RunBag(bag).turns()
    failed = sum(1 for t in turns if int(t.status) != 0)
    comparison = kill_resume.compare(reference_bag, bag)
    return {'recorded': len(turns), 'failed': failed, 'equal': comparison['equal'],
            'different': comparison['different_count'], 'missing': len(comparison['missing'])}


def one_host(args, out, params, base):
    """Run the reference on this host; return (bag, loop seconds)."""
    plan = make_plan(args.preset, args.seed, args.turns, out / 'one_host', params,
                     run_id=f'{args.preset}_s{args.seed}_one_host')
    env = dict(base, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS='127.0.0.1')
    graph = kill_resume.Graph(env, out / 'one_host' / 'logs')
    planned = dict(commands(plan))
    try:
        for name in ('recorder', 'bridge', 'perception'):
            graph.start(name, planned[name])
        curiosity = graph.start('curiosity', planned['curiosity'] + [
            '-p', 'log_every_n_turns:=1', '-p', 'wait_for_turn_subscribers:=1'])
        curiosity.wait(timeout=900)
        graph.procs.pop('curiosity')
        graph.procs['recorder'].wait(timeout=60)
        graph.procs.pop('recorder')
    finally:
        graph.stop_all()
    return plan.bag, loop_seconds(graph.log('curiosity'))[0]


def server_argv(pair, tcp=False):
    """Return the command of a Fast DDS discovery server on host b."""
    script = HERE.parent / 'ros2_ws' / 'discovery_server.sh'
    if tcp:
        return ['bash', str(script), '--tcp', pair.address['b'], str(DS_TCP_PORT)]
    return ['bash', str(script), pair.address['b'], str(DS_PORT)]


def main(argv=None):
    """Run the reference, then every setup x condition x repeat; print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('--preset', default='experiment2')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--turns', type=int, default=100)
    parser.add_argument('--setups', default='static_peers,subnet')
    parser.add_argument('--conditions', default=','.join(CONDITIONS))
    parser.add_argument('--repeats', type=int, default=1)
    parser.add_argument('--transport', default='default',
                        help="FASTDDS_BUILTIN_TRANSPORTS on both hosts ('default': unset)")
    parser.add_argument('--profile', default='',
                        help="Fast DDS profile file on both hosts (default: setup.bash's)")
    parser.add_argument('--drop-at', choices=('ingress', 'egress'), default='ingress',
                        help='where nftables drops lost packets (default: as they arrive)')
    parser.add_argument('--tcp-rto-min-ms', type=float, default=None,
                        help="both hosts' minimum TCP retransmission time-out, the sysctl "
                             "(default: the kernel's, 200 ms); the nodes set their own sockets' "
                             'unless CURIOSITY_TCP_RTO_MIN_MS=0')
    parser.add_argument('--domain-id', type=int, default=None)
    parser.add_argument('--run-timeout', type=float, default=900.0,
                        help='seconds a run may take before it is stopped (default 900)')
    parser.add_argument('--keep', default='')
    parser.add_argument('--json', default='')
    args = parser.parse_args(argv)
    why = hosts.unavailable()
    conditions = args.conditions.split(',')
    if not why and any(CONDITIONS[c] for c in conditions):
        why = hosts.loss_unavailable()
    if why:
        print(f'two hosts cannot be made here: {why}')
        return 2
    domain = args.domain_id if args.domain_id is not None else 150 + os.getpid() % 40
    base = dict(os.environ, ROS_DOMAIN_ID=str(domain), PYTHONUNBUFFERED='1')
    out = pathlib.Path(args.keep) if args.keep else pathlib.Path(tempfile.mkdtemp(
        prefix='two-hosts-'))
    params = kill_resume._params_file(args.preset)
    rows = []
    try:
        reference, reference_s = one_host(args, out, params, base)
        print(f'one host: {args.turns} turns, loop {reference_s:.2f} s (reference)', flush=True)
        for setup in args.setups.split(','):
            for name in conditions:
                for repeat in range(args.repeats):
                    row = run_setup(args, out, params, base, setup, name, repeat, reference)
                    row['vs_one_host'] = (round(row['loop_s'] / reference_s, 2)
                                          if row.get('loop_s') else None)
                    rows.append(row)
                    print(json.dumps({k: v for k, v in row.items() if k != 'warnings'}),
                          flush=True)
                    for line in row['warnings'][:3]:
                        print('   ', line[:200])
    finally:
        if not args.keep:
            shutil.rmtree(out, ignore_errors=True)
    print_table(rows, reference_s, args)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(
            {'one_host_s': reference_s, 'rows': rows}, indent=1) + '\n')
    return 0


def run_setup(args, out, params, base, setup, name, repeat, reference):
    """Run one setup under one condition across a new pair of hosts; return its row."""
    condition = CONDITIONS[name]
    folder = out / setup / f'{name}-{repeat}'
    plan = make_plan(args.preset, args.seed, args.turns, folder, params,
                     run_id=f'{args.preset}_s{args.seed}_{setup}_{name}_{repeat}')
    with hosts.HostPair(multicast=setup != 'static_peers',
                        tcp_rto_min_ms=args.tcp_rto_min_ms) as pair:
        envs = {host: host_env(base, pair, host, setup, args.transport, args.profile)
                for host in 'ab'}
        if setup.startswith('discovery_server'):
            envs['start_server'] = server_argv(pair, tcp=setup.endswith('_tcp'))
        pair.lose(condition.get('loss', 0), args.drop_at)
        before = pair.bytes_crossed()
        started = time.monotonic()
        events = run_once(plan, TwoHostGraph(pair, envs, folder / 'logs'), condition,
                          args.run_timeout, args.drop_at)
        after = pair.bytes_crossed()
    row = {'setup': setup, 'condition': name, 'repeat': repeat,
           'wall_s': round(time.monotonic() - started, 1),
           'loop_s': round(events['loop_s'], 2) if events['loop_s'] else None,
           'mb_crossed': round(sum(after.values()) - sum(before.values())) / 1e6}
    row.update(summarise(plan.bag, reference))
    row['warnings'] = events['warnings']
    row['curiosity_rc'] = events['curiosity_rc']
    row['namespaces'] = sorted(pair.names.values())
    return row


def print_table(rows, reference_s, args):
    """Print the Markdown table: medians over the repeats."""
    print()
    print(f'{args.turns} turns of {args.preset}, seed {args.seed}; one host: loop '
          f'{reference_s:.2f} s; transport {args.transport}; packets dropped at {args.drop_at}'
          + (f'; TCP minimum RTO {args.tcp_rto_min_ms:g} ms' if args.tcp_rto_min_ms else '')
          + f"; {tcp_rto.VARIABLE}={os.environ.get(tcp_rto.VARIABLE, '<unset>')}"
          + (f', profile {args.profile}' if args.profile else ''))
    print('| setup | condition | runs | recorded | failed | equal to one host | loop s (median) '
          '| x one host | x clean link |')
    print('|---|---|---|---|---|---|---|---|---|')
    keys, clean = [], {}
    for row in rows:
        if row['condition'] == 'clean' and row.get('loop_s'):
            clean.setdefault(row['setup'], []).append(row['loop_s'])
    clean = {setup: statistics.median(loops) for setup, loops in clean.items()}
    for row in rows:
        if (row['setup'], row['condition']) not in keys:
            keys.append((row['setup'], row['condition']))
    for setup, name in keys:
        group = [r for r in rows if r['setup'] == setup and r['condition'] == name
                 and 'skipped' not in r]
        if not group:
            print(f'| {setup} | {name} | 0 | skipped | | | | | |')
            continue
        loops = [r['loop_s'] for r in group if r.get('loop_s')]
        median = statistics.median(loops) if loops else None
        vs_clean = (f'{median / clean[setup]:.2f}' if median and setup in clean
                    and name != 'clean' else '-')
        print(f'| {setup} | {name} | {len(group)} | '
              f"{'/'.join(str(r['recorded']) for r in group)} | "
              f"{'/'.join(str(r['failed']) for r in group)} | "
              f"{'/'.join(str(r['equal']) for r in group)} | "
              f"{f'{median:.2f}' if median else '-'} | "
              f"{f'{median / reference_s:.2f}' if median else '-'} | {vs_clean} |")


if __name__ == '__main__':
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    sys.exit(main())
