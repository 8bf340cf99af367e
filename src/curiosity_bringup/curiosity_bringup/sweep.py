# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 run curiosity_bringup sweep --presets P,Q --seeds 0-4 --arenas all --turns 300 --out DIR`.

Runs presets x arenas x seeds (curiosity_bringup.sweep_plan), each run an experiment process
of its own on a ROS_DOMAIN_ID of its own, skips the runs that are done already (run the same
command again to resume), then writes the table of every metric with its 95 % interval over
seeds (curiosity_bringup.sweep_table): DIR/table.csv, DIR/table.md, DIR/table.png.

Where the runs go:
- `--jobs N` (default 1): N runs at once on this machine, as subprocesses; run i of the N
  slots gets ROS_DOMAIN_ID base + i; each run's output goes to its folder's sweep.log.
- `--local-cluster N`: a Dask LocalCluster of N worker processes bound to 127.0.0.1.
- `--scheduler tcp://HOST:PORT`: an existing Dask scheduler (SSH, SLURM via dask-jobqueue,
  ...); its workers must run inside `source ros2_ws/setup.bash` of the same project.
On Dask each task runs the experiment in a temporary folder on its worker (localhost discovery,
a domain id from its host's free slots), packs the run folder as tar bytes and returns it; the
bags and metrics are unpacked here, under DIR/runs/, and the table is made here.
"""

import argparse
import contextlib
import io
import os
import pathlib
import shutil
import signal
import socket
import subprocess
import sys
import tarfile
import tempfile
import time

from curiosity_bringup.experiment_plan import shipped_layouts
from curiosity_bringup.sweep_plan import (check_concurrency, clock, DOMAIN_BASE, done,
                                          eta_s, experiment_argv, LOG_FILE, make_grid,
                                          metrics_path, parse_presets, parse_seeds,
                                          progress_line, resolve_arenas, set_aside,
                                          slot_count)
from curiosity_bringup.sweep_table import make_table, write_csv, write_markdown, write_plot
import yaml

STOP_TIMEOUT_S = 30.0       # SIGINT -> SIGTERM (the runner stops its nodes, writes its bag)
KILL_TIMEOUT_S = 10.0       # SIGTERM -> SIGKILL
PROGRESS_EVERY_S = 30.0     # a progress line at least this often
POLL_S = 0.5
LOCAL_ENV = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'ROS_STATIC_PEERS': '127.0.0.1',
             'PYTHONUNBUFFERED': '1'}


class Interrupted(Exception):
    """Ctrl-C (or SIGTERM) during the sweep."""


# --- the runs' bookkeeping and progress ------------------------------------------------------

class Tracker:
    """Counts runs done / running / failed / left and prints the progress line."""

    def __init__(self, total, concurrency, stream=sys.stdout):
        self.total, self.concurrency, self.stream = total, concurrency, stream
        self.started_at = time.monotonic()
        self.running = {}               # label -> start time
        self.durations, self.done, self.failed = [], 0, 0
        self.records = []               # per finished run: what the sweep.yaml says
        self._printed = 0.0

    @property
    def left(self):
        """Return how many runs have not started yet."""
        return self.total - self.done - self.failed - len(self.running)

    def start(self, label):
        """Count a run as running."""
        self.running[label] = time.monotonic()

    def finish(self, run, ok, seconds=None, **details):
        """Count a run as done or failed (seconds: how long it ran)."""
        started = self.running.pop(run.label, None)
        if seconds is None:
            seconds = time.monotonic() - started if started is not None else 0.0
        if ok:
            self.done += 1
            self.durations.append(seconds)
        else:
            self.failed += 1
        self.records.append(dict(run=run.label, status='done' if ok else 'failed',
                                 seconds=round(seconds, 2), **details))
        self.show(force=True)

    def line(self):
        """Return the progress line."""
        now = time.monotonic()
        eta = eta_s(self.durations, [now - t for t in self.running.values()], self.left,
                    self.concurrency)
        return progress_line(self.done, len(self.running), self.failed, self.left,
                             now - self.started_at, eta)

    def show(self, force=False):
        """Print the progress line (on a change, or every PROGRESS_EVERY_S)."""
        if force or time.monotonic() - self._printed > PROGRESS_EVERY_S:
            self._printed = time.monotonic()
            self.stream.write(self.line() + '\n')
            self.stream.flush()


def _tail(path, lines=8):
    try:
        return '\n'.join(pathlib.Path(path).read_text(errors='replace').splitlines()[-lines:])
    except OSError:
        return ''


def _failed(run, tracker, reason):
    """Set a failed run's folder aside and say where its log is."""
    aside = set_aside(run.folder)
    where = f'; its folder is now {aside}' if aside else ''
    print(f'sweep: run {run.label} failed: {reason}{where}', flush=True)
    if aside and (aside / LOG_FILE).is_file():
        print('  ' + _tail(aside / LOG_FILE).replace('\n', '\n  '), flush=True)
    return aside


# --- local: N subprocesses -------------------------------------------------------------------

class _Signals:
    """Turns SIGINT / SIGTERM into a flag while the sweep runs (restored afterwards)."""

    def __init__(self):
        self.count = 0
        self._old = {}

    def __enter__(self):
        for signum in (signal.SIGINT, signal.SIGTERM):
            self._old[signum] = signal.signal(signum, self._on)
        return self

    def __exit__(self, *exc):
        for signum, handler in self._old.items():
            signal.signal(signum, handler)

    def _on(self, signum, frame):
        self.count += 1
        if self.count == 1:
            print('\nsweep: stopping the runs (Ctrl-C again to stop them at once) ...',
                  file=sys.stderr, flush=True)


def stop_processes(procs, first=signal.SIGINT, timeout=STOP_TIMEOUT_S):
    """Stop the given Popen objects by pid: `first` (SIGINT), then SIGTERM, then SIGKILL."""
    for signum, wait in ((first, timeout), (signal.SIGTERM, KILL_TIMEOUT_S),
                         (signal.SIGKILL, KILL_TIMEOUT_S)):
        alive = [p for p in procs if p.poll() is None]
        for proc in alive:
            with contextlib.suppress(ProcessLookupError):
                os.kill(proc.pid, signum)
        deadline = time.monotonic() + wait
        for proc in alive:
            with contextlib.suppress(subprocess.TimeoutExpired):
                proc.wait(max(0.0, deadline - time.monotonic()))
        if all(p.poll() is not None for p in procs):
            return


def run_local(runs, turns, jobs, domain_base, tracker, extra=()):
    """
    Run the runs, `jobs` at once, each on the lowest ROS_DOMAIN_ID from domain_base held free.

    A run holds its domain's host_slot lock while it goes, as a Dask task does, so two sweeps on
    one host (two `make test` side by side) never put two runs on one domain.
    """
    queue, active = list(runs), {}          # slot -> (run, Popen, log file, start, lease)
    leases = contextlib.ExitStack()
    with _Signals() as signals, leases:
        try:
            while queue or active:
                if signals.count:
                    raise Interrupted()
                for slot in [s for s in range(jobs) if s not in active]:
                    if not queue:
                        break
                    run = queue.pop(0)
                    lease = contextlib.ExitStack()
                    domain = lease.enter_context(host_slot(domain_base))
                    leases.callback(lease.close)    # released at the end whatever happens
                    run.folder.mkdir(parents=True, exist_ok=True)
                    argv = experiment_argv(run, turns, domain, extra=extra)
                    log = open(run.folder / LOG_FILE, 'wb')
                    log.write(('$ ' + ' '.join(argv) + '\n').encode())
                    log.flush()
                    # A session of its own: the terminal's Ctrl-C reaches the sweep only, which
                    # then stops each run in order (the runner stops its nodes, closes its bag).
                    proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                                            stdin=subprocess.DEVNULL, start_new_session=True,
                                            env=dict(os.environ, ROS_DOMAIN_ID=str(domain),
                                                     **LOCAL_ENV))
                    active[slot] = (run, proc, log, time.monotonic(), (lease, domain))
                    tracker.start(run.label)
                    tracker.show(force=True)
                for slot, (run, proc, log, start, (lease, domain)) in list(active.items()):
                    code = proc.poll()
                    if code is None:
                        continue
                    log.close()
                    lease.close()
                    del active[slot]
                    seconds = time.monotonic() - start
                    ok = code == 0 and done(run)
                    details = {'exit_code': code, 'domain_id': domain}
                    if not ok:
                        details['set_aside'] = str(_failed(run, tracker, f'exit code {code}'
                                                           + ('' if code else ', no report')))
                    tracker.finish(run, ok, seconds, **details)
                tracker.show()
                time.sleep(POLL_S)
        except Interrupted:
            procs = [proc for _, proc, _, _, _ in active.values()]
            print(f'sweep: stopping {len(procs)} run(s): pids '
                  + ', '.join(str(p.pid) for p in procs), file=sys.stderr, flush=True)
            stop_processes(procs, signal.SIGTERM if signals.count > 1 else signal.SIGINT)
            for run, proc, log, _, _ in active.values():
                log.close()
                _failed(run, tracker, 'interrupted')
            raise


# --- Dask: a task per run, its folder back as tar bytes ---------------------------------------

def pack(folder):
    """Return the contents of a folder as (gzip) tar bytes, paths relative to it."""
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode='w:gz', compresslevel=1) as tar:
        for path in sorted(pathlib.Path(folder).iterdir()):
            tar.add(path, arcname=path.name)
    return buffer.getvalue()


def unpack(data, folder):
    """Unpack pack()'s bytes into folder (made if needed); refuses paths that leave it."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=io.BytesIO(data), mode='r:*') as tar:
        tar.extractall(folder, filter='data')
    return folder


@contextlib.contextmanager
def host_slot(base=DOMAIN_BASE, wait_s=3600.0, lock_dir=None):
    """
    Hold the lowest free domain slot of this host; yield its ROS_DOMAIN_ID (base + slot).

    A slot is an flock()ed file per domain id in the host's temporary folder, so tasks of any
    worker, thread or sweep on one host never share a domain id while both run; the lock goes
    with the holder (also when it dies).
    """
    import fcntl
    folder = pathlib.Path(lock_dir or tempfile.gettempdir())
    deadline = time.monotonic() + wait_s
    while True:
        for slot in range(slot_count(base)):
            stream = open(folder / f'curiosity-sweep-domain-{base + slot}.lock', 'a')
            try:
                fcntl.flock(stream, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                stream.close()
                continue
            try:
                yield base + slot
            finally:
                fcntl.flock(stream, fcntl.LOCK_UN)
                stream.close()
            return
        if time.monotonic() > deadline:
            raise RuntimeError(f'no free ROS_DOMAIN_ID on {socket.gethostname()} from {base} '
                               f'in {wait_s:.0f} s')
        time.sleep(1.0)


def run_process(argv, env, log_path, should_stop):
    """Run argv with its output to log_path; SIGINT it when should_stop(); return its code."""
    with open(log_path, 'ab') as log:
        log.write(('$ ' + ' '.join(argv) + '\n').encode())
        log.flush()
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=env,
                                stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            while proc.poll() is None:
                if should_stop():
                    stop_processes([proc])
                    break
                time.sleep(POLL_S)
        finally:
            if proc.poll() is None:
                stop_processes([proc], signal.SIGTERM)
    return proc.returncode


def _stop_event(name):
    """Return should_stop() for a task: whether the client set the Dask Event `name`."""
    if not name:
        return lambda: False
    from distributed import Event
    event, state = Event(name), {'last': 0.0, 'set': False}

    def should_stop():
        # One scheduler round trip a second per task at most.
        if not state['set'] and time.monotonic() - state['last'] > 1.0:
            state['last'] = time.monotonic()
            with contextlib.suppress(Exception):
                state['set'] = event.is_set()
        return state['set']
    return should_stop


def run_task(spec, run_fn=run_process):
    """
    Run one experiment on a Dask worker; return dict(key, code, seconds, host, domain_id, tar).

    spec: dict(arena, preset, seed, turns, layout_text ('' = the paper's default), domain_base,
    extra, stop_event). The run happens in a temporary folder with localhost discovery and a
    domain id of this host's own; the folder comes back packed (tar bytes) and is deleted here.
    run_fn(argv, env, log_path, should_stop) -> exit code runs the command (tests give a fake).
    """
    from curiosity_bringup.sweep_plan import Run
    started = time.monotonic()
    work = pathlib.Path(tempfile.mkdtemp(prefix='curiosity-sweep-'))
    try:
        out = work / 'run'
        out.mkdir()
        layout = ''
        if spec.get('layout_text'):
            # The layout travels as text: the worker's machine need not hold the file.
            layout = work / f"{spec['arena']}.yaml"
            layout.write_text(spec['layout_text'])
        run = Run(spec['arena'], spec['preset'], int(spec['seed']), str(layout), out)
        with host_slot(spec.get('domain_base', DOMAIN_BASE)) as domain:
            argv = experiment_argv(run, spec['turns'], domain, layout=str(layout),
                                   extra=spec.get('extra', ()))
            env = dict(os.environ, ROS_DOMAIN_ID=str(domain), **LOCAL_ENV)
            should_stop = _stop_event(spec.get('stop_event'))
            try:
                if should_stop():         # the sweep was stopped while this task waited
                    (out / LOG_FILE).write_text('sweep: stopped before the run started\n')
                    code = 130
                else:
                    code = run_fn(argv, env, out / LOG_FILE, should_stop)
            except OSError as error:      # e.g. no `ros2` on the worker's PATH
                (out / LOG_FILE).write_text(f'sweep: could not start {argv[0]}: {error}\n')
                code = 127
        return {'key': (spec['arena'], spec['preset'], int(spec['seed'])), 'code': code,
                'seconds': time.monotonic() - started, 'host': socket.gethostname(),
                'domain_id': domain, 'tar': pack(out)}
    finally:
        shutil.rmtree(work, ignore_errors=True)


def local_cluster(workers):
    """Return a Dask LocalCluster of `workers` processes (one thread each) on 127.0.0.1."""
    from distributed import LocalCluster
    # The dashboard too on the loopback, on a free port (two sweeps at once do not clash).
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                        host='127.0.0.1', dashboard_address='127.0.0.1:0')


def run_dask(runs, turns, client, tracker, domain_base=DOMAIN_BASE, extra=(),
             run_fn=run_process):
    """Run the runs as Dask tasks on `client`; unpack each run's folder here as it comes back."""
    from distributed import as_completed, Event
    token = f'{os.getpid()}-{time.time_ns()}'
    stop = Event(f'curiosity-sweep-stop-{token}', client=client)
    by_future = {}
    for run in runs:
        spec = {'arena': run.arena, 'preset': run.preset, 'seed': run.seed, 'turns': turns,
                # The layout travels as text: the worker's machine need not hold the file.
                'layout_text': pathlib.Path(run.layout).read_text() if run.layout else '',
                'domain_base': domain_base, 'extra': list(extra), 'stop_event': stop.name}
        # pure=False: a task per run even when two specs look alike; retries=0: a failed run is
        # reported, not run again behind the user's back.
        future = client.submit(run_task, spec, run_fn, key=f'sweep-{run.label}-{token}',
                               pure=False, retries=0)
        by_future[future] = run
    pending = set(by_future)
    completed = as_completed(list(by_future), with_results=False)
    with _Signals() as signals:
        try:
            while pending:
                if signals.count:
                    raise Interrupted()
                # Which tasks run is the scheduler's business: count as many as it has threads,
                # in the order they were submitted.
                threads = max(1, sum(client.nthreads().values()))
                tracker.concurrency = threads
                for future, run in by_future.items():
                    if future in pending and run.label not in tracker.running \
                            and len(tracker.running) < threads:
                        tracker.start(run.label)
                for future in (completed.next_batch(block=False) if completed.has_ready()
                               else []):
                    pending.discard(future)
                    _collect(future, by_future[future], tracker)
                tracker.show()
                time.sleep(POLL_S)
        except Interrupted:
            print(f'sweep: stopping {len(pending)} Dask task(s)', file=sys.stderr, flush=True)
            stop.set()
            for future in pending:
                with contextlib.suppress(Exception):
                    future.result(timeout=STOP_TIMEOUT_S + KILL_TIMEOUT_S)
            client.cancel(list(pending))
            for future in pending:
                set_aside(by_future[future].folder)
            raise


def _collect(future, run, tracker):
    """Unpack a finished task's run folder; count the run done or failed."""
    if run.label not in tracker.running:
        tracker.start(run.label)
    try:
        result = future.result()
    except Exception as error:          # the task itself failed (worker lost, bad env, ...)
        run.folder.mkdir(parents=True, exist_ok=True)
        (run.folder / LOG_FILE).write_text(f'sweep: the Dask task failed: {error!r}\n')
        aside = _failed(run, tracker, f'the Dask task failed: {error!r}')
        tracker.finish(run, False, set_aside=str(aside))
        return
    set_aside(run.folder)           # a leftover of an earlier try (it was not done)
    unpack(result['tar'], run.folder)
    ok = result['code'] == 0 and done(run)
    details = {'exit_code': result['code'], 'host': result['host'],
               'domain_id': result['domain_id']}
    if not ok:
        details['set_aside'] = str(_failed(run, tracker, f"exit code {result['code']} on "
                                           f"{result['host']}"))
    tracker.finish(run, ok, result['seconds'], **details)


# --- the table -------------------------------------------------------------------------------

def read_records(runs):
    """Return [(arena, preset, seed, metrics)] of the done runs among `runs`."""
    import json
    records = []
    for run in runs:
        path = metrics_path(run)
        if path is None:
            continue
        try:
            metrics = json.loads(path.read_text()).get('metrics', {})
        except (OSError, ValueError, AttributeError) as error:
            print(f'sweep: {path} is unreadable ({error}); run {run.label} left out',
                  file=sys.stderr)
            continue
        records.append((run.arena, run.preset, run.seed, metrics))
    return records


def write_tables(runs, out, title='Sweep'):
    """Write OUT/table.csv, table.md, table.png from the done runs; return (rows, paths)."""
    out = pathlib.Path(out)
    rows = make_table(read_records(runs))
    paths = [write_csv(rows, out / 'table.csv'), write_markdown(rows, out / 'table.md', title)]
    plot = write_plot(rows, out / 'table.png')
    return rows, paths + ([plot] if plot else [])


# --- the command -----------------------------------------------------------------------------

def _parser():
    parser = argparse.ArgumentParser(
        prog='sweep', description='Run presets x arenas x seeds (resumable), then one table of '
        'every metric with its 95 % confidence interval over seeds, and a plot.')
    parser.add_argument('--presets', default='experiment2',
                        help='comma-separated presets (default experiment2)')
    parser.add_argument('--seeds', default='0-4', help="seeds: '0-4', '0,3,7' (default 0-4)")
    parser.add_argument('--arenas', default='paper_arena',
                        help="'all' (every shipped arena), shipped names or layout files, "
                        'comma-separated (default paper_arena)')
    parser.add_argument('--turns', type=int, default=300, help='turns per run (default 300)')
    parser.add_argument('--out', required=True, help='the sweep folder (e.g. sweeps/NAME)')
    where = parser.add_mutually_exclusive_group()
    where.add_argument('--jobs', type=int, default=None,
                       help='runs at once on this machine (default 1; at most 32)')
    where.add_argument('--local-cluster', type=int, default=None, metavar='N',
                       help='a Dask LocalCluster of N workers on 127.0.0.1')
    where.add_argument('--scheduler', default=None, metavar='ADDRESS',
                       help='an existing Dask scheduler, e.g. tcp://10.0.0.5:8786')
    parser.add_argument('--domain-base', type=int, default=DOMAIN_BASE,
                        help=f'first ROS_DOMAIN_ID of the runs (default {DOMAIN_BASE}); '
                        'slot k uses base + k')
    parser.add_argument('--stall-timeout', type=float, default=None,
                        help='passed on to each experiment (its default otherwise)')
    parser.add_argument('--dry-run', action='store_true',
                        help='print the runs and which are done; run nothing')
    return parser


def main(argv=None):
    """Run the sweep; exit 0 when every run is done, 1 when some failed, 130 on Ctrl-C."""
    args = _parser().parse_args(sys.argv[1:] if argv is None else argv)
    from curiosity_core.presets import PRESET_NAMES
    try:
        presets = parse_presets(args.presets, PRESET_NAMES)
        seeds = parse_seeds(args.seeds)
        shipped = shipped_layouts()
        arenas = resolve_arenas(args.arenas, shipped)
        if args.turns < 1:
            raise ValueError(f'turns must be >= 1 (got {args.turns})')
        jobs = args.jobs or 1
        check_concurrency(jobs, args.domain_base)
        if args.local_cluster is not None:
            check_concurrency(args.local_cluster, args.domain_base)
    except ValueError as error:
        print(f'sweep: {error}', file=sys.stderr)
        return 2
    out = pathlib.Path(args.out)
    grid = make_grid(presets, arenas, seeds, out)
    todo = [r for r in grid if not done(r)]
    extra = ['--stall-timeout', str(args.stall_timeout)] if args.stall_timeout else []
    print(f'sweep: {len(grid)} runs ({len(presets)} presets x {len(arenas)} arenas x '
          f'{len(seeds)} seeds, {args.turns} turns) in {out}/runs; {len(grid) - len(todo)} done '
          f'already, {len(todo)} to run', flush=True)
    if args.dry_run:
        for run in grid:
            print(f"  {'done' if done(run) else 'todo'}  {run.label}  {run.folder}")
        return 0
    out.mkdir(parents=True, exist_ok=True)
    for run in todo:
        aside = set_aside(run.folder)       # a run that did not finish: kept, not reused
        if aside:
            print(f'sweep: {run.label} did not finish before; its folder is now {aside}')
    code, client, cluster = 0, None, None
    tracker = Tracker(len(todo), jobs)
    try:
        if todo and (args.local_cluster or args.scheduler):
            from distributed import Client
            if args.local_cluster:
                cluster = local_cluster(args.local_cluster)
                client = Client(cluster)
            else:
                client = Client(args.scheduler)
            print(f'sweep: Dask scheduler {client.scheduler.address}, '
                  f'{sum(client.nthreads().values())} worker thread(s)', flush=True)
            run_dask(todo, args.turns, client, tracker, args.domain_base, extra)
        elif todo:
            run_local(todo, args.turns, jobs, args.domain_base, tracker, extra)
    except Interrupted:
        code = 130
    except OSError as error:
        print(f'sweep: {error}', file=sys.stderr)
        code = 1
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    _write_state(out, args, grid, tracker)
    rows, paths = write_tables(grid, out, title=f'Sweep {out.name}')
    finished = sum(done(r) for r in grid)
    print(f'sweep: {finished}/{len(grid)} runs done, {tracker.failed} failed in this sweep; '
          f'{clock(time.monotonic() - tracker.started_at)}')
    print((out / 'table.md').read_text())
    print('sweep: ' + ', '.join(str(p) for p in paths))
    if code:
        return code
    return 0 if finished == len(grid) else 1


def _write_state(out, args, grid, tracker):
    """Write OUT/sweep.yaml: the command's options, each run's state, this sweep's runs."""
    state = {'options': dict(vars(args)),
             'runs': {r.label: ('done' if done(r) else 'not done') for r in grid},
             'this_sweep': tracker.records}
    (pathlib.Path(out) / 'sweep.yaml').write_text(yaml.safe_dump(state, sort_keys=False))


if __name__ == '__main__':
    sys.exit(main())
