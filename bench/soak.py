# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Long runs through the node graph: every node's memory, the turn's time and the bag's bytes.

    source ros2_ws/setup.bash
    python bench/soak.py --turns N [--preset experiment2] [--seed 5] [--every-s 2]
                         [--warm-up TURNS] [--keep DIR] [--json FILE]

Runs `ros2 run curiosity_bringup experiment` (as bench/graph.py does) into a temporary folder
(removed at the end unless --keep) and, while it runs, samples the VmRSS and the CPU time of each
of its five nodes every --every-s seconds. The nodes are the runner's descendants (ppid links of
/proc/*/stat), named from their command lines; of a `ros2 run` wrapper and its child, the deepest
python process is the node. After the run it reads the bag the runner wrote (rosbags, raw: topic,
log time, size) and maps the samples and the bytes to turns:

- a sample belongs to the number of turns whose Turn header stamp is before it; per node, RSS
  at the end of the warm-up and at the last turn, and its growth in kB a turn: the least-squares
  slope of RSS against that turn count over the samples after the warm-up (default 500 turns,
  10 % of N when N < 5000), up to the last turn;
- a turn's wall time is its Turn stamp minus the previous turn's (STATUS_OK turns; the split from
  the Turn's motion_time_s / perception_time_s / model_time_s); medians over an early window,
  turns [500, 1500) (for N < 10,000: [N/20, 3N/20)), and a late one, the last 1,000 turns (the
  last 10 %), and late / early;
- bytes recorded a turn, frames aside (/curiosity/frame and every sensor_msgs/msg/Image topic), by
  topic, in the same two windows: a message counts for the turn whose Turn was recorded nearest
  to it (those more than a median turn gap after the last Turn are 'after the turns', e.g. the
  evaluation);
- issue 16's done-when limits as PASS / FAIL lines: RSS growth <= 2 kB a turn for bridge,
  perception and recorder, <= 20 kB a turn for curiosity and wac; late / early median turn time
  <= 1.25; late / early bytes a turn (frames aside) <= 1.25.

--json FILE gets every sample and every figure. Exit 1 when the run failed, else 0 (FAIL lines
included: they are figures, not errors).
"""

import argparse
import bisect
import json
import os
import pathlib
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import yaml

NODES = {('cozmo_bridge', 'bridge'): 'bridge', ('perception', 'perception'): 'perception',
         ('curiosity', 'curiosity'): 'curiosity', ('curiosity_bag', 'recorder'): 'recorder',
         ('grounding', 'wac'): 'wac'}
NODE_ORDER = ('bridge', 'perception', 'curiosity', 'recorder', 'wac')
# kB a turn after the warm-up (issue 16): the model's own data may grow, nothing else.
RSS_LIMIT_KB = {'bridge': 2.0, 'perception': 2.0, 'recorder': 2.0, 'curiosity': 20.0,
                'wac': 20.0}
RATIO_LIMIT = 1.25
TURN_TOPIC = '/curiosity/turn'
FRAME_TOPIC = '/curiosity/frame'
IMAGE_TYPE = 'sensor_msgs/msg/Image'
PRINT_EVERY_S = 10.0
RUNNER_FIELDS = ('turns_per_s', 'turns_s', 'startup_s', 'stop_s', 'report_s', 'total_s',
                 'embedder', 'detector', 'cpu_s_during_turns', 'pids')


# -- the plan of a soak: windows over the turns --------------------------------------------------

def windows(turns, warm_up=None):
    """Return (warm-up turns, early [a, b), late [a, b)) for a run of `turns` turns."""
    if warm_up is None:
        warm_up = 500 if turns >= 5000 else turns // 10
    if turns >= 10000:
        early, late = (500, 1500), (turns - 1000, turns)
    else:
        early, late = (turns // 20, 3 * turns // 20), (turns - turns // 10, turns)
    return warm_up, early, late


# -- the processes: /proc ------------------------------------------------------------------------

def _stat(pid):
    """Return (ppid, utime + stime in s) of a pid from /proc/<pid>/stat, or None when gone."""
    try:
        fields = pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    except (OSError, IndexError):
        return None
    return int(fields[1]), (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def _cmdline(pid):
    try:
        raw = pathlib.Path(f'/proc/{pid}/cmdline').read_bytes()
    except OSError:
        return []
    return [part.decode(errors='replace') for part in raw.split(b'\0') if part]


def node_name(argv):
    """Return the node an argv runs (bridge, ...), from `ros2 run PKG EXE` or .../lib/PKG/EXE."""
    for i, part in enumerate(argv):
        if part == 'run' and i + 2 < len(argv) and tuple(argv[i + 1:i + 3]) in NODES:
            return NODES[tuple(argv[i + 1:i + 3])]
        path = pathlib.PurePath(part)
        if len(path.parts) >= 3 and path.parts[-3] == 'lib':
            name = NODES.get((path.parts[-2], path.parts[-1]))
            if name:
                return name
    return None


def find_nodes(root_pid):
    """
    Return {node: pid} of the runner's descendants, the deepest python process of each node.

    `ros2 run` is a python process that starts the node's python process as its child: both
    name the node on their command lines, and the child is the one that does the work.
    """
    parents = {}
    for entry in os.scandir('/proc'):
        if entry.name.isdigit():
            stat = _stat(int(entry.name))
            if stat:
                parents[int(entry.name)] = stat[0]
    depth = {root_pid: 0}

    def depth_of(pid, seen=()):
        if pid in depth:
            return depth[pid]
        parent = parents.get(pid)
        if parent is None or parent in (0, 1) or pid in seen:
            return None
        above = depth_of(parent, seen + (pid,))
        depth[pid] = None if above is None else above + 1
        return depth[pid]

    best = {}
    for pid in parents:
        level = depth_of(pid)
        if not level:
            continue
        argv = _cmdline(pid)
        name = node_name(argv)
        if name is None or not pathlib.PurePath(argv[0]).name.startswith('python'):
            continue
        if name not in best or level > best[name][0]:
            best[name] = (level, pid)
    return {name: pid for name, (_, pid) in best.items()}


def rss_kb(pid):
    """Return VmRSS of a pid in kB (from /proc/<pid>/status), or None when gone."""
    try:
        for line in pathlib.Path(f'/proc/{pid}/status').read_text().splitlines():
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        return None
    return None


# -- the run -------------------------------------------------------------------------------------

class RunnerOutput:
    """Reads the runner's output in a thread: its last progress turn and its tail."""

    def __init__(self, stream):
        self.turn, self.lines = 0, []
        self._thread = threading.Thread(target=self._read, args=(stream,), daemon=True)
        self._thread.start()

    def _read(self, stream):
        for line in stream:
            self.lines = (self.lines + [line.rstrip('\n')])[-200:]
            # '[experiment2] turn 150/1500 | ...'
            head = line.split('|')[0].split()
            if len(head) >= 3 and head[1] == 'turn' and '/' in head[2]:
                try:
                    self.turn = int(head[2].split('/')[0])
                except ValueError:
                    pass

    def join(self, timeout=5.0):
        """Wait for the end of the output."""
        self._thread.join(timeout)


def run_and_sample(argv, every_s, turns):
    """Run the runner; return (its exit code, its output's tail, the samples)."""
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               ROS_STATIC_PEERS='127.0.0.1', PYTHONUNBUFFERED='1')
    proc = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, text=True)
    output = RunnerOutput(proc.stdout)
    samples, pids = [], {}
    started = printed = time.monotonic()
    try:
        while True:
            if len(pids) < len(NODES):
                pids.update({n: p for n, p in find_nodes(proc.pid).items() if n not in pids})
            sample = dict(t=time.time(), elapsed_s=round(time.monotonic() - started, 2),
                          runner_turn=output.turn, load1=os.getloadavg()[0], rss_kb={},
                          cpu_s={}, pid={})
            for name, pid in pids.items():
                rss, stat = rss_kb(pid), _stat(pid)
                if rss is not None and stat is not None:
                    sample['rss_kb'][name], sample['cpu_s'][name] = rss, stat[1]
                    sample['pid'][name] = pid
            if sample['rss_kb']:
                samples.append(sample)
            now = time.monotonic()
            if now - printed >= PRINT_EVERY_S:
                printed = now
                rss = ', '.join(f"{n} {sample['rss_kb'][n] / 1024:.0f}" for n in NODE_ORDER
                                if n in sample['rss_kb'])
                print(f"[soak {sample['elapsed_s']:6.0f} s] turn {output.turn}/{turns}, load "
                      f"{sample['load1']:.2f}; RSS MB: {rss or '(no node running)'}", flush=True)
            if proc.poll() is not None:
                break
            time.sleep(max(0.0, every_s - (time.monotonic() - now)))
    except KeyboardInterrupt:
        # The runner stops its nodes in order on SIGINT (a terminal's Ctrl-C reaches it too).
        print('soak: interrupted; stopping the runner ...', file=sys.stderr, flush=True)
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGINT)
        try:
            proc.wait(60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        output.join()
        raise
    proc.wait()
    output.join()
    return proc.returncode, output.lines, samples


# -- the bag -------------------------------------------------------------------------------------

def read_bag(bag):
    """
    Return (turns, messages, msgtypes) of a bag folder.

    turns: [(index, stamp s, log time s, status, motion s, perception s, model s)] by index;
    messages: {topic: ([log time s], [bytes])}; msgtypes: {topic: type}.
    """
    from curiosity_bag.bag_layout import typestore_from_bag
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import get_typestore, Stores
    turns, messages, msgtypes = {}, {}, {}
    with Reader(bag) as reader:
        store = typestore_from_bag(reader.connections, get_typestore(Stores.ROS2_JAZZY))
        for connection, log_ns, data in reader.messages():
            topic = connection.topic
            msgtypes[topic] = connection.msgtype
            times, sizes = messages.setdefault(topic, ([], []))
            times.append(log_ns * 1e-9)
            sizes.append(len(data))
            if topic == TURN_TOPIC:
                turn = store.deserialize_cdr(data, connection.msgtype)
                stamp = turn.header.stamp.sec + turn.header.stamp.nanosec * 1e-9
                turns.setdefault(int(turn.index), (
                    int(turn.index), stamp, log_ns * 1e-9, int(turn.status),
                    float(turn.motion_time_s), float(turn.perception_time_s),
                    float(turn.model_time_s)))
    return [turns[i] for i in sorted(turns)], messages, msgtypes


# -- the figures ---------------------------------------------------------------------------------

def _slope(x, y):
    """Return the least-squares slope of y against x (None with fewer than 2 distinct x)."""
    if len(set(x)) < 2:
        return None
    return float(np.polyfit(np.asarray(x, float), np.asarray(y, float), 1)[0])


def _ratio(late, early):
    return round(late / early, 3) if late is not None and early else None


def memory_figures(samples, stamps, warm_up):
    """Per node: RSS at the warm-up's end and at the last turn (MB), kB a turn after warm-up."""
    last_stamp = stamps[-1] if stamps else float('inf')
    for sample in samples:
        sample['turns_done'] = bisect.bisect_right(stamps, sample['t'])
        sample['during_turns'] = sample['t'] <= last_stamp
    during = [s for s in samples if s['during_turns']]
    figures = {}
    for name in NODE_ORDER:
        series = [(s['turns_done'], s['rss_kb'][name]) for s in during if name in s['rss_kb']]
        after = [(k, r) for k, r in series if k >= warm_up]
        slope = _slope([k for k, _ in after], [r for _, r in after])
        figures[name] = dict(
            samples=len(series), samples_fitted=len(after),
            rss_start_mb=round(series[0][1] / 1024, 1) if series else None,
            rss_warm_up_mb=round(after[0][1] / 1024, 1) if after else None,
            rss_end_mb=round(series[-1][1] / 1024, 1) if series else None,
            rss_peak_mb=round(max(r for _, r in series) / 1024, 1) if series else None,
            kb_per_turn=round(slope, 2) if slope is not None else None)
    return figures


def cpu_figures(samples, window):
    """
    Per node: CPU ms a turn in a window of turns (slope of CPU time against turns done).

    Only the samples up to the last turn count (after it come the evaluation and the stop).
    """
    a, b = window
    inside = [s for s in samples if s.get('during_turns') and a <= s['turns_done'] <= b]
    out = {}
    for name in NODE_ORDER:
        points = [(s['turns_done'], s['cpu_s'][name]) for s in inside if name in s['cpu_s']]
        slope = _slope([k for k, _ in points], [c for _, c in points])
        out[name] = round(1000 * slope, 1) if slope is not None else None
    return out


def turn_figures(turns, window):
    """Medians (ms) of a turn's wall time and its split over the STATUS_OK turns of a window."""
    a, b = window
    by_index = {t[0]: t for t in turns}
    rows = [(t[1] - by_index[t[0] - 1][1], t[4], t[5], t[6]) for t in turns
            if a <= t[0] < b and t[3] == 0 and t[0] - 1 in by_index]
    if not rows:
        return dict(turns=0)
    figures = dict(turns=len(rows))
    for i, key in enumerate(('wall', 'motion', 'perception', 'model')):
        figures[key] = round(1000 * statistics.median(r[i] for r in rows), 2)
    figures['other'] = round(1000 * statistics.median(r[0] - r[1] - r[2] - r[3]
                                                      for r in rows), 2)
    span = by_index[max(i for i in by_index if i < b)][1] - by_index[
        min(i for i in by_index if i >= a)][1]
    figures['turns_per_s'] = round((len(rows) - 1) / span, 2) if span > 0 else None
    return figures


def assign_turns(turns, messages):
    """
    Return {topic: (turn index array, bytes array)}: each message's turn.

    A message counts for the turn whose Turn was recorded nearest in time (a turn's frame and
    observation are published just before its Turn, its tree just after); one recorded more
    than a median turn gap after the last Turn (the evaluation) gets index -1: after the turns.
    """
    logs = np.array([t[2] for t in turns])
    order = np.argsort(logs, kind='stable')
    logs, index = logs[order], np.array([t[0] for t in turns])[order]
    end = logs[-1] + (float(np.median(np.diff(logs))) if len(logs) > 1 else 0.0)
    assigned = {}
    for topic, (times, sizes) in messages.items():
        times = np.asarray(times, float)
        right = np.clip(np.searchsorted(logs, times), 0, len(logs) - 1)
        left = np.clip(right - 1, 0, len(logs) - 1)
        nearest = np.where(np.abs(times - logs[left]) <= np.abs(logs[right] - times), left, right)
        assigned[topic] = (np.where(times > end, -1, index[nearest]), np.asarray(sizes))
    return assigned


def byte_figures(assigned, msgtypes, window):
    """Bytes a turn by topic in a window of turns [a, b), frames aside and frames."""
    a, b = window
    by_topic = {topic: round(float(sizes[(turn >= a) & (turn < b)].sum()) / max(1, b - a), 1)
                for topic, (turn, sizes) in assigned.items()}
    frames = {t for t, kind in msgtypes.items() if t == FRAME_TOPIC or kind == IMAGE_TYPE}
    return dict(frames_aside=round(sum(v for t, v in by_topic.items() if t not in frames), 1),
                frames=round(sum(v for t, v in by_topic.items() if t in frames), 1),
                by_topic=by_topic)


def limits(memory, early, late, early_bytes, late_bytes):
    """Return [(text, passed)] of issue 16's done-when limits."""
    lines = []
    for name in NODE_ORDER:
        growth = memory[name]['kb_per_turn']
        lines.append((f'{name} RSS growth {growth} kB/turn <= {RSS_LIMIT_KB[name]:g}',
                      growth is not None and growth <= RSS_LIMIT_KB[name]))
    ratio = _ratio(late.get('wall'), early.get('wall'))
    lines.append((f'median turn time late/early {ratio} <= {RATIO_LIMIT}',
                  ratio is not None and ratio <= RATIO_LIMIT))
    ratio = _ratio(late_bytes['frames_aside'], early_bytes['frames_aside'])
    lines.append((f'bytes/turn (frames aside) late/early {ratio} <= {RATIO_LIMIT}',
                  ratio is not None and ratio <= RATIO_LIMIT))
    return lines


# -- the shell -----------------------------------------------------------------------------------

def _table(figures):
    early, late = figures['windows']['early'], figures['windows']['late']
    head_e, head_l = f'[{early[0]}, {early[1]})', f'[{late[0]}, {late[1]})'
    lines = [f"\n{figures['preset']} seed {figures['seed']}: {figures['turns']} turns "
             f"({figures['ok_turns']} OK) in {figures['runner'].get('turns_s')} s, "
             f"{figures['runner'].get('turns_per_s')} turns/s; load average during the run "
             f"{figures['load']['min']}-{figures['load']['max']} (median "
             f"{figures['load']['median']}), {figures['load']['cpus']} CPUs",
             f"\nmemory (RSS, MB; growth fitted on turns >= {figures['windows']['warm_up']}, "
             f"{figures['samples']} samples every {figures['every_s']} s)",
             f"{'node':<11}{'start':>8}{'warm-up':>9}{'end':>8}{'peak':>8}{'kB/turn':>9}"
             f"{'CPU ms/turn':>13}{'':>3}{'(early -> late)':<16}"]
    for name, m in figures['memory'].items():
        ce, cl = figures['cpu_ms_per_turn']['early'][name], figures['cpu_ms_per_turn']['late'][
            name]
        lines.append(f"{name:<11}{m['rss_start_mb']!s:>8}{m['rss_warm_up_mb']!s:>9}"
                     f"{m['rss_end_mb']!s:>8}{m['rss_peak_mb']!s:>8}{m['kb_per_turn']!s:>9}"
                     f"{ce!s:>9} -> {cl!s:<8}")
    lines += ['\nturn time (ms, medians over STATUS_OK turns)',
              f"{'':<14}{head_e:>16}{head_l:>16}{'late/early':>12}"]
    for key in ('wall', 'motion', 'perception', 'model', 'other', 'turns_per_s'):
        e, v = figures['turn_ms']['early'].get(key), figures['turn_ms']['late'].get(key)
        lines.append(f'{key:<14}{e!s:>16}{v!s:>16}{_ratio(v, e)!s:>12}')
    be, bl = figures['bytes_per_turn']['early'], figures['bytes_per_turn']['late']
    lines += ['\nbag bytes per turn', f"{'topic':<28}{head_e:>16}{head_l:>16}{'late/early':>12}"]
    for topic in sorted(be['by_topic'], key=lambda t: -bl['by_topic'].get(t, 0)):
        e, v = be['by_topic'][topic], bl['by_topic'].get(topic)
        lines.append(f'{topic:<28}{e!s:>16}{v!s:>16}{_ratio(v, e)!s:>12}')
    for key in ('frames_aside', 'frames'):
        lines.append(f"{'= ' + key:<28}{be[key]!s:>16}{bl[key]!s:>16}"
                     f'{_ratio(bl[key], be[key])!s:>12}')
    bag = figures['bag']
    lines.append(f"bag: {bag['files_mb']} MB on disk, {bag['messages_mb']} MB of messages "
                 f"({bag['frames_aside_mb']} MB frames aside, {bag['after_turns_kb']} kB after "
                 'the turns)')
    lines.append('\nissue 16 limits')
    lines += [f"{'PASS' if ok else 'FAIL'}  {text}" for text, ok in figures['limits']]
    return '\n'.join(lines)


def analyse(args, samples, bag, warm_up, early, late):
    """Return the figures of a finished run from its samples and its bag."""
    turns, messages, msgtypes = read_bag(bag)
    if not turns:
        raise ValueError(f'{bag}: no Turn recorded')
    stamps = [t[1] for t in turns]
    memory = memory_figures(samples, stamps, warm_up)
    turn_ms = {'early': turn_figures(turns, early), 'late': turn_figures(turns, late)}
    assigned = assign_turns(turns, messages)
    bytes_per_turn = {'early': byte_figures(assigned, msgtypes, early),
                      'late': byte_figures(assigned, msgtypes, late)}
    frames = {t for t, kind in msgtypes.items() if t == FRAME_TOPIC or kind == IMAGE_TYPE}
    run = yaml.safe_load((bag / 'experiment.yaml').read_text())
    loads = [s['load1'] for s in samples if s['t'] <= stamps[-1]] or [os.getloadavg()[0]]
    figures = dict(
        preset=args.preset, seed=args.seed, turns_requested=args.turns, turns=len(turns),
        ok_turns=sum(t[3] == 0 for t in turns), every_s=args.every_s, samples=len(samples),
        windows=dict(warm_up=warm_up, early=list(early), late=list(late)),
        load=dict(min=round(min(loads), 2), max=round(max(loads), 2),
                  median=round(statistics.median(loads), 2), cpus=os.cpu_count()),
        runner={k: run.get(k) for k in RUNNER_FIELDS},
        memory=memory,
        cpu_ms_per_turn={'early': cpu_figures(samples, early),
                         'late': cpu_figures(samples, late)},
        turn_ms=turn_ms, bytes_per_turn=bytes_per_turn,
        bag=dict(
            path=str(bag), msgtypes=msgtypes,
            files_mb=round(sum(p.stat().st_size for p in bag.iterdir()
                               if p.suffix in ('.mcap', '.db3')) / 2**20, 1),
            messages_mb=round(sum(sum(s) for _, s in messages.values()) / 2**20, 1),
            frames_aside_mb=round(sum(sum(s) for t, (_, s) in messages.items()
                                      if t not in frames) / 2**20, 1),
            after_turns_kb=round(sum(float(sizes[turn < 0].sum())
                                     for turn, sizes in assigned.values()) / 1024, 1)))
    figures['limits'] = limits(memory, turn_ms['early'], turn_ms['late'],
                               bytes_per_turn['early'], bytes_per_turn['late'])
    return figures


def main():
    """Run the soak, print its table, write --json; exit 1 when the run failed."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--turns', type=int, required=True)
    parser.add_argument('--preset', default='experiment2')
    parser.add_argument('--seed', type=int, default=5)
    parser.add_argument('--every-s', type=float, default=2.0,
                        help='seconds between RSS samples (default 2)')
    parser.add_argument('--warm-up', type=int, default=None,
                        help='turns left out of the RSS fit (default 500; 10 %% of N < 5000)')
    parser.add_argument('--keep', help='folder to keep the bag in (default: a temporary one, '
                        'removed at the end)')
    parser.add_argument('--json', help='write every sample and figure to this file')
    args = parser.parse_args()
    if args.turns < 20 or args.every_s <= 0:
        parser.error('--turns must be >= 20 and --every-s > 0')
    warm_up, early, late = windows(args.turns, args.warm_up)
    out = pathlib.Path(args.keep or tempfile.mkdtemp(prefix='bench-soak-'))
    argv = ['ros2', 'run', 'curiosity_bringup', 'experiment', '--preset', args.preset,
            '--turns', str(args.turns), '--seed', str(args.seed), '--out', str(out)]
    print(f"soak: {' '.join(argv)}; RSS every {args.every_s} s; warm-up {warm_up} turns, "
          f'early [{early[0]}, {early[1]}), late [{late[0]}, {late[1]}); load '
          + ' '.join(f'{v:.2f}' for v in os.getloadavg()), flush=True)
    try:
        code, tail, samples = run_and_sample(argv, args.every_s, args.turns)
        bags = [p for p in out.iterdir() if (p / 'experiment.yaml').is_file()]
        figures = None
        if code == 0 and bags:
            figures = analyse(args, samples, bags[0], warm_up, early, late)
        if args.json:
            document = dict(argv=argv, exit_code=code, figures=figures, samples=samples)
            if figures is None:
                document['runner_tail'] = tail
            pathlib.Path(args.json).write_text(json.dumps(document, indent=1))
        if figures is None:
            print('\n'.join(tail[-40:]), file=sys.stderr)
            print(f'soak: the run failed (exit {code}); bag folder {out}', file=sys.stderr)
            return 1
        print(_table(figures))
        if args.json:
            print(f'samples and figures: {args.json}')
        return 0
    finally:
        if not args.keep:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
