# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The fault-injection suite (issue 13): every kind of fault tried in one go, with counts.

    source ros2_ws/setup.bash
    python bench/faults.py [--quick] [--kinds KIND,KIND] [--json FILE] [--keep DIR]
                           [--domain-id N] [--list]

Each kind (`--list` names them) tries its inputs against the real nodes, each its own process
started as `ros2 run` starts it (the package's executable, so a SIGKILL reaches the node), with
discovery kept on this host, in a temporary folder (removed at the end unless --keep):

- start-up faults (parameters out of range or of the wrong type for every node, a missing or
  malformed --params-file, bad topic names and remap rules, bad arena layouts): handled cleanly
  when the process exits 2 with one line, `<node>: ...`, naming the parameter, file or field,
  and no traceback;
- damaged bags (a changed chunk length, a changed byte inside a message, a cut file, a 0-byte
  file, another project's bag, a file where a bag folder goes) and `ros2 bag play`: the reader
  and `reindex` name the damage (reindex exits 0, or 1 with one line naming the file), and no
  turn that an intact reader could read before the damage is gone after reindex (the damaged
  message itself aside); a played bag delivers every recorded turn, the same, in order;
- hostile messages, well-typed, on every topic and service a node takes: the node stays up,
  logs a line (or answers) naming what was wrong, no traceback, and goes on working (answers the
  next good request, takes the next good input);
- SIGKILL of each node mid-run, one run through the five nodes (the README's graph by hand):
  the killed node is started again (the recorder after `reindex` of its bag; curiosity with
  `-p resume_from:=<bag>`), the run goes on and finishes, and every turn recorded before a kill
  is in the bags afterwards, the same (index, goal, motion, frame index, vectors, competence,
  status, as RunBag reads them). kill_perception, kill_bridge, kill_wac, kill_recorder and
  kill_curiosity are one function each.

'Data lost' counts recorded turns that an intact reader (curiosity_bag.bag_reader.RunBag) could
read before the fault and cannot read, or reads changed, after it. The table
`kind | tried | handled cleanly | data lost` with the totals comes last, then every case that
was not handled cleanly; the exit code is 1 if any case was not handled cleanly or lost data.

The run is on a ROS_DOMAIN_ID of its own (a free one of the experiment runner's, 200-231),
beside the other kinds (on --domain-id, default also a free one), whose processes run at a lower
priority (nice 10): the run is the longest part. It uses the presence embedder and the paper's
arena seen by a 64x48 camera, at 1/20 of the robot's speed (a few turns a second), to spend
little CPU. `--quick` tries a few cases of every kind (what test/test_faults.py runs), plays the
bag the recorder's SIGKILL left (reindexed) at --rate 50 on the other domain while the run goes
on, and, after the SIGKILL of curiosity, stops the recorder with Ctrl-C instead of waiting the
~20 s DDS takes to see a killed node leave; `--json FILE` writes every case.
"""

import argparse
import array
import concurrent.futures
import copy
import dataclasses
import json
import os
import pathlib
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time

from ament_index_python.packages import get_package_prefix
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
UP_TIMEOUT_S = 90.0          # a node's start (imports, discovery) on a busy 2-core machine
CALL_TIMEOUT_S = 20.0        # one service call, action goal or log line
RESEND_S = 15.0              # an unanswered idempotent request is sent again after this
PROCESS_TIMEOUT_S = 120.0    # a short-lived command (a refused start, reindex, ros2 ...)
NODE_NAMES = {('cozmo_bridge', 'bridge'): 'bridge', ('perception', 'perception'): 'perception',
              ('curiosity', 'curiosity'): 'curiosity', ('curiosity', 'replay'): 'replay',
              ('curiosity_bag', 'recorder'): 'recorder', ('grounding', 'wac'): 'wac'}


class Failure(Exception):
    """A case was not handled cleanly (the message says how), or the suite could not try it."""


# -- results --------------------------------------------------------------------------------

@dataclasses.dataclass
class Case:
    """One input tried: its kind, what it was, whether it was handled cleanly, turns lost."""

    kind: str
    case: str
    clean: bool
    lost: int = 0
    detail: str = ''
    check: bool = False       # a check after the inputs (the node went on, stopped cleanly)


class Tally:
    """Every case tried, thread-safe (the start-up cases run in a pool)."""

    def __init__(self):
        self.cases = []
        self._lock = threading.Lock()
        self.started = time.monotonic()

    def add(self, kind, case, clean, lost=0, detail='', check=False):
        """Record one input (or, check true, a check after the inputs); return it."""
        item = Case(kind, case, bool(clean) and not lost, int(lost), detail, check)
        with self._lock:
            self.cases.append(item)
        mark = 'ok  ' if item.clean else 'FAIL'
        shown_at = f'{time.monotonic() - self.started:5.1f} s'
        shown = detail if not item.clean else detail[:150]
        print(f'  {shown_at} {mark} {kind}: {case}' + (f' -- {shown}' if shown else ''),
              flush=True)
        return item

    def rows(self, kinds):
        """
        Return [(kind, inputs tried, handled cleanly, turns lost)] of the kinds, then the totals.

        An input counts as handled cleanly only if it was and every check of its kind passed
        (the node went on working after the inputs, stopped cleanly, lost nothing).
        """
        rows = []
        for kind in kinds:
            mine = [c for c in self.cases if c.kind == kind]
            inputs = [c for c in mine if not c.check]
            checked = all(c.clean for c in mine if c.check)
            rows.append((kind, len(inputs), sum(c.clean for c in inputs) if checked else 0,
                         sum(c.lost for c in mine)))
        rows.append(('total', sum(r[1] for r in rows), sum(r[2] for r in rows),
                     sum(r[3] for r in rows)))
        return rows


def table(rows):
    """Return the summary as a Markdown table."""
    lines = ['| kind | tried | handled cleanly | data lost |', '|---|---|---|---|']
    for kind, tried, clean, lost in rows:
        name = f'**{kind}**' if kind == 'total' else kind
        lines.append(f'| {name} | {tried} | {clean} | {lost} |')
    return '\n'.join(lines)


# -- processes ------------------------------------------------------------------------------

_PREFIXES = {}


def executable(package, name):
    """Return the path of a package's executable, the one `ros2 run package name` runs."""
    if package not in _PREFIXES:
        _PREFIXES[package] = pathlib.Path(get_package_prefix(package))
    return str(_PREFIXES[package] / 'lib' / package / name)


def one_line_error(result, node, named):
    """Raise Failure unless a finished process exited 2 with one `node: ...` line naming it."""
    text = result.stdout + result.stderr
    ours = [line for line in result.stderr.splitlines() if line.startswith(f'{node}: ')]
    if result.returncode != 2:
        raise Failure(f'exit code {result.returncode}, not 2: {_tail(text)}')
    if 'Traceback' in text:
        raise Failure(f'a traceback: {_tail(text)}')
    if len(ours) != 1:
        raise Failure(f'{len(ours)} lines starting {node + ": "!r}, not 1: {_tail(text)}')
    if named not in ours[0]:
        raise Failure(f'the line does not name {named!r}: {ours[0]}')
    return ours[0]


def _tail(text, lines=6):
    return ' | '.join(text.strip().splitlines()[-lines:])


def _niced(nice):
    """Return a preexec_fn that lowers a child's priority by nice (None for 0)."""
    return (lambda: os.nice(nice)) if nice else None


class Proc:
    """One long-running child process (a node) with its log file."""

    def __init__(self, name, argv, env, cwd, log, nice=0):
        self.name, self.argv, self.log = name, argv, pathlib.Path(log)
        self.interrupted = False
        with open(self.log, 'w') as out:
            self.popen = subprocess.Popen(argv, env=env, cwd=cwd, stdout=out,
                                          stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                          start_new_session=True, preexec_fn=_niced(nice))
        self.pid = self.popen.pid

    def text(self):
        """Return the log so far."""
        try:
            return self.log.read_text(errors='replace')
        except OSError:
            return ''

    def alive(self):
        """Return True while the process runs."""
        return self.popen.poll() is None

    def wait_log(self, pattern, timeout=CALL_TIMEOUT_S, start=0):
        """Wait until the log (from offset start) matches pattern; return the match."""
        deadline = time.monotonic() + timeout
        while True:
            found = re.search(pattern, self.text()[start:])
            if found:
                return found
            if not self.alive():
                raise Failure(f'{self.name} exited {self.popen.returncode} before logging '
                              f'{pattern!r}: {_tail(self.text())}')
            if time.monotonic() > deadline:
                raise Failure(f'{self.name} did not log {pattern!r} within {timeout:.0f} s: '
                              f'{_tail(self.text())}')
            time.sleep(0.1)

    def wait_exit(self, timeout):
        """Return the exit code of a process that ends by itself (None if it did not)."""
        try:
            return self.popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def kill(self):
        """SIGKILL the process (by its pid) and reap it."""
        if self.alive():
            os.kill(self.pid, signal.SIGKILL)
        self.popen.wait()

    def interrupt(self):
        """Send Ctrl-C (SIGINT) once; stop() and clean_stop() then only wait."""
        if self.alive() and not self.interrupted:
            self.interrupted = True
            os.kill(self.pid, signal.SIGINT)

    def stop(self, timeout=20.0):
        """Ctrl-C (SIGINT, once: a second one kills a node that is finishing), then SIGKILL."""
        if self.alive():
            self.interrupt()
            try:
                return self.popen.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.kill()
        return self.popen.returncode

    def clean_stop(self):
        """Stop the node; raise Failure unless it exits 0 with no traceback in its log."""
        code = self.stop()
        if code != 0 or 'Traceback' in self.text():
            raise Failure(f'{self.name} stopped with exit code {code}: {_tail(self.text())}')


class Procs:
    """The suite's child processes: started with the suite's DDS settings, stopped by pid."""

    def __init__(self, folder, env, prefix='', nice=0):
        self.folder, self.env, self.prefix = pathlib.Path(folder), env, prefix
        self.nice = nice
        self.all = []
        self._lock = threading.Lock()
        self._numbers = {}

    def start(self, name, package, exe, *ros_args, cwd=None):
        """Start a node with `--ros-args ros_args`; return its Proc (not waited for)."""
        argv = [executable(package, exe)] + (['--ros-args', *ros_args] if ros_args else [])
        with self._lock:
            number = self._numbers[name] = self._numbers.get(name, 0) + 1
        log = self.folder / f'{self.prefix}{name}-{number}.log'
        proc = Proc(name, argv, self.env, cwd or self.folder, log, self.nice)
        with self._lock:
            self.all.append(proc)
        return proc

    def node(self, name, package, exe, *ros_args, up, cwd=None):
        """Start a node and wait for its start-up line."""
        proc = self.start(name, package, exe, *ros_args, cwd=cwd)
        proc.wait_log(up, UP_TIMEOUT_S)
        return proc

    def run(self, argv, timeout=PROCESS_TIMEOUT_S, cwd=None):
        """Run a short command to its end; return its CompletedProcess."""
        return subprocess.run(argv, env=self.env, cwd=cwd or self.folder, capture_output=True,
                              text=True, timeout=timeout, stdin=subprocess.DEVNULL,
                              preexec_fn=_niced(self.nice))

    def ros2(self, *args, timeout=PROCESS_TIMEOUT_S):
        """Run the `ros2` command of this workspace (the venv's shim)."""
        return self.run(['ros2', *args], timeout=timeout)

    def stop_all(self):
        """Stop every process still running (SIGINT, then SIGKILL), by pid."""
        for proc in self.all:
            proc.interrupt()
        deadline = time.monotonic() + 15
        for proc in self.all:
            try:
                proc.popen.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()


def wait_until(predicate, timeout, what):
    """Poll predicate until it is true; raise Failure naming what after timeout s."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise Failure(f'waited {timeout:.0f} s for {what}')
        time.sleep(0.05)


def no_traceback(*procs):
    """Raise Failure if a process died or its log shows a traceback."""
    for proc in procs:
        if 'Traceback' in proc.text():
            raise Failure(f'{proc.name} logged a traceback: {_tail(proc.text(), 12)}')
        if not proc.alive():
            raise Failure(f'{proc.name} exited {proc.popen.returncode}: {_tail(proc.text())}')


# -- the suite's own rclpy side -------------------------------------------------------------

class Side:
    """The suite's rclpy node on the suite's domain, spun in a thread of its own."""

    def __init__(self, domain_id):
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions
        self.rclpy = rclpy
        self.context = Context()
        rclpy.init(args=[], context=self.context, domain_id=domain_id,
                   signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node(f'faults_{os.getpid()}', context=self.context,
                                      enable_rosout=False)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._stopping = threading.Event()
        self.sent = 0                   # requests call_again sent for its last answer
        self._thread = threading.Thread(target=self._spin, name='faults-side', daemon=True)
        self._thread.start()

    def _spin(self):
        while not self._stopping.is_set() and self.context.ok():
            try:
                self.executor.spin_once(timeout_sec=0.25)
            except Exception:  # noqa: B902 - an entity destroyed mid-spin; spin on
                time.sleep(0.01)

    def wait(self, future, timeout=CALL_TIMEOUT_S, what='an answer'):
        """Wait for a future the executor completes; return its result."""
        done = threading.Event()
        future.add_done_callback(lambda _: done.set())
        if not done.wait(timeout):
            raise Failure(f'no {what} within {timeout:.0f} s')
        return future.result()

    def call(self, client, request, timeout=CALL_TIMEOUT_S):
        """Call a service once it is up; return the response."""
        wait_until(client.service_is_ready, UP_TIMEOUT_S, f'the service {client.srv_name}')
        return self.wait(client.call_async(request), timeout, f'answer from {client.srv_name}')

    def call_again(self, client, request, timeout=60.0, every=RESEND_S):
        """Call an idempotent service, sending the request again every `every` s unanswered.

        Just after a SIGKILL the killed server's endpoints stay in discovery until their
        lease ends (20 s): a new client can be 'ready' through the ghost alone, and a
        request sent then reaches nobody (services keep no history for late joiners).
        The first answer to any of the requests is returned.
        """
        wait_until(client.service_is_ready, UP_TIMEOUT_S, f'the service {client.srv_name}')
        done = threading.Event()
        futures = []
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            future = client.call_async(request)
            future.add_done_callback(lambda _: done.set())
            futures.append(future)
            if done.wait(min(every, max(0.0, deadline - time.monotonic()))):
                self.sent = len(futures)
                return next(f for f in futures if f.done()).result()
        raise Failure(f'no answer from {client.srv_name} within {timeout:.0f} s '
                      f'({len(futures)} requests sent)')

    def matched(self, publisher, count=1, timeout=UP_TIMEOUT_S):
        """Wait until publisher has count subscribers."""
        wait_until(lambda: publisher.get_subscription_count() >= count, timeout,
                   f'a subscriber of {publisher.topic_name}')

    def close(self):
        """Stop spinning and shut the context down."""
        self._stopping.set()
        self._thread.join(timeout=5)
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.rclpy.try_shutdown(context=self.context)


class TurnMonitor:
    """Every /curiosity/turn the suite hears: its key (index and content) and when it came."""

    def __init__(self, side):
        from curiosity_common.ros.qos import TURN_QOS
        from curiosity_common.topics import TURN_TOPIC
        from curiosity_msgs.msg import Turn
        self.keys, self.arrived, self._lock = {}, [], threading.Lock()
        self.ok = 0
        self.subscription = side.node.create_subscription(Turn, TURN_TOPIC, self._on_turn,
                                                          TURN_QOS)

    def _on_turn(self, turn):
        with self._lock:
            self.keys.setdefault(int(turn.index), turn_key(turn))
            self.arrived.append((time.monotonic(), int(turn.index), int(turn.status)))
            self.ok += turn.status == 0

    def count(self):
        """Return the number of turns heard."""
        with self._lock:
            return len(self.arrived)

    def ok_since(self, since):
        """Return the number of STATUS_OK turns heard after the monotonic time since."""
        with self._lock:
            return sum(1 for t, _, status in self.arrived if t > since and status == 0)

    def last_index(self):
        """Return the highest turn index heard (-1 before any)."""
        with self._lock:
            return max(self.keys, default=-1)


def turn_key(turn):
    """Return what identifies a recorded turn, for rclpy and rosbags messages alike."""
    def vector(values):
        return np.asarray(values, np.float32).tobytes()
    return (int(turn.index), int(turn.status), float(turn.goal.rotation_deg),
            float(turn.goal.distance_mm), float(turn.executed.rotation_deg),
            float(turn.executed.distance_mm), int(turn.frame_index),
            vector(turn.predicted_vector), vector(turn.observed_vector), float(turn.competence))


def bag_turn_keys(bag):
    """Return {index: key} of a bag's turns (RunBag), read again only if a file changed."""
    from curiosity_bag.bag_reader import RunBag
    bag = pathlib.Path(bag)
    stamp = tuple(sorted((str(p), p.stat().st_mtime_ns, p.stat().st_size)
                         for p in bag.rglob('*') if p.is_file()))
    cached = _BAG_KEYS.get(bag)
    if cached is None or cached[0] != stamp:
        cached = _BAG_KEYS[bag] = (stamp, {int(t.index): turn_key(t) for t in RunBag(bag).turns()})
    return dict(cached[1])


_BAG_KEYS = {}


# -- start-up faults ------------------------------------------------------------------------

def _bad_files(folder):
    """Write the files the start-up cases name; return {placeholder: path}."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    files = {
        'BAD_YAML': ('bad_params.yaml', 'foo: [unclosed\n'),
        'LIST_YAML': ('list_params.yaml', '- 1\n- 2\n'),
        'TYPE_YAML': ('type_params.yaml', '/**:\n  ros__parameters:\n    seed: abc\n'),
        'A_FILE': ('a_file', 'not a folder\n'),
        'BAD_LEXICON': ('lexicon.json', '{"words": [unclosed\n'),
    }
    paths = {}
    for key, (name, text) in files.items():
        (folder / name).write_text(text)
        paths[key] = str(folder / name)
    paths['MISSING'] = str(folder / 'missing' / 'params.yaml')
    return paths


# (package, executable, ros-args, what its one line must name); quick marks the --quick subset.
STARTUP_PARAMETERS = [
    ('cozmo_bridge', 'bridge', ['-p', 'camera_rate_hz:=fast'], "'camera_rate_hz'", True),
    ('cozmo_bridge', 'bridge', ['-p', 'camera_rate_hz:=100.0'], 'camera_rate_hz', False),
    ('cozmo_bridge', 'bridge', ['-p', 'backend:=nao'], "'backend'", False),
    ('cozmo_bridge', 'bridge', ['-p', 'seed:=-1'], 'seed', False),
    ('cozmo_bridge', 'bridge', ['-p', 'result_timeout_s:=0'], 'result_timeout_s', False),
    ('cozmo_bridge', 'bridge', ['-p', 'rotation_bounds_deg:=[10.0, -10.0]'],
     'rotation_bounds_deg', False),
    ('perception', 'perception', ['-p', 'embedder:=resnet'], "'embedder'", False),
    ('perception', 'perception', ['-p', 'threshold:=abc'], 'threshold', False),
    ('perception', 'perception', ['-p', 'threshold:=0.5'], 'threshold', False),
    ('perception', 'perception', ['-p', 'onnx_threads:=-1'], 'onnx_threads', False),
    ('perception', 'perception', ['-p', 'nothing_seen:=blank'], "'nothing_seen'", False),
    ('perception', 'perception', ['-p', 'sam_points_per_side:=0'], 'sam_points_per_side',
     False),
    ('curiosity', 'curiosity', ['-p', 'turns:=-5'], 'turns', True),
    ('curiosity', 'curiosity', ['-p', 'seed:=abc'], "'seed'", False),
    ('curiosity', 'curiosity', ['-p', 'preset:=bogus'], "'preset'", False),
    ('curiosity', 'curiosity', ['-p', 'action_timeout_s:=0.0'], 'action_timeout_s', False),
    ('curiosity', 'curiosity', ['-p', 'retries:=101'], 'retries', False),
    ('curiosity', 'curiosity', ['-p', 'run_id:=a/b'], "'a/b'", False),
    ('curiosity', 'curiosity', ['-p', 'mode:=replay'], "'mode'", False),
    ('curiosity', 'replay', ['-p', 'seed:=abc'], "'seed'", False),
    ('curiosity', 'replay', ['-p', 'max_points_per_region:=1'], 'max_points_per_region',
     False),
    ('curiosity_bag', 'recorder', ['-p', 'split_turns:=-1'], 'split_turns', False),
    ('curiosity_bag', 'recorder', ['-p', 'compression:=lz4'], "'compression' is 'lz4'", False),
    ('curiosity_bag', 'recorder', ['-p', 'log_every_s:=abc'], 'log_every_s', False),
    ('curiosity_bag', 'recorder', ['-p', 'run_id:=../x'], "'../x'", False),
    ('grounding', 'wac', ['-p', 'seed:=abc'], "'seed'", True),
    ('grounding', 'wac', ['-p', 'negative_ratio:=0.0'], 'negative_ratio', False),
    ('grounding', 'wac', ['-p', 'cv_folds:=1'], 'cv_folds', False),
    ('grounding', 'wac', ['-p', 'confidence:=bogus'], "'confidence'", False),
    ('grounding', 'wac', ['-p', 'lexicon_file:=BAD_LEXICON'], 'lexicon_file', False),
    ('grounding', 'wac', ['-p', 'bag:=MISSING'], "'bag'", False),
]
PARAMS_FILES = [
    ('curiosity', 'curiosity', ['--params-file', 'MISSING'], 'MISSING', True),
    ('cozmo_bridge', 'bridge', ['--params-file', 'BAD_YAML'], 'BAD_YAML', False),
    ('perception', 'perception', ['--params-file', 'MISSING'], 'MISSING', False),
    ('curiosity_bag', 'recorder', ['--params-file', 'BAD_YAML'], 'BAD_YAML', False),
    ('grounding', 'wac', ['--params-file', 'LIST_YAML'], 'LIST_YAML', False),
    ('curiosity', 'replay', ['--params-file', 'BAD_YAML'], 'BAD_YAML', False),
    ('curiosity', 'curiosity', ['--params-file', 'TYPE_YAML'], "'seed'", False),
]
NAMES = [
    ('curiosity', 'curiosity', ['-r', '/curiosity/turn:=bad!!'], 'remap rule', True),
    ('curiosity', 'replay', ['-p', 'turn_topic:=bad topic!!'], "'bad topic!!'", False),
    ('curiosity', 'replay', ['-p', 'tree_topic:=/a//b'], "'/a//b'", False),
    ('curiosity', 'curiosity', ['-r', '__node:=bad-name'], 'remap rule', False),
    ('cozmo_bridge', 'bridge', ['-r', '__ns:=bad-ns'], 'remap rule', False),
    ('grounding', 'wac', ['-r', '/grounding/classify:=1bad'], 'remap rule', False),
    ('perception', 'perception', ['-r', 'no_separator'], 'remap rule', False),
    ('curiosity_bag', 'recorder', ['-r', '/curiosity/turn:=/a b'], 'remap rule', False),
]
# Layout files (name, YAML text, what the bridge's one line names).
LAYOUTS = [
    ('an object inside the robot', 'objects:\n  - name: cat\n    look: cat\n'
     '    bearing_deg: 0\n    distance_mm: 0\n    size_mm: [80, 95]\n',
     ':4: objects[0].bearing_deg: ', False),
    ('an unloadable image look', 'objects:\n  - name: photo\n    look: image\n'
     '    image: IMAGE\n    position_mm: [200, 0]\n    size_mm: [90, 70]\n',
     ':4: objects[0].image: cannot read the image', True),
    ('a missing image file', 'objects:\n  - name: photo\n    look: image\n'
     '    image: MISSING_IMAGE\n    position_mm: [200, 0]\n    size_mm: [90, 70]\n',
     ':4: objects[0].image: cannot read the image', False),
    ('an image of a package not installed', 'objects:\n  - name: photo\n    look: image\n'
     '    image: no_such_package:images/x.png\n    position_mm: [200, 0]\n'
     '    size_mm: [90, 70]\n', 'objects[0].image', False),
    ('a size out of range', 'arena:\n  size_mm: [762, 508]\nobjects:\n  - name: cat\n'
     '    look: cat\n    bearing_deg: 55\n    distance_mm: 230\n    size_mm: [80, -5]\n',
     ':8: objects[0].size_mm', False),
    ('malformed YAML', 'objects:\n  - name: [cat\n', 'bad', False),
    ('a missing layout file', None, 'missing_layout.yaml', False),
    ('an object outside the arena', 'objects:\n  - name: cat\n    look: cat\n'
     '    position_mm: [5000, 0]\n    size_mm: [80, 95]\n', 'objects[0]', False),
]


def startup_cases(suite, quick):
    """Return [(kind, label, function)] of every start-up case (each runs a process)."""
    files = _bad_files(suite.folder / 'startup')
    cases = []

    def refused(kind, package, exe, args, named):
        args = [files.get(a, a) for a in args]
        args = [re.sub(r'(BAD_LEXICON|MISSING)$', lambda m: files[m.group(1)], a) for a in args]
        named = files.get(named, named)
        node = NODE_NAMES[(package, exe)]
        label = f"{node} {' '.join(a.replace(str(suite.folder) + '/', '') for a in args)}"

        def attempt():
            result = suite.procs.run([executable(package, exe), '--ros-args', *args])
            return one_line_error(result, node, named)
        cases.append((kind, label, attempt))

    for kind, table_ in (('startup-parameters', STARTUP_PARAMETERS),
                         ('params-file', PARAMS_FILES), ('names', NAMES)):
        for package, exe, args, named, in_quick in table_:
            if in_quick or not quick:
                refused(kind, package, exe, args, named)
    folder = suite.folder / 'layouts'
    folder.mkdir(exist_ok=True)
    (folder / 'photo.png').write_bytes(b'not an image')
    for number, (what, text, named, in_quick) in enumerate(LAYOUTS):
        if quick and not in_quick:
            continue
        path = folder / ('missing_layout.yaml' if text is None else f'bad_{number}.yaml')
        if text is not None:
            path.write_text(text.replace('MISSING_IMAGE', str(folder / 'none.png'))
                            .replace('IMAGE', str(folder / 'photo.png')))
        expected = named if named.startswith(('objects', 'missing')) else str(path) + named
        if named == 'bad':
            expected = str(path)

        def attempt(path=path, expected=expected):
            result = suite.procs.run([executable('cozmo_bridge', 'bridge'), '--ros-args', '-p',
                                      f'layout_file:={path}'])
            line = one_line_error(result, 'bridge', expected)
            if 'bridge up' in result.stdout + result.stderr:
                raise Failure('the bridge came up with the bad layout')
            return line
        cases.append(('layouts', what, attempt))
    return cases


# -- damaged bags ---------------------------------------------------------------------------

BAG_TURNS = 30


def write_test_bag(path, compression='zstd', turns=BAG_TURNS, split_turns=10):
    """Write a run of turns (each with its frame) with the recorder's BagWriter; return path."""
    from curiosity_bag import synthetic
    from curiosity_bag.bag_layout import bag_topics
    from curiosity_bag.bag_writer import BagWriter
    from curiosity_common.topics import FRAME_TOPIC, TURN_TOPIC
    rng = np.random.default_rng(13)
    writer = BagWriter(path, path.name, bag_topics(), synthetic.STORE, synthetic.info(),
                       split_turns=split_turns, compression=compression)
    for index in range(turns):
        stamp = (index + 1) * 10**8
        writer.write(FRAME_TOPIC, stamp, synthetic.frame_cdr(index))
        writer.write(TURN_TOPIC, stamp + 1, synthetic.turn_cdr(
            index, goal=(float(rng.uniform(-180, 180)), float(rng.uniform(-80, 80))),
            observed=rng.normal(size=8), competence=float(rng.uniform())))
    writer.close()
    return path


def chunk_spans(path):
    """Return [(start, end, topic, turn index or None)] of the chunks of an intact MCAP file."""
    import io
    from curiosity_bag.synthetic import STORE
    from mcap.data_stream import ReadDataStream
    from mcap.records import Channel, Chunk, Message
    from mcap.stream_reader import breakup_chunk
    data, offset, topics, spans = path.read_bytes(), 8, {}, []
    while offset + 9 <= len(data):
        opcode = data[offset]
        length = struct.unpack_from('<Q', data, offset + 1)[0]
        body = ReadDataStream(io.BytesIO(data[offset + 9:offset + 9 + length]))
        if opcode == 0x04:
            channel = Channel.read(body)
            topics[channel.id] = channel.topic
        elif opcode == 0x06:
            topic = index = None
            for record in breakup_chunk(Chunk.read(body)):
                if isinstance(record, Channel):
                    topics[record.id] = record.topic
                elif isinstance(record, Message):
                    topic = topics.get(record.channel_id)
                    if topic == '/curiosity/turn':
                        index = int(STORE.deserialize_cdr(record.data,
                                                          'curiosity_msgs/msg/Turn').index)
            spans.append((offset, offset + 9 + length, topic, index))
        elif opcode == 0x02:          # the footer: the summary before it is not a chunk
            break
        offset += 9 + length
    return spans


def _turn_chunk(path, turn):
    for start, end, topic, index in chunk_spans(path):
        if index == turn:
            return start, end
    raise Failure(f'no chunk of turn {turn} in {path}')


def _chunk_payload(data, at):
    """Return (start, size) of the (compressed) records of the chunk record at offset at."""
    name_at = at + 9 + 8 + 8 + 8 + 4
    name_size = struct.unpack_from('<I', data, name_at)[0]
    size_at = name_at + 4 + name_size
    return size_at + 8, struct.unpack_from('<Q', data, size_at)[0]


def _storage(bag, number):
    return bag / f'{bag.name}_{number}.mcap'


def damage_chunk_length(value):
    """Return a damage that sets the length field of turn 12's chunk record to value(old)."""
    def damage(bag):
        path = _storage(bag, 1)
        start, _ = _turn_chunk(path, 12)
        data = bytearray(path.read_bytes())
        old = struct.unpack_from('<Q', data, start + 1)[0]
        data[start + 1:start + 9] = struct.pack('<Q', value(old))
        path.write_bytes(bytes(data))
        return set()                  # every message's own bytes are intact
    return damage


def damage_value(turn=17):
    """Return a damage that changes a byte inside turn's message (its chunk still decodes)."""
    def damage(bag):
        from curiosity_bag.bag_writer import zstd
        path = _storage(bag, 1)
        start, _ = _turn_chunk(path, turn)
        data = bytearray(path.read_bytes())
        payload, size = _chunk_payload(data, start)
        compression = 'zstd' if data[payload:payload + 4] == b'\x28\xb5\x2f\xfd' else ''
        if not compression:
            at = data.index(struct.pack('<d', 0.0), payload + size // 2)
            data[at + 7] ^= 0x10
        else:
            original = zstd.decompress(bytes(data[payload:payload + size]))
            for position in range(payload + size // 2, payload + size):
                changed = bytearray(data[payload:payload + size])
                changed[position - payload] ^= 0x10
                try:
                    records = zstd.decompress(bytes(changed))
                except zstd.ZstdError:
                    continue
                if len(records) == len(original) and records != original:
                    data[position] ^= 0x10
                    break
            else:
                raise Failure('no byte of the chunk changes it and still decompresses')
        path.write_bytes(bytes(data))
        return {turn}
    return damage


def damage_zstd_magic(turn=9):
    """Return a damage that breaks the zstd frame of turn's chunk (it no longer decompresses)."""
    def damage(bag):
        path = _storage(bag, 0)
        start, _ = _turn_chunk(path, turn)
        data = bytearray(path.read_bytes())
        payload, _ = _chunk_payload(data, start)
        data[payload:payload + 4] = b'\0\0\0\0'
        path.write_bytes(bytes(data))
        return {turn}
    return damage


def damage_cut(number, where):
    """Return a damage that cuts storage file number at where(spans, size); damaged turns."""
    def damage(bag):
        path = _storage(bag, number)
        spans = chunk_spans(path)
        size = path.stat().st_size
        cut = where(spans, size)
        with open(path, 'r+b') as handle:
            handle.truncate(cut)
        return {index for start, end, _, index in spans if index is not None and end > cut}
    return damage


def _in_last_turn(spans, size):
    start, end = [(s, e) for s, e, _, i in spans if i is not None][-1]
    return (start + end) // 2


def _at_boundary(spans, size):
    return [e for _, e, _, i in spans if i is not None][-2]


def damage_extra_empty_file(bag):
    """Add a 0-byte storage file, the one a recorder killed right after a split left."""
    (bag / f'{bag.name}_3.mcap').write_bytes(b'')
    return set()


def damage_empty_metadata(bag):
    """Empty metadata.yaml (0 bytes)."""
    (bag / 'metadata.yaml').write_bytes(b'')
    return set()


def damage_empty_storage(bag):
    """Empty a finished storage file (0 bytes): its turns are gone with it."""
    path = _storage(bag, 1)
    lost = {i for _, _, _, i in chunk_spans(path) if i is not None}
    path.write_bytes(b'')
    return lost


# (kind, label, compression, damage, what reindex's report must say, in --quick)
DAMAGES = [
    ('bag-chunk-length', 'the length of a turn chunk record set to 2^40', 'zstd',
     damage_chunk_length(lambda old: 2**40), 'read again by its chunk index', True),
    ('bag-chunk-length', 'the length of a turn chunk record set to 2^40 (plain chunks)', '',
     damage_chunk_length(lambda old: 2**40), 'read again by its chunk index', False),
    ('bag-chunk-length', 'the length of a turn chunk record one byte short', 'zstd',
     damage_chunk_length(lambda old: old - 1), r'\d+ messages', False),
    ('bag-chunk-length', 'the length of a turn chunk record set to 0', 'zstd',
     damage_chunk_length(lambda old: 0), r'\d+ messages', False),
    ('bag-crc', 'a byte inside a turn message changed (zstd chunk)', 'zstd', damage_value(),
     r'left out a /curiosity/turn message .*\(turn 17\)', True),
    ('bag-crc', 'a byte inside a turn message changed (plain chunk)', '', damage_value(),
     r'left out a /curiosity/turn message .*\(turn 17\)', False),
    ('bag-crc', "a turn chunk's zstd data broken", 'zstd', damage_zstd_magic(),
     r'left out a /curiosity/turn message .*does not decompress', False),
    ('bag-truncated', 'the last file cut in the middle of its last turn', 'zstd',
     damage_cut(2, _in_last_turn), r'rewrote \d+ messages', True),
    ('bag-truncated', 'the last file cut at a record boundary', 'zstd',
     damage_cut(2, _at_boundary), r'rewrote \d+ messages', False),
    ('bag-truncated', 'the last file cut to its magic bytes', 'zstd',
     damage_cut(2, lambda spans, size: 8), r'left out', False),
    ('bag-truncated', 'a middle file cut in half', '',
     damage_cut(1, lambda spans, size: size // 2), r'rewrote \d+ messages', False),
    ('bag-empty-file', 'a 0-byte storage file beside the finished ones', 'zstd',
     damage_extra_empty_file, r'_3\.mcap: no message could be read', True),
    ('bag-empty-file', 'metadata.yaml of 0 bytes', 'zstd', damage_empty_metadata,
     r'metadata\.yaml: rebuilt from 3 files', False),
    ('bag-empty-file', 'a finished storage file emptied to 0 bytes', 'zstd',
     damage_empty_storage, r'_1\.mcap: no message could be read', False),
]


def _reader_error(bag):
    """Read a damaged bag: every turn, or BagError naming its file; '' or the error line."""
    from curiosity_bag.bag_reader import RunBag
    from curiosity_bag.errors import BagError
    try:
        RunBag(bag).turns()
    except BagError as error:
        if str(bag) not in str(error):
            raise Failure(f"the reader's error does not name the bag: {error}")
        return str(error)
    except Exception as error:  # noqa: B902 - anything but BagError is not clean
        raise Failure(f'the reader raised {type(error).__name__}: {error}')
    return ''


def reindex_here(bag):
    """
    Run `ros2 run curiosity_bag reindex BAG`'s main() in this process (no process start).

    Return a CompletedProcess-like result; an exception out of main() is its traceback.
    """
    import contextlib
    import io
    import traceback
    from curiosity_bag.recovery import main as reindex_main
    out, err = io.StringIO(), io.StringIO()
    with _REINDEX_LOCK, contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = reindex_main([str(bag)])
        except SystemExit as exit_:
            code = exit_.code
        except Exception:  # noqa: B902 - what a process would print as its traceback
            traceback.print_exc()
            code = 1
    return subprocess.CompletedProcess(['reindex', str(bag)], code, out.getvalue(),
                                       err.getvalue())


_REINDEX_LOCK = threading.Lock()     # redirect_stdout is process-wide: one at a time


def damaged_bag_case(suite, number, compression, damage, expect):
    """Write a bag, damage it, read it, reindex it; return (turns lost, reindex's line)."""
    bag = write_test_bag(suite.folder / 'bags' / f'damaged{number}', compression)
    before = bag_turn_keys(bag)
    damaged = damage(bag)
    read = _reader_error(bag)
    result = reindex_here(bag)
    text = result.stdout + result.stderr
    if result.returncode != 0 or 'Traceback' in text:
        raise Failure(f'reindex exited {result.returncode}: {_tail(text)}')
    found = re.search(expect, result.stdout)
    if not found:
        raise Failure(f'reindex did not say {expect!r}: {_tail(text)}')
    after = bag_turn_keys(bag)
    changed = [i for i, key in after.items() if before.get(i) != key]
    if changed:
        raise Failure(f'turns {changed} came back changed (a damaged message was used)')
    lost = sum(1 for i, key in before.items() if i not in damaged and after.get(i) != key)
    left = sorted(set(before) - set(after))
    return lost, (f'reader: {read or "read every turn"}; reindex: '
                  f'{result.stdout.strip().splitlines()[-1]}; turns gone: {left}')


def foreign_bag(path):
    """Write another project's rosbag2 MCAP bag (no bag_format) at path."""
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import get_typestore, Stores
    store = get_typestore(Stores.ROS2_JAZZY)
    string = store.types['std_msgs/msg/String']
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connection = writer.add_connection('/chatter', 'std_msgs/msg/String', typestore=store)
        for index in range(20):
            writer.write(connection, (index + 1) * 10**8,
                         store.serialize_cdr(string(data=f'hello {index}'),
                                             'std_msgs/msg/String'))
    return path


def _files_of(folder):
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob('*'))
            if p.is_file()}


def bag_input_cases(suite, quick):
    """Return [(kind, label, function)] of another project's bag and a file for a bag."""
    folder = suite.folder / 'bags'
    folder.mkdir(parents=True, exist_ok=True)
    foreign = foreign_bag(folder / 'foreign')
    a_file = folder / 'a_file'
    a_file.write_text('not a bag\n')
    cases = []

    def refused_by_tool(kind, label, argv, named, target, in_quick, here=False):
        if quick and not in_quick:
            return

        def attempt():
            before = _files_of(target) if target.is_dir() else target.read_bytes()
            result = reindex_here(argv[-1]) if here else suite.procs.run(argv)
            text = result.stdout + result.stderr
            lines = [line for line in result.stderr.splitlines() if line.strip()]
            if result.returncode not in (1, 2) or 'Traceback' in text or len(lines) != 1 \
                    or named not in lines[0]:
                raise Failure(f'exit code {result.returncode}, expected 1 or 2 and one line '
                              f'naming {named!r}: {_tail(text)}')
            after = _files_of(target) if target.is_dir() else target.read_bytes()
            if after != before:
                raise Failure(f'{target} was changed')
            return lines[0]
        cases.append((kind, label, attempt))

    def refused_by_node(kind, label, package, exe, args, named, in_quick):
        if quick and not in_quick:
            return

        def attempt():
            result = suite.procs.run([executable(package, exe), '--ros-args', *args])
            return one_line_error(result, NODE_NAMES[(package, exe)], named)
        cases.append((kind, label, attempt))

    def refused_by_reader(kind, label, target, named):
        def attempt():
            from curiosity_bag.bag_reader import RunBag
            from curiosity_bag.errors import BagError
            try:
                RunBag(target)
            except BagError as error:
                if named not in str(error):
                    raise Failure(f'the error does not say {named!r}: {error}')
                return str(error)
            raise Failure(f'RunBag read {target} as a run bag')
        cases.append((kind, label, attempt))

    reindex = executable('curiosity_bag', 'reindex')
    refused_by_tool('bag-foreign', "reindex of another project's bag", [reindex, str(foreign)],
                    'not a Curious Cozmo run bag', foreign, True, here=True)
    if not quick:
        refused_by_reader('bag-foreign', "RunBag of another project's bag", foreign,
                          'not a Curious Cozmo run bag')
        refused_by_tool('bag-foreign', "report of another project's bag",
                        [executable('curiosity_report', 'report'), str(foreign)],
                        str(foreign), foreign, False)
        refused_by_tool('bag-foreign', "upgrade of another project's bag",
                        [executable('curiosity_bag', 'upgrade'), str(foreign)],
                        str(foreign), foreign, False)
        refused_by_tool('bag-foreign', "grounding evaluate of another project's bag",
                        [executable('grounding', 'evaluate'), str(foreign)],
                        str(foreign), foreign, False)
    refused_by_node('bag-foreign', "curiosity -p resume_from:=<another project's bag>",
                    'curiosity', 'curiosity', ['-p', f'resume_from:={foreign}'],
                    "'resume_from'", False)
    refused_by_node('bag-foreign', "wac -p bag:=<another project's bag>", 'grounding', 'wac',
                    ['-p', f'bag:={foreign}'], "'bag'", False)
    refused_by_node('bag-root-file', 'recorder -p bag_root:=<a file>', 'curiosity_bag',
                    'recorder', ['-p', f'bag_root:={a_file}'], "'bag_root'", True)
    if not quick:
        refused_by_tool('bag-root-file', 'reindex of a file', [reindex, str(a_file)],
                        str(a_file), a_file, False)
        refused_by_reader('bag-root-file', 'RunBag of a file', a_file, 'is not a folder')
        refused_by_tool('bag-root-file', 'report of a file',
                        [executable('curiosity_report', 'report'), str(a_file)],
                        str(a_file), a_file, False)
    refused_by_node('bag-root-file', 'curiosity -p resume_from:=<a file>', 'curiosity',
                    'curiosity', ['-p', f'resume_from:={a_file}'], "'resume_from'", False)
    refused_by_node('bag-root-file', 'wac -p bag:=<a file>', 'grounding', 'wac',
                    ['-p', f'bag:={a_file}'], "'bag'", False)
    return cases


def bag_cases(suite, quick):
    """Return [(kind, label, function)] of every damaged-bag case."""
    cases = []
    for number, (kind, label, compression, damage, expect, in_quick) in enumerate(DAMAGES):
        if in_quick or not quick:
            cases.append((kind, label, lambda n=number, c=compression, d=damage, e=expect:
                          damaged_bag_case(suite, n, c, d, e)))
    return cases + bag_input_cases(suite, quick)


# -- hostile messages -----------------------------------------------------------------------

TIME_SCALE = 0.02        # the simulator's motions at 1/50 of the robot's speed (a few ms each)
HOSTILE_NODES = {
    'bridge': ('cozmo_bridge', 'bridge', ['-p', 'camera_rate_hz:=0.0', '-p',
                                          f'time_scale:={TIME_SCALE}', '-p',
                                          'layout_file:=SMALL_CAMERA'], r'bridge up'),
    'perception': ('perception', 'perception', ['-p', 'embedder:=presence', '-p', 'live:=true'],
                   r'perception up'),
    'wac': ('grounding', 'wac', [], r'wac up'),
    'replay': ('curiosity', 'replay', [], r'replay up'),
}


def small_camera_layout(folder):
    """Return a layout file: the paper's arena seen by a 64x48 camera (frames of 9 kB)."""
    path = pathlib.Path(folder) / 'paper_arena_64x48.yaml'
    if not path.exists():
        source = pathlib.Path(get_package_prefix('cozmo_bridge')) / 'share' / 'cozmo_bridge' / \
            'config' / 'paper_arena.yaml'
        text = re.sub(r'width_px: *320', 'width_px: 64', source.read_text())
        path.write_text(re.sub(r'height_px: *240', 'height_px: 48', text))
    return path


class Graph:
    """The nodes the hostile kinds send to, started once, on demand, all at once."""

    def __init__(self, suite):
        self.suite, self.procs = suite, {}

    def ensure(self, *names):
        """Start the named nodes not running yet; wait until each is up."""
        started = []
        for name in names:
            if name not in self.procs:
                package, exe, args, _ = HOSTILE_NODES[name]
                args = [a.replace('SMALL_CAMERA', str(small_camera_layout(self.suite.folder)))
                        for a in args]
                self.procs[name] = self.suite.procs.start(name, package, exe, *args)
                started.append(name)
        for name in started:
            self.procs[name].wait_log(HOSTILE_NODES[name][3], UP_TIMEOUT_S)

    def get(self, name):
        """Return the running node, started if need be."""
        self.ensure(name)
        return self.procs[name]

    def release(self, name):
        """Stop a node the later kinds must not share; raise Failure unless it stops cleanly."""
        proc = self.procs.pop(name, None)
        if proc is not None:
            proc.clean_stop()


def _vector(values):
    return array.array('f', [float(v) for v in values])


def _frame(width=320, height=240, encoding='rgb8', step=None, size=None, value=200):
    from sensor_msgs.msg import Image
    step = width * 3 if step is None else step
    size = step * height if size is None else size
    return Image(width=width, height=height, encoding=encoding, step=step,
                 data=array.array('B', bytes([value]) * size))


class Since:
    """Where a node's log stood before an input, to wait for the line that input gives."""

    def __init__(self, proc):
        self.proc, self.start = proc, len(proc.text())

    def line(self, pattern, timeout=CALL_TIMEOUT_S):
        """Wait for a new log line matching pattern; return it."""
        found = self.proc.wait_log(pattern, timeout, start=self.start)
        text = self.proc.text()[self.start:]
        begin = text.rfind('\n', 0, found.start()) + 1
        end = text.find('\n', found.end())
        return text[begin:end if end >= 0 else None].strip()


class WacFeed:
    """Plays curiosity and the bridge to a wac node: turns, trees, updates, ground truth."""

    DIM = 8

    def __init__(self, suite):
        from curiosity_common.ros.qos import LATCHED_QOS, TURN_QOS
        from curiosity_common.topics import (EVALUATE_SERVICE, GROUND_TRUTH_TOPIC, TREE_TOPIC,
                                             TREE_UPDATE_TOPIC, TURN_TOPIC)
        from curiosity_msgs.msg import GroundTruth, InterestTree, InterestTreeUpdate, Turn
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from std_srvs.srv import Trigger
        self.side, self.wac = suite.side(), suite.graph.get('wac')
        node = self.side.node
        self.tree_pub = node.create_publisher(InterestTree, TREE_TOPIC, LATCHED_QOS)
        self.turn_pub = node.create_publisher(Turn, TURN_TOPIC, TURN_QOS)
        self.update_pub = node.create_publisher(InterestTreeUpdate, TREE_UPDATE_TOPIC, TURN_QOS)
        self.truth_pub = node.create_publisher(GroundTruth, GROUND_TRUTH_TOPIC, QoSProfile(
            depth=100, reliability=ReliabilityPolicy.RELIABLE))
        self.evaluate = node.create_client(Trigger, EVALUATE_SERVICE)
        for publisher in (self.tree_pub, self.turn_pub, self.update_pub, self.truth_pub):
            self.side.matched(publisher)
        self.rng = np.random.default_rng(5)
        self.good = {}                  # index -> vector of the turns wac should keep
        self.tree_turn = 0
        since = Since(self.wac)
        self.tree([self.region(0, -1, True, [])], 0)
        since.line(r'categories at turn 0: \[0\]')

    @staticmethod
    def region(rid, parent, leaf, points, lower=-1, upper=-1, category=None):
        """Return a Region dict (the message's fields)."""
        return {'id': rid, 'parent_id': parent, 'is_leaf': leaf,
                'category_id': (rid if leaf else -1) if category is None else category,
                'lower_child_id': lower, 'upper_child_id': upper, 'point_count': len(points),
                'point_turn_indices': list(points)}

    def tree(self, regions, turn_index, point_count=None):
        """Publish a snapshot of regions (dicts); the root's point_count may be given."""
        from curiosity_msgs.msg import InterestTree, Region
        message = InterestTree(turn_index=turn_index, split_rule='variance_cosine',
                               axis_names=['rotation_deg', 'distance_mm'])
        for r in regions:
            region = Region(id=r['id'], parent_id=r['parent_id'], is_leaf=r['is_leaf'],
                            category_id=r['category_id'], lower_child_id=r['lower_child_id'],
                            upper_child_id=r['upper_child_id'], point_count=r['point_count'],
                            point_turn_indices=array.array('I', r['point_turn_indices']))
            message.regions.append(region)
        if point_count is not None and message.regions:
            message.regions[0].point_count = point_count
        self.tree_pub.publish(message)

    def turn(self, index, vector, frame_index=None):
        """Publish a STATUS_OK turn."""
        from curiosity_msgs.msg import Turn
        self.turn_pub.publish(Turn(index=index, observed_vector=_vector(vector), status=0,
                                   frame_index=index if frame_index is None else frame_index))

    def valid_turns(self, indices):
        """Publish good turns (kept in self.good)."""
        for index in indices:
            vector = self.rng.normal(size=self.DIM)
            self.good[index] = vector
            self.turn(index, vector)

    def good_tree(self):
        """Return the regions of a good tree over the good turns: a root and two leaves."""
        indices = sorted(self.good)
        low, high = indices[::2], indices[1::2]
        return [self.region(0, -1, False, indices, lower=1, upper=2),
                self.region(1, 0, True, low), self.region(2, 0, True, high)]

    def in_use(self, turn_index, *wanted):
        """Wait until wac evaluates the tree of turn_index, its report holding wanted."""
        from std_srvs.srv import Trigger
        deadline = time.monotonic() + CALL_TIMEOUT_S
        while True:
            answer = self.side.call(self.evaluate, Trigger.Request())
            title = f'# WAC evaluation at turn {turn_index}\n'
            if answer.success and title in answer.message and \
                    all(w in answer.message for w in wanted):
                return answer.message
            if time.monotonic() > deadline:
                raise Failure(f'wac does not evaluate the tree of turn {turn_index} with '
                              f'{wanted}: {answer.message[:300]!r}')
            time.sleep(0.2)

    def check_working(self):
        """Publish the good tree; wac must evaluate exactly the good turns as exemplars."""
        self.tree_turn += 1
        self.tree(self.good_tree(), 10000 + self.tree_turn)
        self.in_use(10000 + self.tree_turn, f'| exemplars | {len(self.good)} |',
                    '| tree points whose turn never arrived | 0 |')

    def close(self):
        """Destroy the publishers and the client (no latched message outlives the kind)."""
        for entity in (self.tree_pub, self.turn_pub, self.update_pub, self.truth_pub):
            self.side.node.destroy_publisher(entity)
        self.side.node.destroy_client(self.evaluate)


def _feed(suite):
    if getattr(suite, 'wac_feed', None) is None:
        suite.wac_feed = WacFeed(suite)
    return suite.wac_feed


def hostile_wac_turns(suite, kind):
    """Send turns of the wrong vector length, a stray first turn, NaN: refused, named."""
    feed = _feed(suite)
    wac = feed.wac

    def stray_first():
        since = Since(wac)
        feed.turn(1, np.zeros(3))                # a stray first turn of another length
        feed.valid_turns([2, 3, 4])              # three of one length fix the run's length
        return since.line(r'dropped 1 earlier turn.*: turns 1$')
    suite.attempt(kind, 'a stray first turn of another length (3 values, then 8)', stray_first)

    def wrong(index, vector, pattern, label):
        def attempt():
            since = Since(wac)
            feed.turn(index, vector)
            return since.line(pattern)
        suite.attempt(kind, label, attempt)
    wrong(5, np.zeros(5), r'turn ignored: turn 5: vectors of 5 values',
          'a turn of 5 values in a run of 8')
    if not suite.quick:
        wrong(6, np.zeros(1), r'turn ignored: turn 6: vectors of 1 values',
              'a turn of 1 value in a run of 8')
        wrong(7, np.full(8, np.nan), r'turn ignored: turn 7: vectors hold NaN',
              'a turn of NaN values')
        wrong(8, np.array([1.0, np.inf] + [0.0] * 6), r'turn ignored: turn 8: .*(?:NaN|inf)',
              'a turn with an infinite value')
        wrong(9, np.zeros(20000), r'turn ignored: turn 9: vectors of 20000 values',
              'a turn of 20,000 values')
    feed.valid_turns(range(10, 20))
    suite.attempt(kind, 'wac goes on: the good turns after them are its exemplars',
                  feed.check_working, check=True)


def hostile_wac_duplicates(suite, kind):
    """Send a turn index again with another vector or frame: refused, the first one kept."""
    feed = _feed(suite)
    if len(feed.good) < 3:
        feed.valid_turns(range(10, 20))

    def again(index, vector, frame, pattern, label):
        def attempt():
            since = Since(feed.wac)
            feed.turn(index, vector, frame)
            return since.line(pattern)
        suite.attempt(kind, label, attempt)
    first = min(feed.good)
    again(first, feed.good[first] + 1.0, None,
          rf'turn ignored: turn {first} arrived twice with a different vector',
          'a turn index again with another vector')
    if not suite.quick:
        again(first + 1, feed.good[first + 1], 999,
              rf'turn ignored: turn {first + 1} arrived twice with a different frame',
              'a turn index again with another frame')
        again(first + 2, feed.good[first + 2] * -1.0, 5,
              rf'turn ignored: turn {first + 2} arrived twice with a different vector',
              'a turn index again with another vector and frame')
    suite.attempt(kind, 'wac goes on: the first of each index is kept, the evaluation '
                  'counts each once', feed.check_working, check=True)


def _chain(leaves, points):
    """Return a chain tree: each inner node has one leaf child and one inner child."""
    regions, rid, parent = [], 0, -1
    spread = {i: [] for i in range(leaves)}
    for n, index in enumerate(points):
        spread[n % leaves].append(index)
    for depth in range(leaves - 1):
        leaf, inner = rid + 1, rid + 2
        regions.append(WacFeed.region(rid, parent, False, [], lower=leaf, upper=inner))
        regions.append(WacFeed.region(leaf, rid, True, spread[depth]))
        parent, rid = rid, inner
    regions.append(WacFeed.region(rid, parent, True, spread[leaves - 1]))
    # Parents before children, each region's points the union of its subtree's.
    by_id = {r['id']: r for r in regions}
    for region in sorted(regions, key=lambda r: -r['id']):
        if region['parent_id'] >= 0:
            parent_region = by_id[region['parent_id']]
            parent_region['point_turn_indices'] = (parent_region['point_turn_indices']
                                                   + region['point_turn_indices'])
    for region in regions:
        region['point_turn_indices'] = sorted(region['point_turn_indices'])
        region['point_count'] = len(region['point_turn_indices'])
    regions.sort(key=lambda r: r['id'])
    return regions


def hostile_wac_trees(suite, kind):
    """Malformed interest trees: refused naming the fault, the previous tree kept."""
    feed = _feed(suite)
    if len(feed.good) < 4:
        feed.valid_turns(range(10, 20))
    good = feed.good_tree()
    points = sorted(feed.good)
    low, high = points[::2], points[1::2]
    region = WacFeed.region
    cases = [
        ('a leaf with a child', [region(0, -1, True, points, lower=1, upper=2),
                                 region(1, 0, True, low), region(2, 0, True, high)],
         'leaf'),
        ('an inner node without children', [region(0, -1, False, points)], 'inner'),
        ('child ids that do not exist', [region(0, -1, False, points, lower=7, upper=8),
                                         region(1, 0, True, low), region(2, 0, True, high)],
         r'child'),
        ('one turn in two leaves', [region(0, -1, False, points, lower=1, upper=2),
                                    region(1, 0, True, low + high[:1]),
                                    region(2, 0, True, high)], 'two leaves'),
        ('a parent id that does not exist', [region(0, -1, False, points, lower=1, upper=2),
                                             region(1, 0, True, low),
                                             region(2, 5, True, high)], 'parent'),
        ('two roots', [region(0, -1, True, low), region(1, -1, True, high)], 'root'),
        ('two leaves with one category id', [region(0, -1, False, points, lower=1, upper=2),
                                             region(1, 0, True, low, category=1),
                                             region(2, 0, True, high, category=1)],
         'category'),
    ]
    quick = {'a leaf with a child', 'one turn in two leaves'}
    for number, (label, regions, word) in enumerate(cases):
        if suite.quick and label not in quick:
            continue

        def attempt(regions=regions, word=word, number=number):
            since = Since(feed.wac)
            turn_index = 7000 + number
            feed.tree(regions, turn_index, point_count=10**6)
            return since.line(rf'interest tree at turn {turn_index} ignored \(.*\): .*{word}')
        suite.attempt(kind, label, attempt)

    def update_gap():
        from curiosity_msgs.msg import InterestTreeUpdate, Region
        since = Since(feed.wac)
        feed.tree(good, 9000)
        feed.in_use(9000)
        feed.update_pub.publish(InterestTreeUpdate(
            turn_index=9001, base_point_count=10**6,
            regions=[Region(id=0, parent_id=-1, is_leaf=False, category_id=-1,
                            lower_child_id=1, upper_child_id=2, point_count=10**6 + 1,
                            point_turn_indices=array.array('I', [10**6]))]))
        return since.line(r'interest-tree update ignored: ')
    suite.attempt(kind, 'a tree update that does not follow on (a gap)', update_gap)

    def chain():
        from std_srvs.srv import Trigger
        since = Since(feed.wac)
        feed.tree(_chain(800, points), 9500)
        line = since.line(r'(?:categories at turn 9500: |interest tree at turn 9500 ignored)',
                          timeout=60)
        alive = feed.side.call(feed.evaluate, Trigger.Request(), timeout=60)
        return f'{line[:120]} ...; then evaluate answers (success {alive.success})'
    suite.attempt(kind, 'an 800-leaf chain (depth 799)', chain)
    suite.attempt(kind, 'wac goes on: the good tree after them is the one in use',
                  feed.check_working, check=True)


def hostile_wac_ground_truth(suite, kind):
    """Ground truth whose lists disagree: refused, named."""
    from curiosity_msgs.msg import GroundTruth
    feed = _feed(suite)

    def attempt():
        since = Since(feed.wac)
        feed.truth_pub.publish(GroundTruth(frame_index=4242, object_names=['cat', 'elephant'],
                                           image_area_fractions=array.array('f', [0.5])))
        return since.line(r'ground truth of frame 4242 ignored: ')
    suite.attempt(kind, 'ground truth with 2 names and 1 area fraction', attempt)
    feed.valid_turns([20, 21])
    suite.attempt(kind, 'wac goes on', feed.check_working, check=True)


PERCEPTION_FRAMES = [
    ('an empty image', {'width': 0, 'height': 0, 'size': 0}, 'empty image', True),
    ("encoding 'mono16'", {'encoding': 'mono16'}, "unsupported encoding 'mono16'", True),
    ("encoding 'rgba8'", {'encoding': 'rgba8', 'step': 1280}, "unsupported encoding 'rgba8'",
     False),
    ('a buffer shorter than step x height', {'size': 1000}, 'truncated buffer', True),
    ('a buffer longer than step x height', {'size': 320 * 240 * 3 + 7}, 'wrong size', False),
    ('a step shorter than a row', {'step': 100}, 'shorter than a row', False),
    ('a width of 100,000 pixels', {'width': 100000, 'size': 3000}, 'wrong size 100000x240', False),
    ('a 4x4 image', {'width': 4, 'height': 4}, 'wrong size 4x4', False),
    ('a height of 0 with data', {'height': 0, 'size': 960}, 'empty image', False),
]


def hostile_perception(suite, kind):
    """Bad frames to /perception/perceive and to the live camera topic."""
    from curiosity_common.topics import (CAMERA_TOPIC, LIVE_OBSERVATION_TOPIC,
                                         PERCEIVE_SERVICE)
    from curiosity_msgs.msg import Observation
    from curiosity_msgs.srv import Perceive
    from rclpy.qos import qos_profile_sensor_data
    from sensor_msgs.msg import Image
    side, perception = suite.side(), suite.graph.get('perception')
    client = side.node.create_client(Perceive, PERCEIVE_SERVICE)
    try:
        for label, fields, reason, in_quick in PERCEPTION_FRAMES:
            if suite.quick and not in_quick:
                continue

            def attempt(fields=fields, reason=reason):
                since = Since(perception)
                answer = side.call(client, Perceive.Request(frame=_frame(**fields)))
                if answer.success or reason not in answer.message:
                    raise Failure(f'answer success {answer.success}: {answer.message!r}')
                since.line(r'perceive: bad frame: .*' + re.escape(reason))
                return answer.message
            suite.attempt(kind, f'Perceive: {label}', attempt)

        def serves():
            answer = side.call(client, Perceive.Request(frame=_frame()))
            if not answer.success or not len(answer.observation.sensory_vector):
                raise Failure(f'a good frame after them: {answer.message!r}')
        suite.attempt(kind, 'perception goes on: a good frame after them is perceived', serves,
                      check=True)
    finally:
        side.node.destroy_client(client)
    observations = []
    camera = side.node.create_publisher(Image, CAMERA_TOPIC, qos_profile_sensor_data)
    listener = side.node.create_subscription(Observation, LIVE_OBSERVATION_TOPIC,
                                             observations.append, 10)
    try:
        def live():
            side.matched(camera)
            since = Since(perception)
            deadline = time.monotonic() + CALL_TIMEOUT_S
            while not re.search(r'camera frame \d+: truncated buffer',
                                perception.text()[since.start:]):
                if time.monotonic() > deadline:
                    raise Failure('no line for a bad live frame')
                camera.publish(_frame(size=1000))       # best effort: again until heard
                time.sleep(0.5)
            line = since.line(r'camera frame \d+: truncated buffer')
            wait_until(lambda: camera.publish(_frame()) or observations, CALL_TIMEOUT_S,
                       'the observation of a good live frame after it')
            return line
        suite.attempt(kind, 'live camera topic: a truncated frame, then a good one', live)
    finally:
        side.node.destroy_publisher(camera)
        side.node.destroy_subscription(listener)


def hostile_bridge(suite, kind):
    """Goals out of the motor bounds, NaN and infinite, negative time allowances."""
    from builtin_interfaces.msg import Duration
    from curiosity_common.ros.action_client import ActionClient
    from curiosity_common.topics import EXECUTE_MOTION_ACTION, RECENTRE_ACTION
    from curiosity_msgs.action import ExecuteMotion, Recentre
    from curiosity_msgs.msg import MotorCommand
    side, bridge = suite.side(), suite.graph.get('bridge')
    motion = ActionClient(side.node, ExecuteMotion, EXECUTE_MOTION_ACTION)
    recentre = ActionClient(side.node, Recentre, RECENTRE_ACTION)
    wait_until(motion.server_is_ready, UP_TIMEOUT_S, 'the bridge action')
    wait_until(recentre.server_is_ready, UP_TIMEOUT_S, 'the recentre action')

    def goal(rotation=10.0, distance=0.0, allowance=None, **extra):
        request = ExecuteMotion.Goal(command=MotorCommand(rotation_deg=rotation,
                                                          distance_mm=distance))
        if allowance is not None:
            request.time_allowance = Duration(sec=allowance[0], nanosec=allowance[1])
        for name, value in extra.items():
            setattr(request, name, value)
        return request

    cases = [
        ('rotation 200 deg', goal(200.0), r'rotation_deg 200 deg is outside', True),
        ('distance -80.5 mm', goal(0.0, -80.5), r'distance_mm -80.5 mm is outside', False),
        ('rotation NaN', goal(float('nan')), r'rotation_deg is nan', True),
        ('distance +inf', goal(0.0, float('inf')), r'distance_mm is inf', False),
        ('rotation -1e308', goal(-1e308), r'rotation_deg .* is outside', False),
        ('time_allowance -1 s', goal(allowance=(-1, 0)), r'time_allowance -1 s is negative',
         True),
        ('time_allowance -0.5 s', goal(allowance=(-1, 500000000)),
         r'time_allowance -0.5 s is negative', False),
    ]
    if hasattr(ExecuteMotion.Goal(), 'turn_index'):
        cases.append(('turn_index -5', goal(turn_index=-5), r'turn_index -5 is neither', False))
    try:
        for label, request, reason, in_quick in cases:
            if suite.quick and not in_quick:
                continue

            def attempt(request=request, reason=reason):
                since = Since(bridge)
                handle = side.wait(motion.send_goal_async(request), what='a goal response')
                if handle.accepted:
                    side.wait(handle.get_result_async(), what='the result')
                    raise Failure('the goal was accepted')
                return since.line(r'motion goal rejected: ' + reason)
            suite.attempt(kind, f'ExecuteMotion: {label}', attempt)

        def recentre_negative():
            since = Since(bridge)
            handle = side.wait(recentre.send_goal_async(Recentre.Goal(
                use_cube=True, time_allowance=Duration(sec=-1))), what='a goal response')
            if handle.accepted:
                side.wait(handle.get_result_async(), what='the result')
                raise Failure('the goal was accepted')
            return since.line(r'recentre goal rejected: time_allowance -1 s is negative')
        suite.attempt(kind, 'Recentre: time_allowance -1 s', recentre_negative)

        def works():
            handle = side.wait(motion.send_goal_async(goal(30.0, 10.0)), what='a goal response')
            if not handle.accepted:
                raise Failure('a good goal after them was rejected')
            result = side.wait(handle.get_result_async(), what='the result').result
            if result.error_code != ExecuteMotion.Result.ERROR_NONE or not result.frame.data:
                raise Failure(f'a good goal after them: error {result.error_code} '
                              f'{result.error_msg!r}')
        suite.attempt(kind, 'the bridge goes on: a good goal after them runs', works, check=True)
        hostile_set_pose(suite, kind, side, bridge)
    finally:
        motion.destroy()
        recentre.destroy()


def hostile_set_pose(suite, kind, side, bridge):
    """Call SetPose (the simulator's, when the bridge serves it) with NaN, out-of-arena poses."""
    try:
        from curiosity_msgs.srv import SetPose
    except ImportError:
        return
    from curiosity_common.topics import SET_POSE_SERVICE
    from curiosity_msgs.msg import RobotPose
    client = side.node.create_client(SetPose, SET_POSE_SERVICE)
    try:
        cases = [('x NaN', RobotPose(x_mm=float('nan')), True),
                 ('5 m outside the arena', RobotPose(x_mm=5000.0), False),
                 ('heading +inf', RobotPose(heading_deg=float('inf')), False)]
        for label, pose, in_quick in cases:
            if suite.quick and not in_quick:
                continue

            def attempt(pose=pose):
                since = Since(bridge)
                answer = side.call(client, SetPose.Request(pose=pose))
                if answer.success:
                    raise Failure(f'placed: {answer.message!r}')
                since.line(r'set_pose .* refused: ')
                return answer.message
            suite.attempt(kind, f'SetPose: {label}', attempt)

        def works():
            answer = side.call(client, SetPose.Request(pose=RobotPose()))
            if not answer.success:
                raise Failure(f'the centre after them: {answer.message!r}')
        suite.attempt(kind, 'SetPose goes on: the centre after them', works, check=True)
    finally:
        side.node.destroy_client(client)


# `ros2` commands with values out of their fields' range (refused by the shim before the call),
# or in range but unknown to the node (its answer names them). (args, what must be said, where:
# 'stderr' = one line on stderr and exit 1, 'stdout' = the answer, in quick)
SERVICE_CALLS = [
    (('service', 'call', '/grounding/label_category', 'curiosity_msgs/srv/LabelCategory',
      '{category_id: 2147483648, word: cat}'),
     'category_id: 2147483648 is outside int32', 'stderr', True),
    (('service', 'call', '/grounding/label_category', 'curiosity_msgs/srv/LabelCategory',
      '{category_id: -2147483648, word: cat}'),
     'unknown category id -2147483648', 'stdout', False),
    (('service', 'call', '/grounding/classify', 'curiosity_msgs/srv/Classify',
      '{observation: {frame_index: -1}}'),
     'observation.frame_index: -1 is outside uint64', 'stderr', False),
    (('service', 'call', '/perception/perceive', 'curiosity_msgs/srv/Perceive',
      '{frame: {width: 4294967296}}'),
     'frame.width: 4294967296 is outside uint32', 'stderr', False),
    (('service', 'call', '/perception/perceive', 'curiosity_msgs/srv/Perceive',
      '{frame: {width: 4294967295, height: 4294967295, encoding: rgb8, step: 4294967295}}'),
     'empty image (4294967295x4294967295', 'stdout', False),
    (('action', 'send_goal', '/cozmo/execute_motion', 'curiosity_msgs/action/ExecuteMotion',
      '{time_allowance: {sec: 2147483648}}'),
     'time_allowance.sec: 2147483648 is outside int32', 'stderr', False),
    (('action', 'send_goal', '/cozmo/execute_motion', 'curiosity_msgs/action/ExecuteMotion',
      '{command: {rotation_deg: 55.0}, time_allowance: {sec: -1}}'),
     'Goal was rejected', 'stdout', False),
]


def hostile_service_calls(suite, kind):
    """Service calls and goals with out-of-range ints, through the project's `ros2`."""
    nodes = {'/grounding/': 'wac', '/perception/': 'perception', '/cozmo/': 'bridge'}
    for args, said, where, in_quick in SERVICE_CALLS:
        if suite.quick and not in_quick:
            continue
        node = suite.graph.get(next(n for p, n in nodes.items() if args[2].startswith(p)))

        def attempt(args=args, said=said, where=where, node=node):
            result = suite.procs.ros2(*args, '--timeout', '20') if args[0] == 'service' else \
                suite.procs.ros2(*args)
            text = result.stdout + result.stderr
            if 'Traceback' in text:
                raise Failure(f'a traceback: {_tail(text)}')
            if where == 'stderr':
                lines = result.stderr.strip().splitlines()
                if result.returncode != 1 or len(lines) != 1 or said not in lines[0]:
                    raise Failure(f'exit code {result.returncode}, expected 1 and one line '
                                  f'saying {said!r}: {_tail(text)}')
                if 'making request' in result.stdout:
                    raise Failure('the request was sent')
                return lines[0]
            if said not in result.stdout:
                raise Failure(f'the answer does not say {said!r}: {_tail(text)}')
            no_traceback(node)
            return [line for line in result.stdout.splitlines() if said in line][0][:200]
        suite.attempt(kind, 'ros2 ' + ' '.join(args[:3]) + f' "{args[-1]}"', attempt)


def _replay_run(turns=40, dim=8, seed=4):
    """Return (config, [Turn], snapshot of the last turn) of a toy run of the live agent."""
    from curiosity.messages import tree_message
    from curiosity_core.agent import CuriosityAgent
    from curiosity_core.presets import preset_config
    from curiosity_msgs.msg import MotorCommand, Turn
    from rclpy.clock import Clock
    config = preset_config('experiment2')
    agent = CuriosityAgent(config, seed)
    rng = np.random.default_rng(seed)
    prototype = rng.normal(size=dim)
    messages = []
    for index in range(turns):
        proposal = agent.propose()
        seen = abs(proposal.goal[0] - 55) < 40
        observed = (prototype + rng.normal(0, .1, dim) if seen else -np.ones(dim))
        observed = observed.astype(np.float32)
        outcome = agent.observe(proposal, observed)
        messages.append(Turn(index=index, status=0, goal=MotorCommand(
            rotation_deg=float(proposal.goal[0]), distance_mm=float(proposal.goal[1])),
            predicted_vector=_vector(outcome.prediction), observed_vector=_vector(observed),
            competence=float(outcome.competence)))
    return config, messages, tree_message(config, agent, turns - 1, Clock().now().to_msg())


def hostile_replay(suite, kind):
    """Corrupt copies of recorded turns and a changed snapshot to the replay node."""
    from curiosity_common.ros.qos import LATCHED_QOS, TURN_QOS
    from curiosity_common.topics import TREE_TOPIC, TURN_TOPIC
    from curiosity_msgs.msg import InterestTree, Turn
    side, replay = suite.side(), suite.graph.get('replay')
    _, turns, snapshot = _replay_run()
    turn_pub = side.node.create_publisher(Turn, TURN_TOPIC, TURN_QOS)
    tree_pub = side.node.create_publisher(InterestTree, TREE_TOPIC, LATCHED_QOS)
    try:
        side.matched(turn_pub)
        side.matched(tree_pub)

        def corrupt(turn, **fields):
            copy_ = copy.deepcopy(turn)
            for name, value in fields.items():
                setattr(copy_, name, value)
            return copy_
        nan = _vector([float('nan')] * len(turns[0].observed_vector))
        cases = [(10, 'before', {'observed_vector': nan}, 'a copy with NaN values', True,
                  r'replay: turn 10 refused: '),
                 (20, 'before', {'observed_vector': _vector([1.0, 2.0, 3.0])},
                  'a copy of another length', False, r'replay: turn 20 refused: '),
                 (25, 'before', {'predicted_vector': _vector([])},
                  'a copy without its prediction', False, r'replay: turn 25 refused: ')]
        cases = [c for c in cases if c[4] or not suite.quick]
        copies = {c[0]: c for c in cases}
        since = Since(replay)
        for turn in turns:
            case = copies.get(turn.index)
            if case:
                turn_pub.publish(corrupt(turn, **case[2]))
            turn_pub.publish(turn)
        for index, _, _, label, _, pattern in cases:
            suite.attempt(kind, f'{label} of turn {index} before the real one',
                          lambda pattern=pattern: since.line(pattern))

        def copy_after():
            after = Since(replay)
            other = corrupt(turns[30], observed_vector=_vector(
                np.asarray(turns[30].observed_vector) + 0.5))
            turn_pub.publish(other)
            return after.line(r'replay: .*turn 30\b', timeout=10)
        suite.attempt(kind, 'a copy of turn 30 with other values after the real one',
                      copy_after)
        if not suite.quick:
            def changed_snapshot():
                bad = copy.deepcopy(snapshot)
                bad.regions[-1].learning_progress += 0.5
                changed = Since(replay)
                tree_pub.publish(bad)
                return changed.line(rf'replay: regions at turn {snapshot.turn_index} differ: ')
            suite.attempt(kind, 'a snapshot with a changed region', changed_snapshot)

        def matches():
            again = Since(replay)
            tree_pub.publish(snapshot)
            return again.line(rf'replay: regions at turn {snapshot.turn_index} match')
        suite.attempt(kind, 'the replay goes on: the real turns after the copies rebuild the '
                      'recorded tree', matches, check=True)

        def real_not_refused():
            text = replay.text()[since.start:]
            twice = {index: len(re.findall(rf'replay: turn {index} refused: ', text))
                     for index in copies}
            if any(count != 1 for count in twice.values()):
                raise Failure(f"'turn N refused' lines per copied turn (the copy refused, the "
                              f'real turn learned): {twice}')
        suite.attempt(kind, 'the real turn after each refused copy: not said refused too',
                      real_not_refused)
    finally:
        side.node.destroy_publisher(turn_pub)
        side.node.destroy_publisher(tree_pub)


def hostile_recorder(suite, kind):
    """Send RunInfos whose run id names no folder, a second run's RunInfo: a recorder each."""
    from curiosity_common.ros.qos import RUN_INFO_QOS, TREE_PUBLISHER_QOS, TURN_PUBLISHER_QOS
    from curiosity_common.topics import RUN_INFO_TOPIC, TREE_TOPIC, TURN_TOPIC
    from curiosity_msgs.msg import InterestTree, Region, RunInfo, Turn
    side = suite.side()
    outside = pathlib.Path(tempfile.gettempdir()) / f'faults-outside-{os.getpid()}'
    cases = [('a run id with ../ (out of bag_root)', ['../escaped'], True),
             ('an absolute run id', [str(outside)], False),
             ("the run id '..'", ['..'], False),
             ('a run id with a tab', ['run\tid'], False),
             ("a second run's RunInfo while recording", ['first', 'second'], False)]
    for number, (label, run_ids, in_quick) in enumerate(cases):
        if suite.quick and not in_quick:
            continue

        def attempt(number=number, run_ids=run_ids):
            folder = suite.folder / f'recorder{number}'
            folder.mkdir()
            recorder = suite.procs.node('recorder', 'curiosity_bag', 'recorder', '-p',
                                        'log_every_s:=0.0', up='recorder up', cwd=folder)
            publishers = []
            try:
                since = Since(recorder)
                for run_id in run_ids:
                    info = side.node.create_publisher(RunInfo, RUN_INFO_TOPIC, RUN_INFO_QOS)
                    publishers.append(info)
                    side.matched(info)
                    info.publish(RunInfo(run_id=run_id, preset='experiment2', seed=1,
                                         turns_requested=1, parameters_json='{}'))
                    if len(publishers) == 1:
                        since.line(r'recording run ')
                turn = side.node.create_publisher(Turn, TURN_TOPIC, TURN_PUBLISHER_QOS)
                tree = side.node.create_publisher(InterestTree, TREE_TOPIC, TREE_PUBLISHER_QOS)
                publishers += [turn, tree]
                side.matched(turn)
                side.matched(tree)
                sent = Turn(index=0, seed=1, status=0, competence=0.25,
                            observed_vector=_vector([0.5] * 4))
                turn.publish(sent)
                tree.publish(InterestTree(turn_index=0, regions=[Region(
                    id=0, parent_id=-1, is_leaf=True, lower_child_id=-1, upper_child_id=-1,
                    point_count=1, point_turn_indices=array.array('I', [0]))]))
                code = recorder.wait_exit(CALL_TIMEOUT_S)
                if code != 0:
                    raise Failure(f'the recorder did not close its bag and exit 0 (code {code}): '
                                  f'{_tail(recorder.text())}')
            finally:
                for publisher in publishers:
                    side.node.destroy_publisher(publisher)
                recorder.stop()
            text = recorder.text()
            if 'Traceback' in text or 'recording stopped' in text:
                raise Failure(f'the recorder failed: {_tail(text)}')
            strays = [p for p in folder.iterdir() if p.name != 'bags']
            if strays or outside.exists():
                raise Failure(f'the recorder wrote outside its bag_root: '
                              f'{strays or [outside]}')
            bags = [p for p in (folder / 'bags').iterdir() if p.is_dir()]
            if len(bags) != 1 or bag_turn_keys(bags[0]) != {0: turn_key(sent)}:
                raise Failure(f'the turn is not in one bag under bags/: {bags}')
            warned = [line for line in text.splitlines() if 'WARN' in line]
            if not warned:
                raise Failure('no line names the bad run id')
            return warned[0][warned[0].index(']: ') + 3:][:200]
        suite.attempt(kind, label, attempt)
    shutil.rmtree(outside, ignore_errors=True)


# -- SIGKILL of each node mid-run -----------------------------------------------------------

RUN_ID = 'faults'
RUN_TIME_SCALE = 0.05    # motions at 1/20 of the robot's speed: a few turns a second, little CPU
AFTER_TURNS = 2          # OK turns the run must make after a recovery before the next kill


class KillRun:
    """One run through the five nodes (the README's graph by hand), its nodes killed in turn."""

    def __init__(self, suite, turns):
        self.suite, self.turns = suite, turns
        self.folder = suite.folder / 'run'
        self.folder.mkdir(exist_ok=True)
        self.side, self.commands = suite.run_side(), suite.run_procs
        self.monitor = TurnMonitor(self.side)
        self.bags = []               # the run's bag folders (the parent run's), in order
        self.child = None            # the resumed run's bag
        self.windows = {}            # kind -> (first, last) turn index around its kill
        self.procs = {}
        # All at once: curiosity waits for the bridge, perception and its 3 turn listeners
        # (the recorder, wac and this suite) before its first turn.
        for name in ('bridge', 'perception', 'recorder', 'wac', 'curiosity'):
            self.procs[name] = self.start(name)
        for name in ('bridge', 'perception', 'recorder', 'wac', 'curiosity'):
            self.procs[name].wait_log(self.up(name), UP_TIMEOUT_S)
        self.progress(AFTER_TURNS, 0.0, UP_TIMEOUT_S)
        self.bags.append(self.bag_of(self.procs['recorder']))

    def args(self, name, **extra):
        """Return (package, executable, ros-args) of a node of the run."""
        if name == 'bridge':
            return 'cozmo_bridge', 'bridge', [
                '-p', 'camera_rate_hz:=0.0', '-p', f'time_scale:={RUN_TIME_SCALE}',
                '-p', f'layout_file:={small_camera_layout(self.suite.folder)}']
        if name in HOSTILE_NODES:
            package, exe, args, _ = HOSTILE_NODES[name]
            return package, exe, args
        if name == 'recorder':
            # A file every 10 turns: a killed recorder leaves finished files and one being written.
            return 'curiosity_bag', 'recorder', ['-p', 'bag_root:=bags', '-p', 'split_turns:=10']
        values = {'preset': 'experiment2', 'seed': 3, 'turns': self.turns, 'run_id': RUN_ID,
                  'action_timeout_s': 1.5, 'service_timeout_s': 1.5, 'log_every_n_turns': 0,
                  'wait_for_turn_subscribers': 3}
        values.update(extra)
        return 'curiosity', 'curiosity', [a for k, v in values.items()
                                          for a in ('-p', f'{k}:={v}')]

    @staticmethod
    def up(name):
        """Return the line a node of the run logs once it is up."""
        return {'recorder': r'recorder up', 'curiosity': r'curiosity up'}.get(
            name, HOSTILE_NODES.get(name, (None,) * 4)[3])

    def start(self, name, **extra):
        """Start a node of the run (not waited for)."""
        package, exe, args = self.args(name, **extra)
        return self.commands.start(name, package, exe, *args, cwd=self.folder)

    def restart(self, name, **extra):
        """Start a node again after its kill; wait until it is up."""
        self.procs[name] = self.start(name, **extra)
        self.procs[name].wait_log(self.up(name), UP_TIMEOUT_S)
        return self.procs[name]

    def bag_of(self, recorder):
        """Return the bag folder a recorder's log names."""
        found = recorder.wait_log(r'recording run \S+ .*\) into (\S+);', UP_TIMEOUT_S)
        return self.folder / found.group(1)

    def progress(self, turns, since, timeout=CALL_TIMEOUT_S * 3):
        """Wait until the run made `turns` STATUS_OK turns after the monotonic time since."""
        curiosity = self.procs['curiosity']

        def going():
            if not curiosity.alive():
                raise Failure(f'curiosity exited {curiosity.popen.returncode}: '
                              f'{_tail(curiosity.text())}')
            return self.monitor.ok_since(since) >= turns
        wait_until(going, timeout, f'{turns} turns of the run')

    def kill_and_restart(self, kind, name, failed_line=None):
        """SIGKILL a node, wait for the run to notice (if it does), start the node again."""
        curiosity = self.procs['curiosity']
        since = Since(curiosity)
        first = self.monitor.last_index()
        self.procs[name].kill()
        line = since.line(r'turn \d+ failed: ' + failed_line, 60) if failed_line else ''
        self.restart(name)
        self.progress(AFTER_TURNS, time.monotonic())
        no_traceback(curiosity)
        self.windows[kind] = (first, self.monitor.last_index())
        return line[line.find(']: ') + 3:] if line else ''


def kill_perception(run, kind):
    """SIGKILL perception mid-run: the turns meanwhile fail, named; restarted, the run goes on."""
    return run.kill_and_restart(kind, 'perception', r'no observation within')


def kill_bridge(run, kind):
    """SIGKILL the bridge mid-run: the turns meanwhile fail, named; restarted, the run goes on."""
    return run.kill_and_restart(kind, 'bridge', r'(?:the bridge did not accept|no motion result)')


def kill_wac(run, kind):
    """SIGKILL wac mid-run: the run goes on; the restarted wac follows it, naming the gap."""
    from curiosity_common.topics import EVALUATE_SERVICE
    from std_srvs.srv import Trigger
    run.kill_and_restart(kind, 'wac')
    wac = run.procs['wac']
    wac.wait_log(r'categories at turn \d+')
    client = run.side.node.create_client(Trigger, EVALUATE_SERVICE)
    try:
        answer = run.side.call_again(client, Trigger.Request(), timeout=90)
    finally:
        run.side.node.destroy_client(client)
    gap = re.search(r'\| tree points whose turn never arrived \| (\d+) \|', answer.message)
    if not answer.success or not gap or int(gap.group(1)) == 0:
        raise Failure(f'the restarted wac does not name the turns it missed: '
                      f'{answer.message[:300]!r}')
    no_traceback(wac)
    again = f' (asked {run.side.sent} times)' if run.side.sent > 1 else ''
    return (f'the restarted wac evaluates{again}, naming {gap.group(1)} tree points whose turn '
            f'it missed')


def copy_live_bag(bag, target, tries=10):
    """Copy a bag folder the recorder is writing; a file it moves meanwhile means try again."""
    # A split or a metadata write renames files out of .writing/ while copytree walks it.
    for attempt in range(tries):
        try:
            shutil.copytree(bag, target)
            return
        except shutil.Error as exc:
            shutil.rmtree(target, ignore_errors=True)
            if attempt == tries - 1:
                raise Failure(f'no copy of the live bag {bag} in {tries} tries: {exc}') from None


def kill_recorder(run, kind):
    """SIGKILL the recorder mid-run, `reindex` its bag, start it again: no recorded turn lost."""
    recorder, bag = run.procs['recorder'], run.bags[-1]
    wanted = 12 if run.suite.quick else 25      # past the first split (or two)
    wait_until(lambda: run.monitor.last_index() >= wanted, CALL_TIMEOUT_S * 3,
               f'{wanted} turns before the kill')
    first = run.monitor.last_index()
    before_copy = run.folder / 'recorded-before-the-kill'
    copy_live_bag(bag, before_copy)
    recorder.kill()
    reindex = executable('curiosity_bag', 'reindex')
    copied = reindex_here(before_copy)
    if copied.returncode != 0:
        raise Failure(f'reindex of the copy taken before the kill: {_tail(copied.stderr)}')
    before = bag_turn_keys(before_copy)
    shutil.rmtree(before_copy)
    result = run.commands.run([reindex, str(bag)])
    text = result.stdout + result.stderr
    if result.returncode != 0 or 'Traceback' in text or 'rebuilt from' not in result.stdout:
        raise Failure(f'reindex of the killed bag exited {result.returncode}: {_tail(text)}')
    after = bag_turn_keys(bag)
    lost = sum(1 for i, key in before.items() if after.get(i) != key)
    run.suite.ready_bag = bag
    run.suite.bag_ready.set()
    restarted = run.restart('recorder')
    run.bags.append(run.bag_of(restarted))
    run.progress(AFTER_TURNS, time.monotonic())
    no_traceback(run.procs['curiosity'], restarted)
    run.windows[kind] = (first, run.monitor.last_index())
    return lost, (f'{len(before)} turns readable before the kill, {len(after)} after reindex '
                  f'(reindex: {" | ".join(result.stdout.strip().splitlines()[-2:])})')


def hostile_poses(run, kind):
    """Poses of NaN and inf on /cozmo/pose (the curiosity node takes only their arrival)."""
    from curiosity_common.topics import POSE_TOPIC
    from curiosity_msgs.msg import RobotPose
    publisher = run.side.node.create_publisher(RobotPose, POSE_TOPIC, 10)
    try:
        run.side.matched(publisher)
        for label, pose in (('a pose of NaN', RobotPose(x_mm=float('nan'),
                                                        heading_deg=float('nan'))),
                            ('a pose of +-inf', RobotPose(x_mm=float('inf'),
                                                          y_mm=float('-inf')))):
            def attempt(pose=pose):
                for _ in range(20):
                    publisher.publish(pose)
                run.progress(AFTER_TURNS // 2, time.monotonic())
                no_traceback(run.procs['curiosity'])
            run.suite.attempt(kind, f'{label} (x20) mid-run: the run goes on', attempt)
    finally:
        run.side.node.destroy_publisher(publisher)


def kill_curiosity(run, kind):
    """SIGKILL curiosity mid-run: the recorder closes the bag; resumed from it, the run ends."""
    curiosity, recorder, bag = run.procs['curiosity'], run.procs['recorder'], run.bags[-1]
    first = run.monitor.last_index()
    curiosity.kill()
    if run.suite.quick:
        # DDS notices a killed participant after its lease (Fast DDS: 20 s); --quick does not
        # wait for the recorder to see the node leave, it stops the recorder (Ctrl-C).
        code = recorder.stop()
        left = recorder.wait_log(r'recorder shutting down \(\d+ turns')
    else:
        code = recorder.wait_exit(60)
        left = recorder.wait_log(r'the curiosity node left the graph after \d+ (?:of \d+ )?turns')
    if code != 0:
        raise Failure(f'the recorder did not close the bag and exit 0 (code {code}): '
                      f'{_tail(recorder.text())}')
    before = bag_turn_keys(bag)
    extra = 4 if run.suite.quick else 20
    child_id = f'{RUN_ID}-resumed'
    # Both at once: the resumed curiosity waits for its 3 turn listeners (the new recorder).
    recorder = run.procs['recorder'] = run.start('recorder')
    resumed = run.procs['curiosity'] = run.start(
        'curiosity', resume_from=bag.relative_to(run.folder), turns=extra, run_id=child_id)
    recorder.wait_log(run.up('recorder'), UP_TIMEOUT_S)
    line = resumed.wait_log(r'resuming run \S+: re-derived (\d+) turns.*', UP_TIMEOUT_S)
    code = resumed.wait_exit(UP_TIMEOUT_S)
    if code != 0 or f'{extra} turns done' not in resumed.text():
        raise Failure(f'the resumed run did not end by itself with exit 0 (code {code}): '
                      f'{_tail(resumed.text())}')
    code = recorder.wait_exit(60)
    if code != 0:
        raise Failure(f"the resumed run's recorder did not exit 0 (code {code}): "
                      f'{_tail(recorder.text())}')
    run.child = run.bag_of(recorder)
    after = bag_turn_keys(bag)
    lost = sum(1 for i, key in before.items() if after.get(i) != key)
    from curiosity_bag.bag_reader import RunBag
    child = RunBag(run.child)
    indices = [int(t.index) for t in child.turns()]
    start = max(before) + 1
    if indices != list(range(start, start + extra)) or child.info['parent_run_id'] != bag.name:
        raise Failure(f'the resumed run recorded turns {indices[:3]}..{indices[-3:]} with parent '
                      f"{child.info['parent_run_id']!r}; expected {start}.. of {bag.name}")
    if 'Traceback' in resumed.text() + recorder.text():
        raise Failure(f'a traceback: {_tail(resumed.text() + recorder.text(), 12)}')
    run.windows[kind] = (first, run.monitor.last_index())
    return lost, f'{left.group(0)}; {line.group(0)}; {extra} more turns recorded, exit 0'


def end_run(run):
    """End a run that was not resumed: Ctrl-C of curiosity, then the recorder closes."""
    run.procs['curiosity'].clean_stop()
    code = run.procs['recorder'].wait_exit(60)
    if code != 0:
        raise Failure(f'the recorder did not close the bag and exit 0 (code {code})')


def run_intact(run):
    """Return {kind: lost turns} of the kill windows, and a line on the whole run."""
    recorded = {}
    for bag in run.bags:
        for index, key in bag_turn_keys(bag).items():
            recorded.setdefault(index, set()).add(key)
    last = max(recorded)
    heard = {i: k for i, k in run.monitor.keys.items() if i <= last}
    missing = sorted(i for i, key in heard.items() if key not in recorded.get(i, ()))
    if run.child is not None:
        child = bag_turn_keys(run.child)
        missing += sorted(i for i, key in run.monitor.keys.items()
                          if i > last and child.get(i) != key)
    holes = sorted(set(range(last + 1)) - set(recorded))
    lost = {kind: sum(1 for i in missing if a - 5 <= i <= b + 5)
            for kind, (a, b) in run.windows.items()}
    return lost, missing, holes, (f'{len(recorded)} turns in {len(run.bags)} bag(s) of the run'
                                  + (f' + {len(bag_turn_keys(run.child))} resumed'
                                     if run.child else '')
                                  + f'; {len(heard)} heard by the suite, all recorded the same'
                                  if not missing else '')


KILLS = {'curiosity-pose': hostile_poses, 'kill-recorder': kill_recorder,
         'kill-perception': kill_perception, 'kill-wac': kill_wac, 'kill-bridge': kill_bridge,
         'kill-curiosity': kill_curiosity}


def kill_kinds(suite, kinds):
    """Run the graph, kill its nodes in turn (each kill kind asked for), check its bags."""
    wanted = [k for k in KILLS if k in kinds]
    try:
        run = KillRun(suite, 5000 if set(wanted) - {'curiosity-pose'} else 60)
    except Failure as error:
        for kind in wanted + (['bag-play'] if 'bag-play' in kinds else []):
            suite.tally.add(kind, 'starting the run', False, detail=str(error), check=True)
        return None
    results = {}
    for kind in wanted:
        if kind == 'curiosity-pose':
            hostile_poses(run, kind)
            continue
        outcome = {}

        def attempt(kind=kind, outcome=outcome):
            outcome['result'] = KILLS[kind](run, kind)
            return outcome['result']
        results[kind] = suite.attempt(kind, f'SIGKILL of {kind[5:]} mid-run', attempt)
        if not results[kind].clean and not run.procs['curiosity'].alive() \
                and kind != 'kill-curiosity':
            break
    try:
        if 'kill-curiosity' not in wanted:
            if run.turns == 60:
                run.procs['curiosity'].wait_exit(UP_TIMEOUT_S)
                run.procs['recorder'].wait_exit(60)
            else:
                end_run(run)
        lost, missing, holes, line = run_intact(run)
    except Failure as error:
        for kind in results:
            suite.tally.add(kind, 'the run ends, its bags read', False, detail=str(error),
                            check=True)
        return run
    # A turn missing outside every kill's window counts for the last kill (the run lost it).
    outside = len(missing) - sum(lost.values())
    for number, kind in enumerate(results):
        def intact(kind=kind, extra=outside if number == len(results) - 1 else 0):
            count = lost.get(kind, 0) + max(0, extra)
            return count, (line if not count else
                           f'turns heard but missing from the bags, or changed: {missing[:20]}')
        suite.attempt(kind, 'every turn recorded before the kill is in the bags, the same',
                      intact, check=True)
    if holes:
        suite.tally.add(wanted[-1], 'the bags hold every turn index of the run', False,
                        detail=f'indices missing: {holes[:20]}', check=True)
    alive = [name for name in ('bridge', 'perception', 'wac') if run.procs[name].alive()]
    for name in alive:                       # Ctrl-C to all three, then each must exit 0
        run.procs[name].interrupt()
    for name in alive:
        suite.attempt(wanted[-1] if wanted else 'bag-play',
                      f'{name} stops cleanly after the run (exit 0, no traceback)',
                      run.procs[name].clean_stop, check=True)
    return run


def bag_play(suite, kind, bag, side, commands):
    """`ros2 bag play` of a run's bag: every recorded turn delivered, the same, in order."""
    monitor = TurnMonitor(side)
    recorded = bag_turn_keys(bag)
    # --quick plays at 50 times the recorded speed (the README's 20 in the full suite).
    plays = [('ros2 bag play BAG --rate 50', ['--rate', '50'])] if suite.quick else [
        ('ros2 bag play BAG --rate 20', ['--rate', '20']),
        ('ros2 bag play BAG --as-fast-as-possible', ['--as-fast-as-possible'])]
    for label, args in plays:

        def attempt(args=args):
            monitor.keys.clear()
            del monitor.arrived[:]
            result = commands.ros2('bag', 'play', str(bag), *args, '--topics',
                                   '/curiosity/turn', timeout=300)
            text = result.stdout + result.stderr
            if result.returncode != 0 or 'Traceback' in text:
                raise Failure(f'exit code {result.returncode}: {_tail(text)}')
            wait_until(lambda: monitor.count() >= len(recorded), CALL_TIMEOUT_S,
                       f'{len(recorded)} turns delivered (got {monitor.count()})')
            order = [i for _, i, _ in monitor.arrived]
            if monitor.keys != recorded or order != sorted(order):
                raise Failure(f'{monitor.count()} turns delivered of {len(recorded)}; '
                              f'differ or out of order')
            return f'{len(recorded)} of {len(recorded)} recorded turns delivered, in order'
        suite.attempt(kind, label, attempt)
    if not suite.quick:
        damaged = [('a bag with a changed byte in a turn', damage_value()),
                   ('a bag whose last file was cut', damage_cut(2, _in_last_turn)),
                   ('a bag with a chunk length set to 2^40',
                    damage_chunk_length(lambda old: 2**40))]
        for number, (label, damage) in enumerate(damaged):
            def attempt(number=number, damage=damage):
                bag = write_test_bag(suite.folder / 'bags' / f'play{number}')
                recorded = bag_turn_keys(bag)
                damage(bag)
                monitor.keys.clear()
                del monitor.arrived[:]
                result = commands.ros2('bag', 'play', str(bag), '--rate', '100',
                                       '--topics', '/curiosity/turn', timeout=120)
                text = result.stdout + result.stderr
                lines = result.stderr.strip().splitlines()
                if 'Traceback' in text:
                    raise Failure(f'a traceback: {_tail(text)}')
                if result.returncode == 0:
                    wait_until(lambda: monitor.count() >= len(recorded), CALL_TIMEOUT_S,
                               f'{len(recorded)} turns delivered (got {monitor.count()})')
                    if monitor.keys != recorded:
                        raise Failure('the turns delivered differ from the recorded ones')
                    return f'exit 0, {len(recorded)} of {len(recorded)} turns delivered'
                if result.returncode != 1 or len(lines) != 1 or str(bag) not in lines[0]:
                    raise Failure(f'exit code {result.returncode}, expected 0, or 1 with one '
                                  f'line naming the bag: {_tail(text)}')
                return lines[0]
            suite.attempt(kind, f'ros2 bag play of {label}', attempt)
    side.node.destroy_subscription(monitor.subscription)


# -- the suite ------------------------------------------------------------------------------

class Suite:
    """What the kinds share: the folder, the processes, the tally, the rclpy side."""

    def __init__(self, folder, domain_id, run_domain_id, quick):
        self.folder, self.quick = pathlib.Path(folder), quick
        self.domain_id, self.run_domain_id = domain_id, run_domain_id
        # The run (its kills, then bag play) is the longest kind: the other kinds' processes run
        # beside it at a lower priority.
        self.procs = Procs(self.folder, self.env(domain_id), nice=10)
        self.run_procs = Procs(self.folder, self.env(run_domain_id), prefix='run-')
        self.tally = Tally()
        self._side = self._run_side = None
        self.bag_ready = threading.Event()     # the recorder's SIGKILL left a reindexed bag
        self.ready_bag = None
        self._played = threading.Lock()
        self.graph = Graph(self)
        self.wac_feed = None

    @staticmethod
    def env(domain_id):
        """Return the environment of the suite's processes on a domain, kept on this host."""
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), PYTHONUNBUFFERED='1',
                   ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS='127.0.0.1')
        env.pop('CURIOSITY_EXECUTOR', None)
        return env

    def claim_play(self):
        """Return True once: to whoever plays the bag (bag-play is tried once)."""
        return self._played.acquire(blocking=False)

    def side(self):
        """Return the suite's rclpy side on its domain, started on first use."""
        if self._side is None:
            self._side = Side(self.domain_id)
        return self._side

    def run_side(self):
        """Return the suite's rclpy side on the run's domain, started on first use."""
        if self._run_side is None:
            self._run_side = Side(self.run_domain_id)
        return self._run_side

    def attempt(self, kind, case, function, check=False):
        """Run one case; record it clean unless it raised Failure (or anything else)."""
        try:
            result = function()
        except Failure as error:
            return self.tally.add(kind, case, False, detail=str(error), check=check)
        except Exception as error:  # noqa: B902 - the suite's own fault: report, go on
            return self.tally.add(kind, case, False, check=check,
                                  detail=f'the suite failed: {type(error).__name__}: {error}')
        lost, detail = (result if isinstance(result, tuple) else
                        (result, '') if isinstance(result, int) else (0, result or ''))
        return self.tally.add(kind, case, True, lost=lost, detail=detail, check=check)

    def close(self):
        """Stop every process, shut the sides down."""
        self.procs.stop_all()
        self.run_procs.stop_all()
        for side in (self._side, self._run_side):
            if side is not None:
                side.close()


STARTUP_KINDS = ('startup-parameters', 'params-file', 'names', 'layouts')
BAG_KINDS = ('bag-chunk-length', 'bag-crc', 'bag-truncated', 'bag-empty-file', 'bag-foreign',
             'bag-root-file')
HOSTILE_KINDS = {'wac-turns': hostile_wac_turns, 'wac-duplicates': hostile_wac_duplicates,
                 'wac-trees': hostile_wac_trees, 'wac-ground-truth': hostile_wac_ground_truth,
                 'perception-frames': hostile_perception, 'bridge-goals': hostile_bridge,
                 'service-ints': hostile_service_calls, 'replay-turns': hostile_replay,
                 'recorder-run-info': hostile_recorder}
KINDS = STARTUP_KINDS + BAG_KINDS + ('bag-play',) + tuple(HOSTILE_KINDS) + tuple(KILLS)


def run_kinds(suite, kinds):
    """Do the run on a domain of its own: its kills, then `ros2 bag play` of its bag."""
    run = kill_kinds(suite, kinds)
    if run is not None and 'bag-play' in kinds and suite.claim_play():
        bag_play(suite, 'bag-play', run.bags[-1], run.side, run.commands)
    suite.bag_ready.set()          # nothing more to wait for


def early_bag_play(suite, kinds):
    """
    With --quick, play the bag the recorder's SIGKILL left (reindexed) on the other domain.

    It is a whole recorded run up to the kill; playing it there, once the hostile kinds are
    done, takes the play off the run's time. Without that bag the run plays its own at its end.
    """
    if not suite.quick or 'bag-play' not in kinds or 'kill-recorder' not in kinds:
        return
    if suite.bag_ready.wait(UP_TIMEOUT_S * 3) and suite.ready_bag and suite.claim_play():
        bag_play(suite, 'bag-play', suite.ready_bag, suite.side(), suite.procs)


def run_suite(suite, kinds):
    """Try every case of the kinds asked for."""
    cases = [c for c in startup_cases(suite, suite.quick) + bag_cases(suite, suite.quick)
             if c[0] in kinds]
    with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
        running = None
        if any(k in KILLS for k in kinds) or 'bag-play' in kinds:
            running = pool.submit(run_kinds, suite, kinds)
        futures = [pool.submit(suite.attempt, *case) for case in cases]
        needed = {'wac-turns': ['wac'], 'wac-duplicates': ['wac'], 'wac-trees': ['wac'],
                  'wac-ground-truth': ['wac'], 'perception-frames': ['perception'],
                  'bridge-goals': ['bridge'], 'service-ints': ['wac', 'perception', 'bridge'],
                  'replay-turns': ['replay'], 'recorder-run-info': []}
        nodes = sorted({n for k in kinds if k in needed for n in needed[k]})
        if any(k in needed for k in kinds):
            try:
                suite.graph.ensure(*nodes)
            except Failure as error:
                for kind in kinds:
                    if kind in needed:
                        suite.tally.add(kind, 'the nodes to send to', False,
                                        detail=str(error), check=True)
                nodes = None
        for kind, function in HOSTILE_KINDS.items():
            if kind == 'recorder-run-info' and suite.wac_feed is not None:
                suite.wac_feed.close()
                suite.wac_feed.closed = True
            if kind in kinds and nodes is not None:
                try:
                    function(suite, kind)
                except Failure as error:
                    suite.tally.add(kind, 'setting the kind up', False, detail=str(error),
                                    check=True)
        if suite.wac_feed is not None:
            if not getattr(suite.wac_feed, 'closed', False):
                suite.wac_feed.close()
            first = next(k for k in kinds if k.startswith('wac-'))
            suite.attempt(first, 'wac stops cleanly after them (exit 0, no traceback)',
                          lambda: suite.graph.release('wac'), check=True)
        if 'replay' in suite.graph.procs:
            suite.attempt('replay-turns', 'the replay node stops cleanly after them (exit 0, '
                          'no traceback)', lambda: suite.graph.release('replay'), check=True)
        early_bag_play(suite, kinds)
        for future in futures + ([running] if running else []):
            future.result()


def parse_args(argv=None):
    """Return the command line's options."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--quick', action='store_true',
                        help='a few cases of every kind (what test/test_faults.py runs)')
    parser.add_argument('--kinds', default='', help='comma-separated kinds (default: all)')
    parser.add_argument('--json', type=pathlib.Path, help='write every case to this file')
    parser.add_argument('--keep', type=pathlib.Path,
                        help='keep the logs and bags in this folder (default: a temporary one)')
    parser.add_argument('--domain-id', type=int,
                        help='ROS_DOMAIN_ID of the suite (default: a free one from 200 on)')
    parser.add_argument('--list', action='store_true', help='list the kinds and exit')
    return parser.parse_args(argv)


def main(argv=None):
    """Run the suite; return 1 if a case was not handled cleanly or lost data."""
    args = parse_args(argv)
    if args.list:
        print('\n'.join(KINDS))
        return 0
    kinds = [k for k in args.kinds.split(',') if k] or list(KINDS)
    unknown = sorted(set(kinds) - set(KINDS))
    if unknown:
        print(f"faults: unknown kind(s) {', '.join(unknown)}; --list names them",
              file=sys.stderr)
        return 2
    kinds = [k for k in KINDS if k in kinds]
    from curiosity_bringup.experiment import free_domain_id
    from curiosity_bringup.experiment_plan import default_domain_id
    if args.domain_id is None:
        args.domain_id = free_domain_id(default_domain_id())
    run_domain_id = free_domain_id(default_domain_id(os.getpid() + 1))
    if run_domain_id == args.domain_id:
        run_domain_id = free_domain_id(default_domain_id(os.getpid() + 2))
    folder = args.keep or pathlib.Path(tempfile.mkdtemp(prefix='faults-'))
    folder.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    load = os.getloadavg()[0]
    print(f"fault-injection suite{' (quick)' if args.quick else ''}: {len(kinds)} kinds, "
          f'ROS_DOMAIN_ID {args.domain_id} (the run {run_domain_id}), in {folder}', flush=True)
    suite = Suite(folder, args.domain_id, run_domain_id, args.quick)
    try:
        run_suite(suite, kinds)
    finally:
        suite.close()
        if args.keep is None:
            shutil.rmtree(folder, ignore_errors=True)
    rows = suite.tally.rows(kinds)
    wall = time.monotonic() - started
    print()
    print(table(rows))
    failed = [c for c in suite.tally.cases if not c.clean]
    _, tried, clean, lost = rows[-1]
    checks = [c for c in suite.tally.cases if c.check]
    print(f'\n{tried} inputs of {len(kinds)} kinds tried in {wall:.0f} s (load '
          f'{load:.1f} -> {os.getloadavg()[0]:.1f}): {clean} handled cleanly, '
          f'{tried - clean} not; {sum(c.clean for c in checks)} of {len(checks)} checks after '
          f'them passed; data lost: {lost} turns')
    import resource
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f'CPU: the suite {own.ru_utime + own.ru_stime:.1f} s, its processes '
          f'{children.ru_utime + children.ru_stime:.1f} s')
    for case in failed:
        print(f'NOT HANDLED: {case.kind}: {case.case}: {case.detail}')
    if args.json:
        args.json.write_text(json.dumps({
            'quick': args.quick, 'kinds': kinds, 'wall_s': round(wall, 1),
            'rows': [dict(zip(('kind', 'tried', 'clean', 'lost'), r)) for r in rows],
            'cases': [dataclasses.asdict(c) for c in suite.tally.cases]}, indent=1) + '\n')
    return 1 if failed or lost else 0


if __name__ == '__main__':
    sys.exit(main())
