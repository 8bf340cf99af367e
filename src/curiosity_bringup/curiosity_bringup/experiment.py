# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 run curiosity_bringup experiment --preset NAME --turns N --seed S [--out bags/] [--all]`.

Starts the node graph of a run (curiosity_bringup.experiment_plan), each node its own process
with its log in the run folder, on a ROS_DOMAIN_ID of its own with discovery kept on this host;
shows the progress from /curiosity/turn; after the last turn asks /grounding/evaluate (when the
wac node serves it); stops every process it started by pid (SIGINT, then SIGTERM and SIGKILL
after a time-out), also on Ctrl-C; then writes the report from the bag and prints where it is.
The curiosity node exits 0 by itself after its last turn (taken as the run's end, not a
failure) and runs without its line per turn (log_every_n_turns 0); the recorder runs with
close_at_run_end false, so that the evaluation asked after the turns reaches the bag.
`--all` runs the paper's four presets in a row and writes their comparison; `--layout` picks the
arena (a file or a shipped name); `--set NODE.NAME=VALUE` sets one node's parameter.
"""

import argparse
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

from curiosity_bringup.experiment_plan import (Checkpoints, commands, default_domain_id,
                                               DOMAIN_BASE, DOMAIN_SPAN, make_plan,
                                               parse_overrides, RECORDERS, unique_run_id)
from curiosity_common.discovery import LOCAL_SETTINGS, this_host_only, WIDE_SETTINGS
from curiosity_common.status import STATUS_OK
from curiosity_common.topics import EVALUATE_SERVICE, TURN_TOPIC
from curiosity_core.presets import PAPER_PRESET_NAMES, PRESET_NAMES
import yaml

STOP_TIMEOUT_S = 10.0       # SIGINT -> SIGTERM
KILL_TIMEOUT_S = 3.0        # SIGTERM -> SIGKILL
SUBSCRIBER_TIMEOUT_S = 30.0
EVALUATE_TIMEOUT_S = 30.0
# The curiosity node exits 0 by itself after its last turn, once its subscribers (this runner's
# too) acknowledged every turn: the last ones may still wait in this runner's queue.
LAST_TURNS_TIMEOUT_S = 10.0


class Interrupted(Exception):
    """Ctrl-C (or SIGTERM) during a run."""


class Processes:
    """The processes of one run, by name; each in a session of its own, stopped by pid."""

    def __init__(self, env, logs):
        self.env, self.logs = env, pathlib.Path(logs)
        self.procs, self.codes, self.argv = {}, {}, {}

    def start(self, name, argv):
        """Start argv with stdout and stderr to logs/<name>.log; return its pid."""
        log = open(self.logs / f'{name}.log', 'wb')
        # A session of its own: the terminal's Ctrl-C reaches this runner only, which then
        # stops the graph in order (curiosity first, the recorder after the evaluation).
        proc = subprocess.Popen(argv, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
        log.close()
        self.procs[name], self.argv[name] = proc, argv
        return proc.pid

    def cpu(self):
        """Return {name: CPU seconds so far} of the running processes."""
        return {n: cpu_seconds(p.pid) for n, p in self.procs.items() if p.poll() is None}

    def exited(self):
        """Return {name: exit code} of the processes that ended on their own."""
        return {n: p.returncode for n, p in self.procs.items()
                if n not in self.codes and p.poll() is not None}

    def stop(self, names=None, timeout=STOP_TIMEOUT_S):
        """Stop the named processes (default all): SIGINT, then SIGTERM, then SIGKILL."""
        names = [n for n in (names or list(self.procs)) if n not in self.codes]
        for signum, wait in ((signal.SIGINT, timeout), (signal.SIGTERM, KILL_TIMEOUT_S),
                             (signal.SIGKILL, KILL_TIMEOUT_S)):
            alive = [n for n in names if self.procs[n].poll() is None]
            for name in alive:
                try:
                    os.kill(self.procs[name].pid, signum)
                except ProcessLookupError:
                    pass
            deadline = time.monotonic() + wait
            for name in alive:
                try:
                    self.procs[name].wait(max(0.0, deadline - time.monotonic()))
                except subprocess.TimeoutExpired:
                    pass
            if all(self.procs[n].poll() is not None for n in names):
                break
        for name in names:
            self.codes[name] = self.procs[name].poll()
        return {n: self.codes[n] for n in names}

    def kill_all(self):
        """SIGKILL every process still running (a second Ctrl-C)."""
        for proc in self.procs.values():
            if proc.poll() is None:
                proc.kill()
        for name, proc in self.procs.items():
            self.codes.setdefault(name, proc.wait())


def cpu_seconds(pid):
    """Return the user + system CPU seconds a live process used so far (None when gone)."""
    try:
        fields = pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    except (OSError, IndexError):
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def tail(path, lines=15):
    """Return the last lines of a log file."""
    try:
        return '\n'.join(pathlib.Path(path).read_text(errors='replace').splitlines()[-lines:])
    except OSError:
        return ''


def find_bag(plan):
    """Return the run's bag folder, out/<run-id> (its id was decided here), or None."""
    return plan.bag if (plan.bag / 'metadata.yaml').is_file() else None


class Progress:
    """One status line: turn, categories, turns per second; a line per 10 % off a terminal."""

    def __init__(self, label, turns, stream=sys.stdout):
        self.label, self.turns, self.stream = label, turns, stream
        self.tty = stream.isatty()
        self.first = self.count = self.categories = self.failed = 0
        self.last_index, self._printed = -1, time.monotonic()
        self._step = max(1, min(turns // 10, 50))

    def on_turn(self, turn):
        """Count one Turn message."""
        if self.count == 0:
            self.first = time.monotonic()
        self.count += 1
        self.last_index = max(self.last_index, turn.index)
        self.categories = turn.region_count
        self.failed += turn.status != STATUS_OK
        now = time.monotonic()
        if not self.tty and ((turn.index + 1) % self._step == 0 or turn.index + 1 == self.turns
                             or now - self._printed > 5.0):
            self._printed = now
            self.stream.write(self.line() + '\n')
            self.stream.flush()

    def rate(self):
        """Return turns per second since the first turn."""
        span = time.monotonic() - self.first
        return (self.count - 1) / span if self.count > 1 and span > 0 else 0.0

    def line(self):
        """Return the status text."""
        return (f'[{self.label}] turn {self.last_index + 1}/{self.turns} | {self.categories} '
                'categories'
                f' | {self.rate():.1f} turns/s | {self.failed} failed')

    def tick(self, waiting=''):
        """Redraw the status line (terminal only, at most 5 times a second)."""
        now = time.monotonic()
        if self.tty and now - self._printed > 0.2:
            self._printed = now
            text = waiting if waiting and not self.count else self.line()
            self.stream.write('\r\033[K' + text)
            self.stream.flush()

    def end(self):
        """End the status line."""
        if self.tty:
            self.stream.write('\r\033[K' + self.line() + '\n')
            self.stream.flush()


def free_domain_id(first, span=DOMAIN_SPAN, listen_s=1.2):
    """
    Return the first ROS_DOMAIN_ID from `first` on (wrapping in the run range) with no node.

    Two runs on one domain would drive each other's robots (a goal answered by the other
    run's bridge changes this run's turns), so the runner listens on each candidate first.
    """
    import rclpy
    from rclpy.context import Context
    from rclpy.signals import SignalHandlerOptions
    for step in range(span):
        candidate = DOMAIN_BASE + (first - DOMAIN_BASE + step) % span
        context = Context()
        rclpy.init(context=context, domain_id=candidate,
                   signal_handler_options=SignalHandlerOptions.NO)
        try:
            node = rclpy.create_node(f'_experiment_probe_{os.getpid()}', context=context,
                                     enable_rosout=False)
            deadline = time.monotonic() + listen_s
            busy = False
            while time.monotonic() < deadline and not busy:
                time.sleep(0.1)
                busy = any(name != node.get_name()
                           for name, _ in node.get_node_names_and_namespaces())
            node.destroy_node()
        finally:
            rclpy.try_shutdown(context=context)
        if not busy:
            return candidate
        print(f'ROS_DOMAIN_ID {candidate} is in use by other nodes; trying the next',
              file=sys.stderr, flush=True)
    raise RuntimeError(f'every ROS_DOMAIN_ID in {DOMAIN_BASE}..{DOMAIN_BASE + span - 1} is '
                       'in use; pass --domain-id')


class Runner:
    """Runs plans; owns the rclpy context of the progress monitor and the signal handlers."""

    def __init__(self, domain_id):
        self.domain_id = domain_id
        self.interrupts = 0
        self.processes = None
        # Every run stays on this host, whatever discovery the user's shell was set up for.
        self.env = dict(this_host_only(os.environ, domain_id), PYTHONUNBUFFERED='1')
        for name in WIDE_SETTINGS:
            os.environ.pop(name, None)
        os.environ.update({k: self.env[k] for k in ('ROS_DOMAIN_ID', *LOCAL_SETTINGS)})
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, self._on_signal)
        import rclpy
        from rclpy.signals import SignalHandlerOptions
        self.rclpy = rclpy
        rclpy.init(signal_handler_options=SignalHandlerOptions.NO)

    def _on_signal(self, signum, frame):
        self.interrupts += 1
        if self.interrupts == 1:
            print('\nstopping (Ctrl-C again to kill at once) ...', file=sys.stderr, flush=True)
        elif self.processes is not None:
            self.processes.kill_all()

    def close(self):
        """Shut rclpy down."""
        self.rclpy.try_shutdown()

    def _check(self, processes, allowed=()):
        if self.interrupts:
            raise Interrupted()
        for name, code in processes.exited().items():
            if name not in allowed or code != 0:
                raise RuntimeError(f'{name} exited with code {code} before the run ended; its '
                                   f'log ({processes.logs / (name + ".log")}) ends with:\n'
                                   + tail(processes.logs / f'{name}.log'))

    def run(self, plan, stall_timeout=60.0):
        """Run one plan; return a dict of what happened (bag, report, times, codes)."""
        from curiosity_common.ros.qos import TURN_QOS
        from curiosity_msgs.msg import Turn
        from rclpy.executors import SingleThreadedExecutor
        from std_srvs.srv import Trigger

        plan.run_id = unique_run_id(plan.out, plan.run_id)
        plan.logs.mkdir(parents=True, exist_ok=True)
        started = time.monotonic()
        result = {'preset': plan.preset, 'seed': plan.seed, 'turns_requested': plan.turns,
                  'run_id': plan.run_id, 'domain_id': self.domain_id, 'notes': list(plan.notes),
                  'detector': plan.perception['detector'],
                  'embedder': plan.perception['embedder'], 'perception': dict(plan.perception),
                  'recorder': plan.recorder,
                  'layout': plan.layout or 'paper_arena (the default)',
                  'wac': dict(plan.wac), 'overrides': dict(plan.overrides),
                  'started': time.strftime('%Y-%m-%d %H:%M:%S'), 'interrupted': False}
        print(f'experiment {plan.preset}, seed {plan.seed}, {plan.turns} turns: run '
              f'{plan.run_id}, ROS_DOMAIN_ID {self.domain_id}, logs in {plan.logs}/ while it '
              "runs (then in the bag's logs/)")
        for note in plan.notes:
            print(f'  note: {note}')
        node = self.rclpy.create_node('experiment')
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        progress = Progress(plan.preset, plan.turns)
        node.create_subscription(Turn, TURN_TOPIC, progress.on_turn, TURN_QOS)
        evaluate = node.create_client(Trigger, EVALUATE_SERVICE)
        processes = self.processes = Processes(self.env, plan.logs)
        times = {}
        try:
            planned = dict(commands(plan))
            for name in ('recorder', 'wac'):
                self._start(processes, name, planned[name])
            # This runner's progress subscription (and wac's) is volatile: one that matches the
            # curiosity node's publisher after the first turn misses it. So the listeners come
            # first, then curiosity, and the robot and perception (which it waits for) only
            # once its publisher is seen.
            listeners = 1 + (plan.recorder != 'bag') + 1
            self._wait_graph(processes, executor, lambda: node.count_subscribers(
                TURN_TOPIC) >= listeners)
            self._start(processes, 'curiosity', planned['curiosity'])
            self._wait_graph(processes, executor, lambda: node.count_publishers(
                TURN_TOPIC) >= 1)
            end = time.monotonic() + 0.5            # the matching itself
            while time.monotonic() < end:
                executor.spin_once(timeout_sec=0.05)
            for name in ('bridge', 'perception'):
                self._start(processes, name, planned[name])
            result['pids'] = {n: p.pid for n, p in processes.procs.items()}
            last_change, last_count = time.monotonic(), 0
            curiosity_ended = None
            while progress.last_index + 1 < plan.turns:
                executor.spin_once(timeout_sec=0.1)
                if curiosity_ended is None and processes.exited().get('curiosity') == 0:
                    curiosity_ended = time.monotonic()     # after its turns: see below
                self._check(processes, allowed=('curiosity',) if curiosity_ended else ())
                if curiosity_ended and time.monotonic() - curiosity_ended > LAST_TURNS_TIMEOUT_S:
                    raise RuntimeError(
                        f'curiosity exited (code 0) after {progress.count} of {plan.turns} '
                        'turns reached this runner; its log ends with:\n'
                        + tail(plan.logs / 'curiosity.log'))
                progress.tick('waiting for the first turn (the nodes are starting) ...')
                if progress.count != last_count:
                    last_change, last_count = time.monotonic(), progress.count
                    if 'first_turn' not in times:
                        times['first_turn'], cpu_first = last_change, processes.cpu()
                elif time.monotonic() - last_change > stall_timeout:
                    raise RuntimeError(f'no turn for {stall_timeout:.0f} s; the curiosity log '
                                       'ends with:\n' + tail(plan.logs / 'curiosity.log'))
            times['last_turn'] = time.monotonic()
            # Where the CPU went while the turns ran, per process (the recorder's = recording).
            result['cpu_s_during_turns'] = {
                n: round(c - cpu_first[n], 3) for n, c in processes.cpu().items()
                if c is not None and cpu_first.get(n) is not None}
            progress.end()
            processes.stop(['curiosity'])
            result['evaluation'] = self._evaluate(node, executor, evaluate)
        except Interrupted:
            progress.end()
            result['interrupted'] = True
            result['notes'].append(f'Interrupted (Ctrl-C) after {progress.count} of '
                                   f'{plan.turns} turns.')
        except RuntimeError as error:
            progress.end()
            result['error'] = str(error)
            print(f'experiment: {error}', file=sys.stderr)
        finally:
            stopping = time.monotonic()
            # Give the recorder the last messages (the evaluation) before it closes the bag.
            if not self.interrupts:
                end = time.monotonic() + 0.5
                while time.monotonic() < end:
                    executor.spin_once(timeout_sec=0.05)
            processes.stop(['curiosity'])
            processes.stop()
            result['exit_codes'] = dict(processes.codes)
            self.processes = None
            executor.shutdown()
            node.destroy_node()
            result['stop_s'] = round(time.monotonic() - stopping, 2)
        result['turns_recorded_live'] = progress.count
        result['failed_turns'] = progress.failed
        if 'first_turn' in times and 'last_turn' in times:
            span = times['last_turn'] - times['first_turn']
            result['turns_s'] = round(span, 2)
            result['turns_per_s'] = round((progress.count - 1) / span, 2) if span else None
            result['startup_s'] = round(times['first_turn'] - started, 2)
        result['wall_time_s'] = round(time.monotonic() - started, 2)
        return self._finish(plan, result)

    def _start(self, processes, name, argv):
        if name == 'recorder' and argv[:4] == ['ros2', 'run', 'curiosity_bag', 'recorder']:
            # The recorder closes its bag at the run's end by default; this runner keeps it
            # open for wac's evaluation, which it asks for after the last turn, and stops it.
            at = argv.index('--ros-args') + 1
            argv = argv[:at] + ['-p', 'close_at_run_end:=false'] + argv[at:]
        elif name == 'curiosity' and '--ros-args' in argv:
            # This runner shows the progress; a log line per turn costs the loop ~3 ms (rclpy
            # inspects the caller's frame for each line). --set curiosity.log_every_n_turns=N,
            # later in argv, still turns them on.
            at = argv.index('--ros-args') + 1
            argv = argv[:at] + ['-p', 'log_every_n_turns:=0'] + argv[at:]
        print(f'  start {name}: {" ".join(argv)}  (pid {processes.start(name, argv)})')

    def _wait_graph(self, processes, executor, ready, timeout=SUBSCRIBER_TIMEOUT_S):
        deadline = time.monotonic() + timeout
        while not ready() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
            self._check(processes)

    def _evaluate(self, node, executor, client):
        from std_srvs.srv import Trigger
        if not client.wait_for_service(timeout_sec=2.0):
            print('  /grounding/evaluate is not served: no WAC evaluation')
            return None
        future = client.call_async(Trigger.Request())
        deadline = time.monotonic() + EVALUATE_TIMEOUT_S
        while not future.done() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
            if self.interrupts:
                raise Interrupted()
        if not future.done():
            print(f'  /grounding/evaluate gave no answer within {EVALUATE_TIMEOUT_S:.0f} s')
            return None
        answer = future.result()
        if not answer.success:
            print(f'  WAC evaluation failed: {answer.message}')
            return None
        return 'done'

    def _finish(self, plan, result):
        from curiosity_bag.errors import BagError
        from curiosity_report.cli import write_report

        bag = find_bag(plan)
        if bag is None:
            result['error'] = result.get('error') or (
                f'no bag at {plan.bag} (metadata.yaml missing): see '
                f'{plan.logs / "recorder.log"}')
            print(f'experiment: {result["error"]}', file=sys.stderr)
            return result
        shutil.move(str(plan.logs), str(bag / 'logs'))
        result['bag'] = str(bag)
        (bag / 'experiment.yaml').write_text(yaml.safe_dump(result, sort_keys=False))
        started = time.monotonic()
        try:
            page, metrics = write_report(bag)
        except BagError as error:
            result['error'] = str(error)
            print(f'experiment: the report failed: {error}', file=sys.stderr)
            return result
        result['report'], result['metrics'] = str(page), metrics
        result['report_s'] = round(time.monotonic() - started, 2)
        result['total_s'] = round(result['wall_time_s'] + result['report_s'], 2)
        (bag / 'experiment.yaml').write_text(yaml.safe_dump(
            {k: v for k, v in result.items() if k != 'metrics'}, sort_keys=False))
        rate = result.get('turns_per_s')
        print(f"{plan.preset} seed {plan.seed}: {metrics['turns']} turns recorded "
              f"({metrics['failed_turns']} failed), {metrics['categories']} categories; "
              f"turns {result.get('turns_s', 'n/a')} s"
              + (f' ({rate} turns/s)' if rate else '')
              + f"; start-up {result.get('startup_s', 'n/a')} s, stop {result['stop_s']} s, "
              f"report {result['report_s']} s; total {result['total_s']} s")
        print(f'  bag:    {bag}')
        print(f"  logs:   {bag / 'logs'}")
        print(f'  report: {page}')
        seen = result.get('turns_recorded_live', 0)
        if metrics['turns'] < seen:
            # The recorder missed turns that this runner saw: say it, the run is not whole.
            result['error'] = (f"the bag holds {metrics['turns']} of the {seen} turns the run "
                               f"published; see {bag / 'logs' / 'recorder.log'}")
            print(f'experiment: {result["error"]}', file=sys.stderr)
        return result


def _parser():
    parser = argparse.ArgumentParser(
        prog='experiment', description='Run an experiment of the paper on the simulator: the '
        'node graph, progress, the bag, the report.')
    parser.add_argument('--preset', default='experiment2', choices=PRESET_NAMES,
                        help='experiment preset (default experiment2)')
    parser.add_argument('--all', action='store_true',
                        help="run the paper's four presets in a row and compare them")
    parser.add_argument('--turns', type=int, default=300, help='turns per run (default 300)')
    parser.add_argument('--seed', type=int, default=0, help='the seed of the run (default 0)')
    parser.add_argument('--out', default='bags', help='folder of the run bags (default bags/)')
    parser.add_argument('--domain-id', type=int, default=None,
                        help=f'ROS_DOMAIN_ID of the run (default {default_domain_id()}: '
                        'derived from this process id)')
    parser.add_argument('--layout', default='',
                        help='the arena: a layout YAML file, or the name of a shipped one '
                        "(e.g. close_pair; default: the paper's arena)")
    parser.add_argument('--set', action='append', default=[], metavar='NODE.NAME=VALUE',
                        help='a parameter of one node past its preset, e.g. '
                        'perception.positional_features=true (repeatable; NODE one of '
                        'recorder, wac, bridge, perception, curiosity)')
    parser.add_argument('--embedder', default='',
                        help="perception embedder instead of the preset's (e.g. presence)")
    parser.add_argument('--recorder', default='node', choices=RECORDERS,
                        help="'node' (default): the recorder node; 'bag': `ros2 bag record` "
                        'of the same topics')
    parser.add_argument('--stall-timeout', type=float, default=60.0,
                        help='abort when no turn arrives for this long, s (default 60)')
    for flag, what in (('--clip-model', 'CLIP checkpoint folder (experiment1, 2)'),
                       ('--sam-checkpoint', 'SAM .pth checkpoint (experiment3)'),
                       ('--dinov2-model', 'DINOv2 checkpoint folder (experiment3)'),
                       ('--yolo-cfg', 'YOLO darknet .cfg'),
                       ('--yolo-weights', 'YOLO darknet .weights')):
        parser.add_argument(flag, default='', help=what)
    return parser


def main(argv=None):
    """Run one preset or all four; exit 0 when every run produced its report."""
    args = _parser().parse_args(sys.argv[1:] if argv is None else argv)
    from ament_index_python.packages import get_package_share_directory
    config = pathlib.Path(get_package_share_directory('curiosity')) / 'config'
    recorder = args.recorder
    checkpoints = Checkpoints(args.clip_model, args.sam_checkpoint, args.dinov2_model,
                              args.yolo_cfg, args.yolo_weights)
    presets = list(PAPER_PRESET_NAMES) if args.all else [args.preset]
    try:
        overrides = parse_overrides(args.set)
        plans = [make_plan(p, args.seed, args.turns, args.out, config / f'{p}.yaml',
                           checkpoints, args.embedder, recorder, layout=args.layout,
                           overrides=overrides)
                 for p in presets]
        for plan in plans:
            commands(plan)          # refuses what cannot be run, before anything starts
    except ValueError as error:
        print(f'experiment: {error}', file=sys.stderr)
        return 2
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    try:
        domain_id = (free_domain_id(default_domain_id()) if args.domain_id is None
                     else args.domain_id)
    except RuntimeError as error:
        print(f'experiment: {error}', file=sys.stderr)
        return 2
    runner = Runner(domain_id)
    results = []
    try:
        for plan in plans:
            results.append(runner.run(plan, args.stall_timeout))
            if runner.interrupts:
                break
    finally:
        runner.close()
    if args.all and not runner.interrupts:
        _compare(args, results)
    ok = all('report' in r and not r.get('error') for r in results)
    return 0 if ok and not runner.interrupts else (130 if runner.interrupts else 1)


def _compare(args, results):
    from curiosity_report.cli import write_comparison
    entries = [(r['preset'], r['preset'], pathlib.Path(r['report']), r['metrics'])
               for r in results if 'report' in r]
    notes = sorted({n for r in results for n in r['notes']})
    by = {r['preset']: (r['detector'], r['embedder']) for r in results}
    if by.get('experiment2') and by.get('experiment2') == by.get('experiment3'):
        # The two presets differ only by perception: without SAM and DINOv2 they are one.
        notes.append('experiment2 and experiment3 ran with the same perception '
                     f"({' + '.join(by['experiment2'])}) and so the same configuration: their "
                     "differences here are run-to-run variation, not the paper's comparison.")
    out = pathlib.Path(args.out) / f"comparison-s{args.seed}-{time.strftime('%Y%m%d-%H%M%S')}"
    page = write_comparison(entries, out, notes)
    print(f'comparison of {len(entries)} presets: {page}')


if __name__ == '__main__':
    sys.exit(main())
