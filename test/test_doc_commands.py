# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Every shell command of README.md and docs/ works as written, or says why no test runs it.

CHECKS names, for each command (doc_blocks.commands), the test that runs it, or why none can
(a real ROS install, another machine, hours of CPU). A new command in the docs fails
test_every_documented_command_is_accounted_for until it is added here. The README's graph by
hand runs here itself, block by block, exactly as the README says.
"""

import os
import pathlib
import re
import shlex
import signal
import subprocess
import time

from conftest import ROOT
from doc_blocks import BLOCK, commands, doc_commands
import pytest

BY_HAND = 'test/test_doc_commands.py::test_the_readme_graph_by_hand_as_written'
HAND = ('test/test_hand_graph.py::test_the_graph_by_hand_ends_by_itself_and_its_bag_evaluates_'
        'as_the_live_wac')
LAUNCH = 'test/test_launch.py::test_an_experiment_runs_to_its_end_and_records_its_bag'
OVERLAY = 'test/test_overlay.py::test_curiosity_runs_its_turns_on_the_documented_perception_node'
RUNNER = 'test/test_experiment_runner.py::test_short_run_end_to_end (a short run)'
ARENA_RUN = ('test/test_experiment_runner.py::test_the_arena_a_run_asked_for_reaches_its_bag_'
             'and_report (a shipped name, a short run)')
WORKSPACE = 'test/test_workspace.py'
FAULTS = ('test/test_faults.py::test_the_quick_fault_suite_tries_every_kind_handles_each_'
          'cleanly_and_loses_nothing')
TWO_HOSTS = ('test/test_two_hosts.py::test_a_run_across_two_hosts_records_the_one_host_runs_'
             'turns (these settings, on two network namespaces)')
TWO_HOSTS_BENCH = 'not run in make test: bench/two_hosts.py runs it on two namespaces'
TWO_HOSTS_BENCH_RUN = ('not run: a benchmark (minutes, root, nft); its figures are in '
                       'docs/two_hosts.md, and its clean static-peers case is ' + TWO_HOSTS)
NEEDS_ROS = 'not run: needs a ROS 2 Jazzy install (/opt/ros/jazzy), which this machine has not'
LONG = 'not run: hours of CPU on these 2 cores; the same command with fewer runs or turns is '

CHECKS = {
    # README
    'make demo': 'not run: the whole demo (setup, 300 turns, report); CI runs make test, and '
                 'the runner it calls is ' + RUNNER,
    'make test': 'CI runs it (.ci/run)',
    'source ros2_ws/setup.bash': BY_HAND,
    'ros2 run curiosity_bringup experiment --preset baseline --turns 300 --seed 3': RUNNER,
    'ros2 run curiosity_bringup experiment --all --turns 300 --seed 0':
        'not run: four runs of 300 turns; one run is ' + RUNNER,
    'ros2 run curiosity_report report bags/<run-id>': BY_HAND,
    'ros2 run curiosity_bringup sweep --presets experiment2,experiment2_grounding --seeds 0-4 '
    '--arenas all --turns 300 --out sweeps/grounding --jobs 2':
        LONG + 'src/curiosity_bringup/test/test_sweep_smoke.py',
    'ros2 run cozmo_bridge bridge': BY_HAND,
    'ros2 run perception perception': BY_HAND,
    'ros2 run curiosity_bag recorder': BY_HAND,
    'ros2 run grounding wac': BY_HAND,
    'ros2 run curiosity curiosity --ros-args --params-file $(ros2 pkg prefix curiosity)/share/'
    'curiosity/config/experiment2.yaml -p seed:=7 -p wait_for_turn_subscribers:=2': BY_HAND,
    'ros2 run curiosity curiosity --ros-args --params-file $(ros2 pkg prefix curiosity)/share/'
    'curiosity/config/experiment2.yaml -p seed:=7': BY_HAND + ' (with wait_for_turn_subscribers)',
    'ros2 node list': BY_HAND,
    'ros2 topic echo /curiosity/run_info --once': BY_HAND,
    'ros2 topic echo /curiosity/turn --no-arr': BY_HAND,
    'ros2 run grounding categories': BY_HAND,
    'ros2 service call /grounding/label_category curiosity_msgs/srv/LabelCategory '
    '"{category_id: 24, word: cat}"': BY_HAND,
    'ros2 run grounding evaluate': BY_HAND,
    'ros2 bag info bags/<run-id>': BY_HAND,
    'ros2 run grounding evaluate bags/<run-id>': BY_HAND,
    'ros2 run curiosity replay --ros-args -p preset:=<preset> -p seed:=<seed>': BY_HAND,
    'ros2 bag play bags/<run-id> --rate 20': BY_HAND,
    'ros2 launch curiosity_bringup experiment.launch.xml preset:=experiment2 seed:=3 turns:=30 '
    'layout:=close_pair':
        LAUNCH + ' (a layout file there, a shipped name here: test_launch.py::test_the_launch_'
        'file_gives_each_node_what_the_runner_gives_it resolves both)',
    'sudo apt install ros-jazzy-ros-base ros-dev-tools python3-venv python3-dev '
    'ros-jazzy-ament-flake8 ros-jazzy-ament-pep257 ros-jazzy-ros2launch': NEEDS_ROS,
    'source /opt/ros/jazzy/setup.bash':
        NEEDS_ROS + "; the bootstrap's system mode is tested against a fake install tree in "
        + WORKSPACE,
    # docs/arenas.md
    'ros2 run curiosity_bringup experiment --layout path/to/my_arena.yaml': ARENA_RUN,
    'ros2 run cozmo_bridge bridge --ros-args -p layout_file:=path/to/my_arena.yaml':
        'src/cozmo_bridge/test/test_layout.py',
    'ros2 run cozmo_bridge render_arena path/to/my_arena.yaml -o my_arena.png':
        'src/cozmo_bridge/test/test_arenas.py::test_render_arena_writes_a_png',
    'cd src/cozmo_bridge': 'src/cozmo_bridge/test/test_arenas.py::test_render_arena_writes_a_png'
                           ' (the loop that drew docs/img/arenas/)',
    'for f in config/*.yaml; do ros2 run cozmo_bridge render_arena "$f" -o '
    '../../docs/img/arenas/$(basename "$f" .yaml).png; done':
        'src/cozmo_bridge/test/test_arenas.py::test_render_arena_writes_a_png (one layout; '
        'the loop drew docs/img/arenas/)',
    # docs/benchmarks.md
    'python3.11 -m venv /tmp/explauto-venv': 'not run: installs Explauto from the registry into '
                                             '/tmp, for bench/explauto_check.py only',
    "/tmp/explauto-venv/bin/pip install 'setuptools<58' wheel numpy scipy numba matplotlib":
        'not run: as above (network to the registry)',
    '/tmp/explauto-venv/bin/pip install --no-build-isolation explauto==1.4.0':
        'not run: as above (network to the registry)',
    'python bench/soak.py --turns N [--preset experiment2] [--seed 5] [--every-s 2] '
    '[--warm-up T] [--keep DIR] [--json FILE]': 'not run: a usage line (N turns); the figures '
                                                'in docs/benchmarks.md came from it',
    # docs/grounding.md
    'ros2 run curiosity_bringup experiment --preset experiment2_grounding --layout close_pair':
        ARENA_RUN + '; test/test_experiment_plan.py::test_our_preset_is_experiment2_plus_its_'
        'options_and_the_papers_are_not',
    'ros2 run curiosity_bringup experiment --preset experiment2 --seed 100 --layout many_objects '
    '--set perception.positional_features=true --set perception.nothing_seen=embed_frame':
        ARENA_RUN + '; test/test_experiment_plan.py::test_set_overrides_reach_their_node_last',
    'python bench/wac_options.py DEV_RUNS_FOLDER --sets paper,scale+all,scale+all+norm,'
    'scale+all+cal,scale+rings+cal': 'not run: needs the development runs (seeds 100-102, '
                                     'minutes each); src/grounding/test/test_wac_options.py '
                                     'tests the options',
    'python bench/perception_options.py DEV_RUNS_FOLDER --variants ours,ours+layout,ours+gray,'
    'ours+context': 'not run: needs the development runs (seeds 100-102, minutes each); '
                    'src/perception/test/test_view_layout.py tests the option it screens',
    'python bench/perception_options.py DEV_LAYOUT_FOLDER/runs --variants ours+layout,'
    'ours+layout32,ours+layout@tree0.25,ours+layout@tree0,ours+layout@pos20,ours+layout@empty-1':
        'not run: needs the recorded development runs (seeds 100-102, 10 minutes); '
        'src/perception/test/test_view_layout.py tests the option it screens',
    'for run in {paper_arena,many_objects,other_bearings,photo_objects,close_pair,near_wall,'
    'empty_arena}-{100,101,102}; do ros2 run curiosity_bringup experiment --preset '
    'experiment2_grounding --layout ${run%-*} --seed ${run##*-} --out DEV_POS20_FOLDER/'
    '${run%-*} --set perception.positional_weight=20.0; done':
        'not run: 21 runs of 300 turns (7 minutes two at a time); ' + ARENA_RUN + ' runs one '
        'arena, src/perception/test/test_positional.py tests the weight',
    'ros2 run curiosity_bringup sweep --presets experiment2_grounding --seeds 100-102 '
    '--arenas all --turns 300 --out DEV_LAYOUT_FOLDER --jobs 2':
        LONG + 'src/curiosity_bringup/test/test_sweep_smoke.py',
    'python bench/pooled_calibration.py sweeps/grounding':
        'not run: needs the sweep above (31 min); test/test_pooled_calibration.py tests the '
        'pooling',
    # docs/interfaces.md
    'ros2 run curiosity_bag upgrade bags/<run-id> [bags/<run-id> ...]':
        'src/curiosity_bag/test/test_bag_format.py',
    'ros2 topic echo /curiosity/run_info --once --field run_id':
        'test/test_ros2cli.py (echo --field); ' + BY_HAND + ' (the run_info topic)',
    # docs/nodes.md
    'ros2 action send_goal -f /cozmo/execute_motion curiosity_msgs/action/ExecuteMotion '
    '"{command: {rotation_deg: 55.0, distance_mm: 20.0}, return_to_centre: true}"':
        'test/test_ros2cli_action.py',
    'ros2 run curiosity curiosity --ros-args --params-file $(ros2 pkg prefix curiosity)/share/'
    'curiosity/config/<preset>.yaml -p seed:=<seed> -p resume_from:=bags/<run-id> '
    '-p turns:=<extra>': 'test/test_recording_run.py (the resume tests)',
    'ros2 service call /grounding/label_category curiosity_msgs/srv/LabelCategory '
    '"{category_id: 21, word: cat}"': HAND,
    'ros2 run grounding evaluate bags/<run-id> --set seed=3 --set scale_features=true':
        'src/grounding/test/test_bag_input.py (--set)',
    # docs/sweep.md
    'ros2 run curiosity_bringup sweep --presets experiment2,experiment2_grounding --seeds 0-4 '
    '--arenas all --turns 300 --out sweeps/main --jobs 2':
        LONG + 'src/curiosity_bringup/test/test_sweep_smoke.py',
    'source ros2_ws/setup.bash && dask scheduler --port 8786':
        'not run: a cluster of several machines; src/curiosity_bringup/test/test_sweep_dask.py '
        'runs a local one',
    'source ros2_ws/setup.bash && dask worker tcp://SCHEDULER:8786 --nworkers 4 --nthreads 1':
        'not run: as above',
    'ros2 run curiosity_bringup sweep --presets experiment2 --seeds 0-4 --arenas all --out '
    'sweeps/main --scheduler tcp://SCHEDULER:8786':
        'src/curiosity_bringup/test/test_sweep_dask.py (a local scheduler)',
    'python bench/sweep_equivalence.py --turns 30 --seeds 0-1 --arenas paper_arena,close_pair':
        'not run: a benchmark (minutes); its figures are in docs/sweep.md',
    # docs/two_hosts.md
    'export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_STATIC_PEERS=192.168.1.30': TWO_HOSTS,
    'export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_STATIC_PEERS=192.168.1.20': TWO_HOSTS,
    'export ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET': TWO_HOSTS_BENCH + ' (--setups subnet)',
    'unset ROS_STATIC_PEERS': WORKSPACE,
    'export ROS_DISCOVERY_SERVER=192.168.1.30:11811':
        TWO_HOSTS_BENCH + ' (--setups discovery_server)',
    'bash ros2_ws/discovery_server.sh 192.168.1.30':
        'test/test_two_hosts.py::test_the_discovery_server_script_starts_a_server',
    'bash ros2_ws/discovery_server.sh --tcp 192.168.1.30':
        'test/test_two_hosts.py::test_the_discovery_server_script_starts_a_server',
    'export ROS_DISCOVERY_SERVER="TCPv4:[192.168.1.30]:42100"':
        TWO_HOSTS_BENCH + ' (--setups discovery_server_tcp); the profile it gives is '
        'test/test_workspace.py::test_setup_bash_picks_the_profile_for_the_discovery_settings',
    'sudo sysctl -w net.ipv4.tcp_rto_min_us=10000':
        'not run: changes the host; bench/two_hosts.py --tcp-rto-min-ms sets it in its own '
        'namespaces',
    'ros2 run curiosity curiosity':
        'test/test_workspace.py::test_curiosity_without_its_peers_says_which_domain_it_waits_on',
    'ros2 topic echo /cozmo/pose --once':
        'not run: needs the other host; `ros2 topic echo ... --once` is run by ' + BY_HAND,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet --conditions '
    'clean,loss1,loss5 --repeats 3': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet --conditions '
    'outage5,outage30,restart': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet --conditions '
    'clean,loss1,loss5 --repeats 3 --tcp-rto-min-ms 10': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers --conditions '
    'outage30,outage30_restart --drop-at egress': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet --conditions '
    'outage30 --repeats 3': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups discovery_server_tcp --conditions '
    'clean,loss1,loss5 --repeats 3': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups discovery_server_tcp --conditions '
    'clean,loss5 --repeats 3 --tcp-rto-min-ms 10': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet,discovery_server_tcp '
    '--conditions clean --repeats 8': TWO_HOSTS_BENCH_RUN,
    'CURIOSITY_TCP_RTO_MIN_MS=0 python bench/two_hosts.py --turns 100 --setups '
    'static_peers,subnet --conditions clean,loss5 --repeats 3': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups subnet,discovery_server_tcp --conditions '
    'loss5 --repeats 4': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups subnet,discovery_server_tcp --conditions '
    'loss5 --repeats 6': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet --conditions '
    'outage5,restart': TWO_HOSTS_BENCH_RUN,
    'python bench/two_hosts.py --turns 100 --setups static_peers,subnet --conditions '
    'restart --repeats 3': TWO_HOSTS_BENCH_RUN,
    'export CURIOSITY_TCP_RTO_MIN_MS=0': TWO_HOSTS_BENCH_RUN + '; the variable itself is '
        'src/curiosity_common/test/test_tcp_rto.py',
    # docs/workspace.md
    'python test/turn_digest.py bags/<its run> > test/reference/experiment2_s0_300.json':
        'test/test_reference_run.py (the digest it compares with)',
    'cd ros2_ws': WORKSPACE,
    'colcon build --packages-select perception': WORKSPACE,
    'colcon test --packages-select perception': WORKSPACE,
    'colcon test-result --verbose': WORKSPACE + ' (ros2_ws/test.sh runs it too)',
    # docs/launch.md
    'ros2 launch curiosity_bringup experiment.launch.xml preset:=experiment2 seed:=3 turns:=300':
        LAUNCH + ' (30 turns)',
    'ros2 launch curiosity_bringup experiment.launch.xml --show-args':
        'test/test_launch.py::test_the_launch_file_shows_its_arguments',
    'ros2 launch src/curiosity_bringup/launch/experiment.launch.xml preset:=baseline '
    'layout:=close_pair turns:=30': 'test/test_launch.py (a launch file by its path)',
    # docs/faults.md
    'python bench/faults.py': 'not run: every case of every kind (minutes); its quick subset is '
                              + FAULTS,
    'python bench/faults.py --quick': FAULTS,
    'python bench/faults.py --kinds kill-bridge,kill-curiosity --keep /tmp/faults':
        FAULTS + ' (those kinds among the others)',
    'python bench/faults.py --list':
        'test/test_faults.py::test_the_suite_lists_its_kinds_and_refuses_an_unknown_one',
    # docs/extending.md
    'cd ~/my_ws': OVERLAY,
    'colcon build': OVERLAY,
    'source install/setup.bash': OVERLAY,
    'ros2 run my_perception perception': OVERLAY,
    'ros2 launch curiosity_bringup experiment.launch.xml start_perception:=false turns:=30':
        'test/test_launch.py::test_a_users_node_takes_the_place_of_ours',
    # docs/live_view.md
    'ROS_DOMAIN_ID=42 ros2 run curiosity_viz annotator': 'test/test_live_view.py',
    'ROS_DOMAIN_ID=42 ros2 run curiosity_viz foxglove --ros-args -p port:=8765':
        'test/test_live_view.py',
    'ros2 run curiosity_viz foxglove_probe': "src/curiosity_viz/test (the probe's client)",
    'ros2 launch foxglove_bridge foxglove_bridge_launch.xml port:=8765': NEEDS_ROS,
    'ros2 run rqt_image_view rqt_image_view /curiosity/annotated_image': NEEDS_ROS,
    'sudo apt install ros-jazzy-foxglove-bridge': NEEDS_ROS,
}
# Commands whose text is long or many: a prefix stands for them (each is named in the note).
PREFIXES = {
    'mkdir -p ~/my_ws/src/my_perception': OVERLAY,
    'touch ~/my_ws/src/my_perception': OVERLAY,
    'ros2 run curiosity_bringup experiment --preset experiment2 --turns 300 --domain-id 42':
        'test/test_live_view.py (the same graph, 10 turns)',
    'ros2 run curiosity_viz foxglove --ros-args -p port:=8765 -p "topics:=':
        'src/curiosity_viz/test (the topics parameter)',
    '.venv/bin/pip install --dry-run': 'not run: resolves the Jazzy lock against the registry '
                                       '(network); ' + WORKSPACE + ' checks the lock it wrote',
    '.venv/bin/python ros2_ws/venv_tools.py': WORKSPACE,
    'for g in models rest; do': WORKSPACE,
    "grep -hv '^#' ros2_ws/constraints.txt": 'not run: a step of the lock resolution above',
    "printf 'numpy==1.26.4": 'not run: a step of the lock resolution above',
}


def _check_of(command):
    if command in CHECKS:
        return CHECKS[command]
    for prefix, check in PREFIXES.items():
        if command.startswith(prefix):
            return check
    return None


def test_every_documented_command_is_accounted_for():
    missing = sorted(f'{page}: {command}' for page, command in doc_commands()
                     if _check_of(command) is None)
    assert not missing, 'add these to CHECKS:\n' + '\n'.join(missing)
    documented = {command for _, command in doc_commands()}
    stale = sorted(set(CHECKS) - documented)
    assert not stale, 'no page shows these any more:\n' + '\n'.join(stale)


def test_each_test_named_exists():
    for check in set(CHECKS.values()) | set(PREFIXES.values()):
        for path, name in re.findall(r'((?:test|src/\w+/test)/[\w/]*?(?:\.py)?)(?:::(\w+))?'
                                     r'(?=[\s;,)]|$)', check):
            target = ROOT / path
            assert target.exists(), f'{check}: no {path}'
            if name:
                assert re.search(rf'^def {name}\(', target.read_text(), re.M), \
                    f'{check}: no test {name} in {path}'


# -- the README's graph by hand, as written ---------------------------------------------------

def _section_blocks(heading):
    text = (ROOT / 'README.md').read_text()
    start = text.index(heading)
    end = text.index('\n## ', start + len(heading))
    return [commands(f'```bash\n{block}```\n') for block in BLOCK.findall(text[start:end])]


class Shell:
    """Runs README lines in bash after our setup.bash, in a folder of the test's own."""

    def __init__(self, env, folder):
        self.env, self.folder, self.procs = env, folder, {}
        self.prefix = f'source {shlex.quote(str(ROOT / "ros2_ws" / "setup.bash"))} && '

    def argv(self, line):
        return ['bash', '-c', self.prefix + line.replace('source ros2_ws/setup.bash && ', '')]

    def start(self, name, line):
        log = self.folder / f'{name}.log'
        self.procs[name] = (subprocess.Popen(self.argv(line), env=self.env, cwd=self.folder,
                                             stdout=log.open('w'), stderr=subprocess.STDOUT,
                                             start_new_session=True), log)
        return log

    def run(self, line, timeout=180):
        try:
            return subprocess.run(self.argv(line), env=self.env, cwd=self.folder,
                                  capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired as exc:    # say what it printed before it hung
            out = [(b or b'').decode(errors='replace') if isinstance(b, bytes) else (b or '')
                   for b in (exc.stdout, exc.stderr)]
            pytest.fail(f'{line!r} did not end within {timeout} s; stdout:\n{out[0][-3000:]}'
                        f'\nstderr:\n{out[1][-3000:]}')

    def interrupt(self, name, timeout=30):
        """Ctrl-C one started line; return its exit status."""
        proc, _ = self.procs[name]
        os.killpg(proc.pid, signal.SIGINT)
        return proc.wait(timeout=timeout)

    def stop(self):
        for proc, _ in self.procs.values():
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGINT)
        for proc, _ in self.procs.values():
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()


def _wait(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.2)
    pytest.fail(f'waited {timeout} s for {what}')


def test_the_readme_graph_by_hand_as_written(ros_env, tmp_path):
    nodes, live, after, replay = _section_blocks('## The node graph by hand')[:4]
    assert nodes[0] == 'ros2 run cozmo_bridge bridge' and nodes[-1].startswith(
        'ros2 run curiosity curiosity'), nodes
    shell = Shell(ros_env, tmp_path)
    try:
        logs = {}
        for line in nodes[:-1]:                # the servers and the recorder; curiosity last
            name = line.split()[3]
            logs[name] = shell.start(name, line)
        ups = {'bridge': 'bridge up', 'perception': 'perception up', 'recorder': 'recorder up',
               'wac': 'wac up'}
        for name, pattern in ups.items():
            _wait(lambda: re.search(pattern, logs[name].read_text()), 120, f'{name}: {pattern}')
        logs['curiosity'] = shell.start('curiosity', nodes[-1])
        _wait(lambda: 'turn 1/300' in logs['curiosity'].read_text(), 120, 'the first turn')

        # While it runs: the graph, the run's identity, its turns. The run takes ~10 s here,
        # about what three CLI start-ups one after another take on a loaded machine: the three
        # lines start at once, in the background, and the test waits for what they print.
        curiosity = shell.procs['curiosity'][0]
        logs.update(node_list=shell.start('node_list', live[0]),
                    run_info=shell.start('run_info', live[1]), turns=shell.start('turns', live[2]))

        def printed(name, *words):
            if all(w in logs[name].read_text() for w in words):
                return True
            assert curiosity.poll() is None, f'the run ended before {name} printed {words} ' \
                f'(a machine too loaded?): {logs[name].read_text()[-2000:]}'
            return False

        # A graph query waits briefly for discovery: on a busy machine, ask again.
        wanted = {'/bridge', '/perception', '/recorder', '/wac', '/curiosity'}
        deadline = time.monotonic() + 60
        while True:
            assert shell.procs['node_list'][0].wait(timeout=60) == 0, logs['node_list'].read_text()
            listed = set(logs['node_list'].read_text().split())
            if wanted <= listed:
                break
            assert curiosity.poll() is None and time.monotonic() < deadline, \
                f'{live[0]!r} never listed {sorted(wanted - listed)} while the run ran'
            logs['node_list'] = shell.start('node_list', live[0])
        _wait(lambda: printed('run_info', 'run_id: ', '---'), 120, f'{live[1]!r}')
        assert shell.procs['run_info'][0].wait(timeout=30) == 0, logs['run_info'].read_text()
        run_info = logs['run_info'].read_text()
        assert 'preset: experiment2' in run_info, run_info
        assert re.search(r'^seed: 7$', run_info, re.M), run_info
        run_id = re.search(r'^run_id: (\S+)$', run_info, re.M).group(1)
        _wait(lambda: printed('turns', 'index:', 'goal:'), 120, f'a turn from {live[2]!r}')
        assert shell.interrupt('turns') == 0, logs['turns'].read_text()[-2000:]

        # It ends by itself: curiosity, then the recorder, exit 0.
        recorder = shell.procs['recorder'][0]
        assert curiosity.wait(timeout=600) == 0, logs['curiosity'].read_text()[-3000:]
        assert recorder.wait(timeout=60) == 0, logs['recorder'].read_text()[-3000:]
        assert '300 turns done' in logs['curiosity'].read_text()

        # After it, each line as written (<run-id> is the run's).
        done = []
        for line in after:
            result = shell.run(line.replace('<run-id>', run_id))
            assert result.returncode == 0, f'{line}\n{result.stdout}\n{result.stderr}'
            done.append((line, result.stdout))
        out = {line.split(' bags/')[0]: stdout for line, stdout in done}
        row = [x for x in out['ros2 run grounding categories'].splitlines()
               if re.match(r'\|?\s*24\s*\|', x)]
        assert row and 'toy_cat' in row[0], out['ros2 run grounding categories']
        assert re.search(r'/curiosity/turn \| Type: curiosity_msgs/msg/Turn \| Count: 300 ',
                         out['ros2 bag info']), out['ros2 bag info']
        live_md = next(o for line, o in done if line == 'ros2 run grounding evaluate')
        bag_md = next(o for line, o in done if line.startswith('ros2 run grounding evaluate '))
        assert live_md.count('\n') > 10 and '\\n' not in live_md, live_md
        assert live_md == bag_md
        assert (tmp_path / 'bags' / run_id / 'report' / 'index.md').is_file()

        # Replay: the replay node, then the bag played into it.
        replay_log = shell.start('replay', replay[0].replace('<preset>', 'experiment2')
                                 .replace('<seed>', '7'))
        _wait(lambda: 'replay up' in replay_log.read_text() or 'waiting' in
              replay_log.read_text(), 60, 'the replay node')
        played = shell.run(replay[1].replace('<run-id>', run_id), timeout=300)
        assert played.returncode == 0, played.stderr
        _wait(lambda: re.search(r'regions at turn 299 match', replay_log.read_text()), 120,
              'the replay of turn 299')
        assert 'differ' not in replay_log.read_text(), replay_log.read_text()[-3000:]
    finally:
        shell.stop()


@pytest.mark.parametrize('page', ['README.md', 'docs/nodes.md'])
def test_the_pages_show_only_options_upstream_has_or_say_they_are_ours(page):
    text = pathlib.Path(ROOT / page).read_text()
    for line in text.splitlines():
        if '--as-fast-as-possible' in line:
            assert 'ours' in line, f'{page}: {line}'
