# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 launch PKG FILE.launch.xml [name:=value ...]`, `ros2 launch PATH [name:=value ...]`.

The file is read and evaluated first (curiosity_ros2cli.launch_xml: tags, substitutions,
arguments), so that a mistake in it, an unknown package or a missing executable stops the
launch before any process starts. Then every node is a child process started as `ros2 run`
would start it, in file order, each in a process group of its own so that the terminal's
Ctrl-C reaches this launcher only. Their output lines come out as upstream's do, prefixed
'[exec-N] ' (N counts the processes). The launch ends when a node with on_exit="shutdown"
exits, on Ctrl-C or SIGTERM, or when every process has exited: each process still running then
gets SIGINT, SIGTERM after its sigterm_timeout and SIGKILL after its sigkill_timeout (5 s each
unless the file says otherwise), as upstream does; a second Ctrl-C kills them at once.
"""

import datetime
import os
import selectors
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

from ament_index_python.packages import get_package_prefix
from ament_index_python.packages import get_package_share_directory
from ament_index_python.packages import PackageNotFoundError
from curiosity_ros2cli import launch_xml
from curiosity_ros2cli.verbs.pkg import executable_paths
import yaml

# After a process exited, how long its pipes may stay open (a child it left behind holds them)
# before its output is given up.
PIPE_GRACE_S = 1.0
TICK_S = 0.1


def add_command(commands):
    """Add `ros2 launch`."""
    parser = commands.add_parser(
        'launch', help='Run a launch file', description='Run a launch file (launch XML; '
        'the subset this venv reads is in docs/launch.md)', allow_abbrev=False)
    parser.add_argument(
        '-n', '--noninteractive', action='store_true',
        help='Run the launch system non-interactively (accepted for compatibility: the '
             'processes always get SIGINT from the launcher)')
    parser.add_argument('-d', '--debug', action='store_true',
                        help="Put the launch system in debug mode: print each process's "
                             'command line')
    parser.add_argument('-s', '--show-args', '--show-arguments', action='store_true',
                        help='Show arguments that may be given to the launch file.')
    parser.add_argument('-a', '--show-all-subprocesses-output', action='store_true',
                        help="Show all launched subprocesses' output by overriding their "
                             'output configuration')
    parser.add_argument('package_name',
                        help='Name of the ROS package which contains the launch file')
    parser.add_argument('launch_file_name', nargs='?', help='Name of the launch file')
    parser.add_argument('launch_arguments', nargs='*',
                        help="Arguments to the launch file; '<name>:=<value>' (for "
                             'duplicates, last one wins)')
    parser.set_defaults(func=_main)


class Packages:
    """What the substitutions and <node pkg=...> look up in the ament index."""

    def share(self, package):
        """Return a package's share folder."""
        try:
            return get_package_share_directory(package)
        except (PackageNotFoundError, ValueError):
            raise launch_xml.LaunchError(_not_found(package)) from None

    def prefix(self, package):
        """Return a package's install prefix."""
        try:
            return get_package_prefix(package)
        except (PackageNotFoundError, ValueError):
            raise launch_xml.LaunchError(_not_found(package)) from None

    def executable(self, package, name):
        """Return the path of an executable of a package, as `ros2 run` finds it."""
        paths = executable_paths(package)
        if paths is None:
            raise launch_xml.LaunchError(_not_found(package))
        matches = [p for p in paths if os.path.basename(p) == name]
        if not matches:
            raise launch_xml.LaunchError(
                f"executable '{name}' not found in package '{package}' (its executables: "
                f"{', '.join(os.path.basename(p) for p in paths) or 'none'})")
        if len(matches) > 1:
            raise launch_xml.LaunchError(f"executable '{name}' found more than once in "
                                         f"package '{package}': {', '.join(matches)}")
        return matches[0]


def _not_found(package):
    return (f"package '{package}' not found, searching: "
            f"{os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep)}")


def find_launch_file(package, file_name):
    """Return the path of file_name in a package's share folder; raise LookupError if not one."""
    try:
        share = get_package_share_directory(package)
    except (PackageNotFoundError, ValueError) as error:
        raise LookupError(f"Package '{package}' not found: {error}") from None
    if file_name is None:
        raise LookupError(f"no launch file given for package '{package}' (ros2 launch "
                          f'{package} <file.launch.xml>)')
    found = sorted(os.path.join(root, name) for root, _, names in os.walk(share)
                   for name in names if name == file_name)
    if not found:
        raise LookupError(f"file '{file_name}' was not found in the share directory of "
                          f"package '{package}' which is at '{share}'")
    if len(found) > 1:
        raise LookupError(f"file '{file_name}' was found more than once in the share "
                          f"directory of package '{package}': "
                          f"[{', '.join(repr(p) for p in found)}]")
    return found[0]


def format_arguments(arguments):
    """Return what `ros2 launch --show-args` prints, in upstream's format."""
    lines = ["Arguments (pass arguments as '<name>:=<value>'):"]
    for argument in arguments:
        text = f"\n    '{argument.name}':{'*' if argument.conditional else ''}\n        " \
               f'{argument.description}'
        if argument.default is not None:
            text += f'\n        (default: {launch_xml.describe(argument.default or ("",))})'
        lines.append(text)
    if not arguments:
        lines.append('\n  No arguments.')
    elif any(a.conditional for a in arguments):
        lines.append('\n* argument(s) which are only used if specific conditions occur')
    return '\n'.join(lines)


def _main(args):
    items = list(args.launch_arguments)
    if os.path.isfile(args.package_name):
        path = args.package_name
        if args.launch_file_name is not None:
            items.insert(0, args.launch_file_name)
    elif os.path.sep in args.package_name or args.package_name.endswith('.xml'):
        return f"No launch file supplied: '{args.package_name}' is not a file"
    else:
        try:
            path = find_launch_file(args.package_name, args.launch_file_name)
        except LookupError as error:
            return str(error)
    try:
        launch_file = launch_xml.load(path)
        if args.show_args:
            print(format_arguments(launch_xml.declared_arguments(launch_file)))
            return 0
        given = launch_xml.parse_arguments(items)
        launch = launch_xml.evaluate(launch_file, given, Packages(), dict(os.environ))
    except launch_xml.LaunchError as error:
        return f'ros2 launch: {error}'
    unknown = [name for name in given if name not in launch.declared]
    if unknown:
        print(f"[WARNING] [launch]: argument(s) {', '.join(repr(u) for u in unknown)} given "
              f"but not declared by {path} (declared: {', '.join(launch.declared) or 'none'})",
              file=sys.stderr, flush=True)
    return Launcher(launch.processes, debug=args.debug,
                    show_all=args.show_all_subprocesses_output).run()


def log_folder():
    """Return this launch's log folder, as upstream names it (not created here)."""
    base = os.environ.get('ROS_LOG_DIR') or os.path.join(
        os.environ.get('ROS_HOME') or os.path.join(os.path.expanduser('~'), '.ros'), 'log')
    stamp = datetime.datetime.now().strftime('%Y-%m-%d-%H-%M-%S-%f')
    return os.path.join(base, f'{stamp}-{socket.gethostname()}-{os.getpid()}')


class Child:
    """One started process: its spec, Popen, output buffers and shutdown deadlines."""

    def __init__(self, spec, name):
        self.spec, self.name = spec, name
        self.proc, self.cmd = None, []
        self.buffers = {'stdout': b'', 'stderr': b''}
        self.open_streams = set()
        self.code = None               # exit code once finished
        self.exited_at = None
        self.finished = False
        self.signalled = None          # the last signal the launcher sent
        self.escalate_at = None

    def shown(self, stream):
        """Tell whether the lines of a stream are shown: output 'log' shows stderr only."""
        return self.spec.output != 'log' or stream == 'stderr'


class Launcher:
    """Runs the processes of a Launch until the launch ends; returns the exit code."""

    def __init__(self, processes, debug=False, show_all=False):
        self.specs = processes
        self.debug, self.show_all = debug, show_all
        self.children = []
        self.selector = selectors.DefaultSelector()
        self.signals, self.interrupts = [], 0
        self.stopping = None           # the reason, once shutting down
        self.code = None
        self.log = None
        self.screen_ok = True

    # -- output --------------------------------------------------------------------------

    def _emit(self, line, screen=True, logged=True):
        if screen and self.screen_ok:
            try:
                sys.stdout.write(line + '\n')
                sys.stdout.flush()
            except (BrokenPipeError, OSError):
                # The reader went away: go on without a screen, the processes still need
                # their shutdown.
                self.screen_ok = False
        if logged and self.log is not None:
            self.log.write(f'{time.time():.7f} {line}\n')
            self.log.flush()

    def info(self, who, text, level='INFO'):
        """Print and log one of the launcher's own lines, upstream's '[LEVEL] [who]: text'."""
        self._emit(f'[{level}] [{who}]: {text}')

    def _on_output(self, child, stream, data):
        buffer = child.buffers[stream] + data
        *lines, rest = buffer.split(b'\n')
        child.buffers[stream] = rest
        for line in lines:
            self._line(child, stream, line)

    def _line(self, child, stream, raw):
        text = raw.decode(errors='replace').rstrip('\r')
        screen = self.show_all or child.shown(stream)
        self._emit(f'[{child.name}] {text}', screen=screen,
                   logged=self.show_all or child.spec.output != 'screen')

    # -- processes -----------------------------------------------------------------------

    def _start(self, spec, number, params_dir):
        child = Child(spec, f'{spec.label}-{number}')
        files = []
        for index, item in enumerate(p for p in spec.parameters if isinstance(p, dict)):
            path = os.path.join(params_dir, f'{child.name}-{index}.yaml')
            with open(path, 'w') as handle:
                yaml.safe_dump({'/**': {'ros__parameters': item}}, handle,
                               default_flow_style=False)
            files.append(path)
        child.cmd = spec.command(files)
        env = dict(os.environ)
        # Python nodes' print() reaches the screen as it comes, not when a pipe buffer fills.
        env.setdefault('PYTHONUNBUFFERED', '1')
        env.update(spec.env)
        if self.debug:
            self.info(child.name, f"process details: cmd='{' '.join(child.cmd)}', "
                      f"cwd='{spec.cwd}', custom_env?={bool(spec.env)}")
        try:
            child.proc = subprocess.Popen(child.cmd, stdin=subprocess.DEVNULL,
                                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                          cwd=spec.cwd, env=env, process_group=0)
        except OSError as error:
            self.info(child.name, f'exception occurred while executing process: {error}',
                      'ERROR')
            child.finished, child.code = True, 1
            self.children.append(child)
            if spec.on_exit_shutdown:
                self._shutdown(f'process[{child.name}] could not start', 1)
            return
        for stream in ('stdout', 'stderr'):
            pipe = getattr(child.proc, stream)
            os.set_blocking(pipe.fileno(), False)
            self.selector.register(pipe, selectors.EVENT_READ, (child, stream))
            child.open_streams.add(stream)
        self.children.append(child)
        self.info(child.name, f'process started with pid [{child.proc.pid}]')

    def _read(self, timeout):
        for key, _ in self.selector.select(timeout):
            child, stream = key.data
            try:
                data = os.read(key.fd, 65536)
            except BlockingIOError:
                continue
            except OSError:
                data = b''
            if data:
                self._on_output(child, stream, data)
            else:
                self._close_stream(child, stream)

    def _close_stream(self, child, stream):
        pipe = getattr(child.proc, stream)
        self.selector.unregister(pipe)
        pipe.close()
        child.open_streams.discard(stream)
        if child.buffers[stream]:
            self._line(child, stream, child.buffers[stream])
            child.buffers[stream] = b''

    def _reap(self):
        now = time.monotonic()
        for child in self.children:
            if child.finished:
                continue
            if child.exited_at is None and child.proc.poll() is not None:
                child.exited_at = now
            if child.exited_at is None:
                continue
            if child.open_streams and now - child.exited_at < PIPE_GRACE_S:
                continue
            for stream in list(child.open_streams):
                self._close_stream(child, stream)
            self._finish(child)

    def _finish(self, child):
        child.finished, child.code = True, child.proc.returncode
        pid = child.proc.pid
        if child.code == 0:
            self.info(child.name, f'process has finished cleanly [pid {pid}]')
        else:
            self.info(child.name, f'process has died [pid {pid}, exit code {child.code}, '
                      f"cmd '{' '.join(child.cmd)}'].", 'ERROR')
        if child.spec.on_exit_shutdown and self.stopping is None:
            self.info('launch', f'process[{child.name}] was required: shutting down launched '
                      'system')
            self._shutdown(f'process[{child.name}] exited', _exit_code(child.code))

    def _signal(self, child, signum):
        child.signalled = signum
        self.info(child.name, f"sending signal '{signal.Signals(signum).name}' to "
                  f'process[{child.name}]')
        try:
            os.kill(child.proc.pid, signum)
        except ProcessLookupError:
            pass

    def _shutdown(self, reason, code):
        self.stopping, self.code = reason, code
        now = time.monotonic()
        for child in self.children:
            if not child.finished and child.exited_at is None and child.proc.poll() is None:
                self._signal(child, signal.SIGINT)
                child.escalate_at = now + child.spec.sigterm_timeout

    def _escalate(self):
        now = time.monotonic()
        for child in self.children:
            if child.finished or child.escalate_at is None or now < child.escalate_at:
                continue
            if child.proc.poll() is not None:
                continue
            if child.signalled == signal.SIGINT:
                self.info(child.name, f'process[{child.name}] failed to terminate '
                          f"'{child.spec.sigterm_timeout}' seconds after receiving 'SIGINT', "
                          "escalating to 'SIGTERM'", 'ERROR')
                self._signal(child, signal.SIGTERM)
                child.escalate_at = now + child.spec.sigkill_timeout
            elif child.signalled == signal.SIGTERM:
                self.info(child.name, f'process[{child.name}] failed to terminate '
                          f"'{child.spec.sigkill_timeout}' seconds after receiving 'SIGTERM', "
                          "escalating to 'SIGKILL'", 'ERROR')
                self._signal(child, signal.SIGKILL)
                child.escalate_at = None

    def _on_signals(self):
        while self.signals:
            signum = self.signals.pop(0)
            self.interrupts += 1
            text = ('user interrupted with ctrl-c (SIGINT)' if signum == signal.SIGINT
                    else f'{signal.Signals(signum).name} received')
            if self.stopping is None:
                self.info('launch', f'{text}: stopping every process', 'WARNING')
                self._shutdown(text, 128 + signum)
            elif self.interrupts == 1:
                self.info('launch', f'{text} while stopping ({self.stopping}); Ctrl-C again '
                          'to kill every process at once', 'WARNING')
            else:
                self.info('launch', f'{text} again: killing every process still running '
                          '(SIGKILL)', 'WARNING')
                for child in self.children:
                    if not child.finished and child.proc.poll() is None:
                        self._signal(child, signal.SIGKILL)
                        child.escalate_at = None

    def run(self):
        """Start every process, wait for the launch to end, stop the rest; the exit code."""
        previous = {s: signal.signal(s, lambda signum, frame: self.signals.append(signum))
                    for s in (signal.SIGINT, signal.SIGTERM)}
        folder = log_folder()
        params_dir = tempfile.mkdtemp(prefix='launch_params_')
        try:
            os.makedirs(folder, exist_ok=True)
            self.log = open(os.path.join(folder, 'launch.log'), 'a')
        except OSError as error:
            print(f'[WARNING] [launch]: no launch log ({folder}: {error.strerror})',
                  file=sys.stderr)
        try:
            self.info('launch', f'All log files can be found below {folder}')
            self.info('launch', 'Default logging verbosity is set to INFO')
            for number, spec in enumerate(self.specs, 1):
                self._on_signals()
                if self.stopping is not None:
                    break
                self._start(spec, number, params_dir)
            while not all(child.finished for child in self.children):
                self._read(TICK_S if self.children else 0)
                self._on_signals()
                self._reap()
                self._escalate()
            if self.code is None:
                self.code = 0 if all(c.code == 0 for c in self.children) else 1
            return self.code
        finally:
            for child in self.children:           # only after an error of the launcher itself
                if child.proc is not None and child.proc.poll() is None:
                    child.proc.kill()
                    child.proc.wait()
            self.selector.close()
            shutil.rmtree(params_dir, ignore_errors=True)
            if self.log is not None:
                self.log.close()
            for signum, handler in previous.items():
                signal.signal(signum, handler)


def _exit_code(code):
    """Return the launch's exit code for a process's (a signal's death gives 128 + N)."""
    return code if code >= 0 else 128 - code
