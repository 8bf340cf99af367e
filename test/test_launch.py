# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 launch` (ours, tools/ros2cli) and src/curiosity_bringup/launch/experiment.launch.xml.

The parser and substitutions of curiosity_ros2cli.launch_xml are tested as a library (exact
values, errors naming the file, line and tag); the launcher across processes against a fake
package made in tmp_path (a script that prints its command line and its parameters, and exits
or ignores signals when told): on_exit shutdown, SIGINT to every child, SIGTERM and SIGKILL
after the timeouts, exit codes, '[name-N] ' prefixes. The experiment's launch file is held to
experiment_plan.commands() for every preset, and one real run of 30 turns records its bag.
"""

import ast
import os
import pathlib
import re
import signal
import subprocess
import sys
import textwrap

from conftest import ROOT
from curiosity_ros2cli import launch_xml
from curiosity_ros2cli.launch_xml import LaunchError
from curiosity_ros2cli.verbs.launch import format_arguments, Packages
from procs import wait_for_log
import pytest
import yaml

LAUNCH_FILE = ROOT / 'src' / 'curiosity_bringup' / 'launch' / 'experiment.launch.xml'
CHECKPOINTS = ('clip_model', 'yolo_cfg', 'yolo_weights', 'sam_checkpoint', 'dinov2_model')

# The fake node: prints its ROS arguments and parameter files, writes <node name>.up once its
# signal handlers are set, then runs until a signal or exits as its own arguments say:
# exit=CODE, wait=A,B (first wait for A.up and B.up), sigint=ignore, sigterm=ignore,
# partial=TEXT (TEXT without a newline, and ' end' when SIGINT comes).
TALKER = """\
import os
import signal
import sys
import time

args = sys.argv[1:]
mine = args[:args.index('--ros-args')] if '--ros-args' in args else args
ros = args[len(mine):]
opts = dict(a.split('=', 1) for a in mine)
name = [a.split(':=')[1] for a in ros if a.startswith('__node:=')][0]
print('ros ' + ' '.join(ros), flush=True)
for i, a in enumerate(ros):
    if a == '--params-file':
        print('params ' + repr(open(ros[i + 1]).read()), flush=True)


def on_int(signum, frame):
    sys.stdout.write(' end' if 'partial' in opts else 'got SIGINT\\n')
    sys.stdout.flush()
    sys.exit(0)


signal.signal(signal.SIGINT, signal.SIG_IGN if opts.get('sigint') == 'ignore' else on_int)
if opts.get('sigterm') == 'ignore':
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
print('to stderr', file=sys.stderr, flush=True)
open(name + '.up', 'w').close()
if 'partial' in opts:
    sys.stdout.write(opts['partial'])
    sys.stdout.flush()
else:
    print('up', flush=True)
deadline = time.monotonic() + 20
for other in filter(None, opts.get('wait', '').split(',')):
    while not os.path.exists(other + '.up') and time.monotonic() < deadline:
        time.sleep(0.02)
if 'exit' in opts:
    sys.exit(int(opts['exit']))
while True:
    time.sleep(0.05)
"""


def ros2_command():
    """Return the venv's console script (python -m while a reinstall has it missing)."""
    script = pathlib.Path(sys.prefix) / 'bin' / 'ros2'
    return [str(script)] if script.exists() else [sys.executable, '-m', 'curiosity_ros2cli']


def write(path, text):
    """Write a file (its folders too) and return its path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))
    return path


def launch_file(tmp_path, body, name='test.launch.xml'):
    """Write a launch file of the given body (inside <launch>) and return it, loaded."""
    return write(tmp_path / name, f'<launch>\n{textwrap.dedent(body)}</launch>\n')


class FakePackages:
    """Packages for evaluate(): shares and executables under /fake."""

    def share(self, package):
        if package == 'missing':
            raise LaunchError(f"package '{package}' not found")
        return f'/fake/share/{package}'

    def prefix(self, package):
        return f'/fake/{package}'

    def executable(self, package, name):
        return f'/fake/lib/{package}/{name}'


def evaluate(path, **arguments):
    return launch_xml.evaluate(launch_xml.load(path), arguments, FakePackages(),
                               {'HOME': '/home/me'})


# -- substitutions ---------------------------------------------------------------------------

def test_substitutions_parse_as_upstreams_grammar():
    sub = launch_xml.Sub
    assert launch_xml.parse_substitutions('plain text') == ('plain text',)
    assert launch_xml.parse_substitutions('a $(var x) b') == ('a ', sub('var', (('x',),)), ' b')
    assert launch_xml.parse_substitutions('$(env HOME /tmp)') == (
        sub('env', (('HOME',), ('/tmp',))),)
    assert launch_xml.parse_substitutions(r'costs \$(var x)') == ('costs $(var x)',)
    # A quoted argument keeps its spaces and may hold substitutions.
    assert launch_xml.parse_substitutions("$(eval \"'$(var p)' == 'x y'\")") == (
        sub('eval', (("'", sub('var', (('p',),)), "' == 'x y'"),)),)
    assert launch_xml.parse_substitutions('$(find-pkg-share $(var pkg))/launch') == (
        sub('find-pkg-share', ((sub('var', (('pkg',),)),),)), '/launch')
    assert launch_xml.parse_substitutions("$(var x '')") == (sub('var', (('x',), ())),)


@pytest.mark.parametrize('text, message', [
    ('$(nope x)', "unknown substitution '$(nope ...)'; supported: var, env,"),
    ('$(var x', "'$(var' at character 1 is not closed by ')'"),
    ('$(var)', '$(var) takes 1 to 2 argument(s), got 0'),
    ('$(dirname x)', '$(dirname) takes 0 argument(s), got 1'),
    ("$(eval 'a)", 'the quote at character 8 is not closed'),
])
def test_bad_substitutions_say_what_is_wrong(text, message):
    with pytest.raises(LaunchError) as error:
        launch_xml.parse_substitutions(text)
    assert message in str(error.value)


def test_substitutions_perform_against_the_context(tmp_path):
    context = launch_xml.Context({'p': 'experiment3'}, {'HOME': '/home/me'}, FakePackages(),
                                 str(tmp_path / 'x.launch.xml'))

    def perform(text):
        return context.perform(launch_xml.parse_substitutions(text))
    assert perform('$(var p)-$(env HOME)') == 'experiment3-/home/me'
    assert perform('$(env NOPE fallback) $(var q $(var p))') == 'fallback experiment3'
    assert perform('$(find-pkg-share cozmo)/config') == '/fake/share/cozmo/config'
    assert perform('$(dirname)') == str(tmp_path)
    assert perform("$(eval \"'sam' if '$(var p)' == 'experiment3' else 'threshold'\")") == 'sam'
    assert perform("$(eval '2 * 3 + 1')") == '7'
    assert perform("$(eval \"'$(var p)' in ('a', 'experiment3') and not ''\")") == 'True'
    for text, message in (('$(var q)', "launch configuration 'q' does not exist"),
                          ('$(env NOPE)', "environment variable 'NOPE' does not exist"),
                          ('$(find-pkg-share missing)', "package 'missing' not found")):
        with pytest.raises(LaunchError, match=re.escape(message)):
            perform(text)


@pytest.mark.parametrize('expression, value', [
    ("'a' if 1 < 2 <= 2 else 'b'", 'a'), ("'' or 'x'", 'x'), ("'y' and ''", ''),
    ('7 // 2 + 7 % 2 - -1', 5), ('1 / 4', 0.25), ("'ab' + 'c' * 2", 'abcc'),
    ("'x' not in ['a', 'b']", True), ('None', None), ('(1, True)', (1, True)),
])
def test_eval_computes_python_expressions(expression, value):
    assert launch_xml.evaluate_expression(expression) == value


@pytest.mark.parametrize('expression, message', [
    ("__import__('os')", "'__import__('os')' is not supported"),
    ("'a'.upper()", "'a'.upper()' is not supported"),
    ('pi', "'pi' is not supported"),
    ('1 +', 'invalid syntax'),
    ('1 / 0', 'division by zero'),
    ("'a' * 10 ** 9", "'10 ** 9' is not supported"),
    ("'a' * 1000000", 'a result longer than 100000'),
])
def test_eval_refuses_what_it_does_not_support(expression, message):
    with pytest.raises(LaunchError) as error:
        launch_xml.evaluate_expression(expression)
    assert message in str(error.value)


# -- files ------------------------------------------------------------------------------------

@pytest.mark.parametrize('body, message', [
    ('<node pkg="p" exec="e" respawn="true"/>',
     "test.launch.xml:2: <node>: unknown attribute 'respawn'; supported: pkg, exec, name"),
    ('<timer period="1"/>',
     'test.launch.xml:2: <timer>: unknown tag in <launch>; supported there: arg, let, node, '
     'group, include'),
    ('<node exec="e">\n  <param name="a" value="1"><param name="b" value="2"/></param>\n'
     '</node>', 'test.launch.xml:3: <param>: unknown tag in <param>; supported there: none'),
    ('<let name="x"/>', "test.launch.xml:2: <let>: the attribute 'value' is missing"),
    ('<node pkg="p"/>', "test.launch.xml:2: <node>: the attribute 'exec' is missing"),
    ('<node exec="e" on_exit="restart"/>', "on_exit is 'restart'; supported: 'shutdown'"),
    ('<node exec="e" sigterm_timeout="soon"/>', "sigterm_timeout is 'soon'; expected seconds"),
    ('<node exec="e"><param name="a"/></node>', "<param>: the attribute 'value' is missing"),
    ('<node exec="e"><param name="a" from="f.yaml"/></node>', "give either 'name'"),
    ('<arg name="x" default="c"><choice value="a"/></arg>',
     "<arg>: the default 'c' is not one of its choices ['a']"),
    ('<group if="1" unless="0"/>', "'if' and 'unless' cannot be used together"),
    ('<node exec="$(var x"/>', "<node>: attribute 'exec': '$(var' at character 1 is not"),
    ('<node exec="e"', 'test.launch.xml:2: not well-formed XML'),
])
def test_a_bad_file_is_an_error_naming_file_line_and_tag(tmp_path, body, message):
    path = launch_file(tmp_path, body)
    with pytest.raises(LaunchError) as error:
        launch_xml.load(path)
    assert message in str(error.value)
    assert str(error.value).startswith(str(path)), error.value


def test_the_root_must_be_launch(tmp_path):
    path = write(tmp_path / 'x.launch.xml', '<robot/>')
    with pytest.raises(LaunchError, match=r'x\.launch\.xml:1: <robot>: the root tag must be'):
        launch_xml.load(path)


def test_arguments_let_groups_and_conditions(tmp_path):
    path = launch_file(tmp_path, """\
        <arg name="preset" default="experiment2"/>
        <arg name="seed" description="the seed"/>
        <let name="label" value="$(var preset)_s$(var seed)"/>
        <group>
          <let name="label" value="inner"/>
          <node exec="in_group" name="$(var label)"/>
        </group>
        <group scoped="false"><let name="leaked" value="yes"/></group>
        <node exec="after" name="$(var label)_$(var leaked)"/>
        <node exec="never" if="$(eval &quot;'$(var preset)' == 'baseline'&quot;)"/>
        <node exec="always" unless="false"/>
        """)
    with pytest.raises(LaunchError, match="required launch argument 'seed' was not provided"):
        evaluate(path)
    launch = evaluate(path, seed='7')
    assert [(p.label, p.node_name) for p in launch.processes] == [
        ('in_group', 'inner'), ('after', 'experiment2_s7_yes'), ('always', '')]
    assert launch.declared == ['preset', 'seed']
    assert [p.label for p in evaluate(path, seed='1', preset='baseline').processes] == [
        'in_group', 'after', 'never', 'always']


def test_a_condition_must_be_true_or_false(tmp_path):
    path = launch_file(tmp_path, '<arg name="on" default="yes"/><node exec="e" if="$(var on)"/>')
    with pytest.raises(LaunchError, match="if='\\$\\(var on\\)' gives 'yes'; expected true"):
        evaluate(path)


def test_choices_are_checked(tmp_path):
    path = launch_file(tmp_path, '<arg name="p" default="a"><choice value="a"/>'
                                 '<choice value="b"/></arg>')
    evaluate(path, p='b')
    with pytest.raises(LaunchError, match=re.escape(
            "argument 'p' provided value 'c' is not valid. Valid options are: ['a', 'b']")):
        evaluate(path, p='c')


def test_a_node_becomes_the_command_line_ros2_run_would_give(tmp_path):
    path = launch_file(tmp_path, """\
        <arg name="seed" default="3"/>
        <node pkg="demo" exec="talker" name="chatter" namespace="robot" output="screen"
              args="--mode 'a b' $(var seed)x" ros_args="--log-level debug"
              sigterm_timeout="1.5" on_exit="shutdown">
          <param name="seed" value="$(var seed)"/>
          <param name="rate" value="0.0"/>
          <param name="flag" value="true"/>
          <param name="name" value="$(var seed)a"/>
          <param name="empty" value=""/>
          <param name="list" value="[1, 2]"/>
          <param from="$(find-pkg-share demo)/params.yaml"/>
          <param name="after" value="$(eval '1 + 1')"/>
          <remap from="chatter" to="/talk"/>
          <env name="MODE" value="$(var seed)"/>
        </node>
        """)
    process, = evaluate(path).processes
    assert process.label == 'talker' and process.output == 'screen'
    assert process.on_exit_shutdown and process.sigterm_timeout == 1.5
    assert process.sigkill_timeout == 5.0 and process.env == {'MODE': '3'}
    assert process.parameters == [
        {'seed': 3, 'rate': 0.0, 'flag': True, 'name': '3a', 'empty': '', 'list': [1, 2]},
        '/fake/share/demo/params.yaml', {'after': 2}]
    assert process.command(['P1', 'P2']) == [
        '/fake/lib/demo/talker', '--mode', 'a b', '3x', '--ros-args', '--log-level', 'debug',
        '--ros-args', '-r', '__node:=chatter', '-r', '__ns:=/robot', '--params-file', 'P1',
        '--params-file', '/fake/share/demo/params.yaml', '--params-file', 'P2',
        '-r', 'chatter:=/talk']


def test_a_parameter_of_a_type_ros_has_not_is_an_error(tmp_path):
    path = launch_file(tmp_path, '<node exec="e"><param name="d" value="{a: 1}"/></node>')
    with pytest.raises(LaunchError, match="parameter 'd' is '{a: 1}'; expected a bool"):
        evaluate(path)


def test_include_passes_its_arguments_and_reads_xml_only(tmp_path):
    write(tmp_path / 'inner.launch.xml', """\
        <launch>
          <arg name="who"/>
          <node exec="inner" name="$(var who)_$(var extra)"/>
        </launch>
        """)
    path = launch_file(tmp_path, """\
        <let name="extra" value="x"/>
        <include file="$(dirname)/inner.launch.xml"><arg name="who" value="me"/></include>
        <node exec="outer" name="$(var who)"/>
        <include file="$(dirname)/other.launch.py" if="$(var bad)"/>
        """)
    launch = evaluate(path, bad='false')
    assert [p.node_name for p in launch.processes] == ['me_x', 'me']
    assert launch.declared == ['who']
    with pytest.raises(LaunchError, match=r"other\.launch\.py' is not an XML launch file"):
        evaluate(path, bad='true')
    write(tmp_path / 'self.launch.xml', '<launch><include file="$(filename)"/></launch>')
    with pytest.raises(LaunchError, match='includes nest deeper than 32'):
        evaluate(tmp_path / 'self.launch.xml')


def test_show_args_prints_upstreams_format(tmp_path):
    path = launch_file(tmp_path, """\
        <arg name="preset" default="experiment2" description="the preset">
          <choice value="baseline"/><choice value="experiment2"/>
        </arg>
        <arg name="out" default="$(env HOME)/bags"/>
        <group if="true"><arg name="seed"/></group>
        """)
    assert format_arguments(launch_xml.declared_arguments(launch_xml.load(path))) == (
        "Arguments (pass arguments as '<name>:=<value>'):\n"
        "\n    'preset':\n        the preset. Valid choices are: ['baseline', 'experiment2']\n"
        "        (default: 'experiment2')\n"
        "\n    'out':\n        no description given\n"
        "        (default: EnvVar('HOME') + '/bags')\n"
        "\n    'seed':*\n        no description given\n"
        '\n* argument(s) which are only used if specific conditions occur')


# -- the experiment's launch file --------------------------------------------------------------

def _effective(parameters, node):
    """Return {name: value} a node gets from a list of parameter files and dicts."""
    out = {}
    for item in parameters:
        if isinstance(item, dict):
            out.update(item)
            continue
        data = yaml.safe_load(pathlib.Path(item).read_text()) or {}
        for key in ('/**', f'/{node}'):
            out.update((data.get(key) or {}).get('ros__parameters') or {})
    return out


def _from_argv(argv, node):
    """Return the parameters of an experiment_plan command line (-p and --params-file)."""
    items, i = [], argv.index('--ros-args') + 1
    while i < len(argv):
        if argv[i] == '-p':
            name, _, value = argv[i + 1].partition(':=')
            items.append({name: yaml.safe_load(value)})
        elif argv[i] == '--params-file':
            items.append(argv[i + 1])
        i += 2
    return _effective(items, node)


@pytest.mark.parametrize('checkpoints, embedder, layout', [
    ({}, '', ''),
    ({name: f'/ckpt/{name}' for name in CHECKPOINTS}, '', 'close_pair'),
    ({'yolo_cfg': '/ckpt/yolo.cfg'}, 'presence', 'LAYOUT_FILE'),
])
def test_the_launch_file_gives_each_node_what_the_runner_gives_it(checkpoints, embedder,
                                                                  layout):
    from ament_index_python.packages import get_package_share_directory
    from curiosity_bringup.experiment_plan import Checkpoints, commands, make_plan
    from curiosity_core.presets import PRESET_NAMES
    if layout == 'LAYOUT_FILE':
        layout = str(pathlib.Path(get_package_share_directory('cozmo_bridge')) / 'config' /
                     'near_wall.yaml')
    config = pathlib.Path(get_package_share_directory('curiosity')) / 'config'
    loaded = launch_xml.load(LAUNCH_FILE)
    for preset in PRESET_NAMES:
        plan = make_plan(preset, 3, 30, 'bags', config / f'{preset}.yaml',
                         Checkpoints(**checkpoints), embedder, layout=layout)
        launch = launch_xml.evaluate(
            loaded, dict(preset=preset, seed='3', turns='30', layout=layout,
                         run_id=plan.run_id, embedder=embedder, **checkpoints),
            Packages(), dict(os.environ))
        planned = {name: _from_argv(argv, name) for name, argv in commands(plan)}
        assert [p.label for p in launch.processes] == list(planned)
        for process in launch.processes:
            got = _effective(process.parameters, process.node_name)
            # The launch file passes every checkpoint; the perception node reads only those of
            # the back-ends it runs, which experiment_plan passes alone.
            unused = {k for k in CHECKPOINTS if k not in planned[process.label]}
            # The runner itself starts curiosity once the recorder and wac listen.
            unused.add('wait_for_turn_subscribers')
            got = {k: v for k, v in got.items() if v != '' and k not in unused}
            assert got == planned[process.label], (preset, process.label)
            assert process.node_name == process.label


def test_a_users_node_takes_the_place_of_ours(tmp_path):
    # docs/extending.md: start_perception:=false leaves ours out, an including file adds its own.
    loaded = launch_xml.load(LAUNCH_FILE)
    launch = launch_xml.evaluate(loaded, {'start_perception': 'false'}, Packages(),
                                 dict(os.environ))
    assert [p.label for p in launch.processes] == ['recorder', 'wac', 'bridge', 'curiosity']
    launch = launch_xml.evaluate(loaded, {'start_wac': 'false'}, Packages(), dict(os.environ))
    assert 'wac' not in [p.label for p in launch.processes]
    mine = tmp_path / 'mine.launch.xml'
    mine.write_text(
        f'<launch><include file="{LAUNCH_FILE}"><arg name="start_perception" value="false"/>'
        '</include><node pkg="curiosity" exec="replay" name="perception"/></launch>')
    launch = launch_xml.evaluate(launch_xml.load(mine), {}, Packages(), dict(os.environ))
    assert [(p.label, p.node_name) for p in launch.processes][-2:] == [
        ('curiosity', 'curiosity'), ('replay', 'perception')]


def test_the_launch_file_shows_its_arguments(ros_env):
    result = subprocess.run(ros2_command() + ['launch', 'curiosity_bringup',
                                              'experiment.launch.xml', '--show-args'],
                            env=ros_env, capture_output=True, text=True, timeout=30)
    assert result.returncode == 0, result.stderr
    names = re.findall(r"^    '(\w+)':", result.stdout, re.MULTILINE)
    assert names == ['preset', 'seed', 'turns', 'layout', 'out', 'run_id', 'embedder',
                     *CHECKPOINTS, 'start_perception', 'start_wac']
    assert "(default: 'experiment2')" in result.stdout


# -- the launcher, across processes ----------------------------------------------------------

@pytest.fixture
def fake_env(ros_env, tmp_path):
    """ros_env with a package 'fakepkg' (its executable 'talker') first on AMENT_PREFIX_PATH."""
    prefix = tmp_path / 'prefix'
    write(prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / 'fakepkg', '')
    script = write(prefix / 'lib' / 'fakepkg' / 'talker', f'#!{sys.executable}\n' + TALKER)
    script.chmod(0o755)
    env = dict(ros_env, AMENT_PREFIX_PATH=f"{prefix}{os.pathsep}{ros_env['AMENT_PREFIX_PATH']}",
               ROS_LOG_DIR=str(tmp_path / 'log'), CURIOSITY_ROS2_NO_DEFER='1')
    env.pop('CURIOSITY_REAL_ROS2', None)
    return env


def talker(name, args='', extra=''):
    return (f'<node pkg="fakepkg" exec="talker" exec_name="{name}" name="{name}" '
            f'output="screen" args="{args}" {extra}/>\n')


def run_launch(env, tmp_path, *args, timeout=30):
    return subprocess.run(ros2_command() + ['launch', *map(str, args)], env=env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=timeout)


def start_launch(env, tmp_path, *args):
    log = tmp_path / 'launch.out'
    proc = subprocess.Popen(ros2_command() + ['launch', *map(str, args)], env=env,
                            cwd=tmp_path, stdout=log.open('w'), stderr=subprocess.STDOUT)
    return proc, log


def finish(proc, timeout=30):
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        raise


def test_an_on_exit_node_ends_the_launch_and_every_other_gets_sigint(fake_env, tmp_path):
    path = launch_file(tmp_path, '<arg name="code" default="0"/>\n' + talker('stays') + talker(
        'quits', 'exit=$(var code) wait=stays,n3', 'on_exit="shutdown"') + """\
        <node pkg="fakepkg" exec="talker" name="n3" output="screen" args="partial=no-newline">
          <param name="seed" value="3"/>
          <param name="rate" value="0.0"/>
          <param name="text" value=""/>
        </node>
        """)
    result = run_launch(fake_env, tmp_path, path)
    out = result.stdout
    assert result.returncode == 0, out + result.stderr
    assert re.search(r'^\[INFO\] \[stays-1\]: process started with pid \[\d+\]$', out, re.M)
    assert re.search(r'^\[quits-2\] ros --ros-args -r __node:=quits$', out, re.M)
    assert re.search(r'^\[quits-2\] to stderr$', out, re.M)
    assert re.search(r'^\[INFO\] \[quits-2\]: process has finished cleanly \[pid \d+\]$', out,
                     re.M)
    assert '[INFO] [launch]: process[quits-2] was required: shutting down launched system' in out
    for name in ('stays-1', 'talker-3'):
        assert f"[INFO] [{name}]: sending signal 'SIGINT' to process[{name}]" in out
    assert '[stays-1] got SIGINT' in out
    # A last line without its newline comes out when the process ends.
    assert re.search(r'^\[talker-3\] no-newline end$', out, re.M), out
    # Parameters reach the node typed, in a parameters file of their own.
    params = re.search(r'^\[talker-3\] params (.*)$', out, re.M).group(1)
    assert yaml.safe_load(ast.literal_eval(params)) == {'/**': {'ros__parameters': {
        'seed': 3, 'rate': 0.0, 'text': ''}}}
    result = run_launch(fake_env, tmp_path, path, 'code:=3')
    assert result.returncode == 3, result.stdout + result.stderr
    assert re.search(r"\[ERROR\] \[quits-2\]: process has died \[pid \d+, exit code 3, cmd '\S+"
                     r"/talker exit=3 wait=stays,n3 --ros-args -r __node:=quits'\]\.",
                     result.stdout)


def test_ctrl_c_stops_every_process_then_sigterm_then_sigkill(fake_env, tmp_path):
    path = launch_file(tmp_path, talker('polite') + talker(
        'stubborn', 'sigint=ignore', 'sigterm_timeout="0.5"') + talker(
        'deaf', 'sigint=ignore sigterm=ignore', 'sigterm_timeout="0.5" sigkill_timeout="0.5"'))
    proc, log = start_launch(fake_env, tmp_path, path)
    try:
        for name in ('polite-1', 'stubborn-2', 'deaf-3'):
            assert wait_for_log(log, rf'\[{name}\] up', 20), log.read_text()
        proc.send_signal(signal.SIGINT)
        assert finish(proc) == 130, log.read_text()
    finally:
        if proc.poll() is None:
            proc.kill()
    out = log.read_text()
    assert '[WARNING] [launch]: user interrupted with ctrl-c (SIGINT): stopping every process' \
        in out
    assert '[polite-1] got SIGINT' in out
    assert re.search(r'\[INFO\] \[polite-1\]: process has finished cleanly', out)
    assert ("[ERROR] [stubborn-2]: process[stubborn-2] failed to terminate '0.5' seconds after "
            "receiving 'SIGINT', escalating to 'SIGTERM'") in out
    assert re.search(r'process has died \[pid \d+, exit code -15, cmd \S+talker sigint=ignore '
                     r'--ros-args -r __node:=stubborn', out)
    assert "[INFO] [deaf-3]: sending signal 'SIGKILL' to process[deaf-3]" in out
    assert re.search(r'\[deaf-3\]: process has died \[pid \d+, exit code -9', out)


def test_sigterm_stops_the_launch_as_ctrl_c_does(fake_env, tmp_path):
    proc, log = start_launch(fake_env, tmp_path, launch_file(tmp_path, talker('polite')))
    try:
        assert wait_for_log(log, r'\[polite-1\] up', 20), log.read_text()
        proc.send_signal(signal.SIGTERM)
        assert finish(proc) == 143, log.read_text()
    finally:
        if proc.poll() is None:
            proc.kill()
    out = log.read_text()
    assert '[WARNING] [launch]: SIGTERM received: stopping every process' in out
    assert '[polite-1] got SIGINT' in out


def test_the_launch_ends_when_every_process_has(fake_env, tmp_path):
    path = launch_file(tmp_path, talker('a', 'exit=0') + talker('b', 'exit=0'))
    result = run_launch(fake_env, tmp_path, path)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.count('process has finished cleanly') == 2
    path = launch_file(tmp_path, talker('a', 'exit=0') + talker('b', 'exit=4'))
    assert run_launch(fake_env, tmp_path, path).returncode == 1


def test_a_package_and_a_file_and_arguments_from_the_command_line(fake_env, tmp_path):
    write(tmp_path / 'prefix' / 'share' / 'fakepkg' / 'launch' / 'one.launch.xml',
          '<launch><arg name="code"/>' + talker('one', 'exit=$(var code)', 'on_exit="shutdown"')
          + '</launch>')
    assert run_launch(fake_env, tmp_path, 'fakepkg', 'one.launch.xml', 'code:=5').returncode == 5
    # A path: the next word is an argument; arguments not declared get a warning.
    path = tmp_path / 'prefix' / 'share' / 'fakepkg' / 'launch' / 'one.launch.xml'
    result = run_launch(fake_env, tmp_path, path, 'code:=6', 'cdoe:=1')
    assert result.returncode == 6
    assert ("[WARNING] [launch]: argument(s) 'cdoe' given but not declared by "
            f'{path} (declared: code)') in result.stderr


@pytest.mark.parametrize('args, message', [
    (['nopkg', 'x.launch.xml'], "Package 'nopkg' not found"),
    (['fakepkg', 'nope.launch.xml'], "file 'nope.launch.xml' was not found in the share "
                                     "directory of package 'fakepkg'"),
    (['no/such.launch.xml'], "No launch file supplied: 'no/such.launch.xml' is not a file"),
    (['GOOD', 'code'], "malformed launch argument 'code', expected format '<name>:=<value>'"),
    (['BADSUB'], "BADSUB:1: <node>: attribute 'exec': unknown substitution '$(nope ...)'"),
    (['BADEXE'], "executable 'nope' not found in package 'fakepkg' (its executables: talker)"),
    (['BADPKG'], "package 'nopkg' not found, searching: ["),
])
def test_errors_stop_the_launch_before_any_process_starts(fake_env, tmp_path, args, message):
    files = {'GOOD': '<node pkg="fakepkg" exec="talker"/>', 'BADSUB': '<node exec="$(nope x)"/>',
             'BADEXE': '<node pkg="fakepkg" exec="nope"/>',
             'BADPKG': '<node pkg="nopkg" exec="x"/>'}
    paths = {key: write(tmp_path / f'{key}.launch.xml', f'<launch>{body}</launch>')
             for key, body in files.items()}
    for key, path in paths.items():
        message = message.replace(key, str(path))
    result = run_launch(fake_env, tmp_path, *[paths.get(a, a) for a in args])
    assert result.returncode == 1
    assert message in result.stderr, result.stderr
    assert 'process started' not in result.stdout


def test_an_experiment_runs_to_its_end_and_records_its_bag(ros_env, tmp_path):
    from ament_index_python.packages import get_package_share_directory
    from curiosity_bag.bag_reader import RunBag
    layout = pathlib.Path(get_package_share_directory('cozmo_bridge')) / 'config' / \
        'paper_arena.yaml'
    env = dict(ros_env, ROS_LOG_DIR=str(tmp_path / 'log'), CURIOSITY_ROS2_NO_DEFER='1')
    result = run_launch(env, tmp_path, 'curiosity_bringup', 'experiment.launch.xml',
                        'preset:=experiment2', 'seed:=3', 'turns:=30', f'layout:={layout}',
                        timeout=120)
    out = result.stdout
    assert result.returncode == 0, out[-4000:] + result.stderr
    assert re.search(r'^\[INFO\] \[curiosity-5\]: process has finished cleanly', out, re.M), out
    assert 'Traceback' not in out, out
    bag, = (tmp_path / 'bags').iterdir()
    run = RunBag(bag)
    assert re.fullmatch(r'\d{8}T\d{6}Z_experiment2_s3', run.run_id)
    assert run.info['preset'] == 'experiment2' and run.info['seed'] == '3'
    assert run.info['arena_source'] == str(layout)
    assert [t.index for t in run.turns()] == list(range(30))
