# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The subset of the ROS 2 launch XML format that our `ros2 launch` reads: pure, no rclpy.

    load(path)                        -> LaunchFile (the checked tree, substitutions parsed)
    evaluate(launch_file, arguments, packages, environ) -> Launch (the processes to start)
    declared_arguments(launch_file)   -> what `ros2 launch --show-args` lists

Tags, attributes and substitutions follow upstream launch / launch_xml / launch_ros (Jazzy), so
a file that loads here runs the same under a real `ros2 launch`: see SUPPORTED and
SUBSTITUTIONS. Upstream ignores an attribute it does not know; here it is an error naming the
file, the line, the tag and what is supported, so that a typo never passes unseen.
`$(eval EXPR)` is evaluated by a small interpreter of Python expressions (literals, and / or /
not, comparisons, `in`, + - * / // %, `a if c else b`), not by Python's eval.
"""

import ast
from dataclasses import dataclass, field
import os
import re
import shlex
from xml.parsers import expat

import yaml

CONDITIONS = ('if', 'unless')
ACTIONS = ('arg', 'let', 'node', 'group', 'include')
# tag: (attributes, child tags). An include's <arg> is (name, value): INCLUDE_ARG.
SUPPORTED = {
    'launch': (('version', 'deprecated'), ACTIONS),
    'arg': (('name', 'default', 'description') + CONDITIONS, ('choice',)),
    'choice': (('value',), ()),
    'let': (('name', 'value') + CONDITIONS, ()),
    'node': (('pkg', 'exec', 'name', 'namespace', 'exec_name', 'output', 'on_exit', 'args',
              'ros_args', 'cwd', 'sigterm_timeout', 'sigkill_timeout') + CONDITIONS,
             ('param', 'remap', 'env')),
    'param': (('name', 'value', 'from'), ()),
    'remap': (('from', 'to'), ()),
    'env': (('name', 'value'), ()),
    'group': (('scoped',) + CONDITIONS, ACTIONS),
    'include': (('file',) + CONDITIONS, ('arg',)),
}
INCLUDE_ARG = (('name', 'value'), ())
REQUIRED = {'arg': ('name',), 'choice': ('value',), 'let': ('name', 'value'),
            'node': ('exec',), 'remap': ('from', 'to'), 'env': ('name', 'value'),
            'include': ('file',)}
# name: (least, most arguments)
SUBSTITUTIONS = {'var': (1, 2), 'env': (1, 2), 'find-pkg-share': (1, 1),
                 'find-pkg-prefix': (1, 1), 'dirname': (0, 0), 'filename': (0, 0),
                 'eval': (1, 2)}
OUTPUTS = ('screen', 'log', 'both')
DEFAULT_TIMEOUT_S = 5.0      # upstream's sigterm_timeout and sigkill_timeout
MAX_INCLUDE_DEPTH = 32


class LaunchError(ValueError):
    """A launch file that cannot be read or run; the message names where and what."""


# -- substitutions -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Sub:
    """One $(name arg ...) substitution; each argument is a tuple of parts (str or Sub)."""

    name: str
    args: tuple = ()


def parse_substitutions(text):
    """
    Return the parts (str or Sub) of an attribute value, as upstream's grammar reads it.

    `$(` opens a substitution; its arguments are separated by one space and may be quoted
    ('...' or "..."), where text and nested substitutions mix; a backslash escapes the next
    character. Raises LaunchError naming the problem.
    """
    parts, i = _template(text, 0, None)
    if i != len(text):
        raise LaunchError(f"unexpected '{text[i]}' at character {i + 1}")
    return tuple(parts)


def _template(text, i, quote):
    parts, chunk = [], []
    while i < len(text):
        c = text[i]
        if quote is not None and c == quote:
            break
        if c == '\\' and i + 1 < len(text):
            chunk.append(text[i + 1])
            i += 2
        elif text.startswith('$(', i):
            if chunk:
                parts.append(''.join(chunk))
                chunk = []
            sub, i = _substitution(text, i, quote)
            parts.append(sub)
        else:
            chunk.append(c)
            i += 1
    if chunk:
        parts.append(''.join(chunk))
    return parts, i


def _substitution(text, i, quote):
    start, i = i, i + 2
    j = i
    while j < len(text) and (text[j].isalnum() or text[j] in '_-'):
        j += 1
    name = text[i:j]
    if not name or not name[0].isalpha():
        raise LaunchError(f"'$(' at character {start + 1} is not followed by a substitution "
                          'name')
    if name not in SUBSTITUTIONS:
        raise LaunchError(f"unknown substitution '$({name} ...)'; supported: "
                          f"{', '.join(SUBSTITUTIONS)}")
    args, i = [], j
    while i < len(text) and text[i] == ' ':
        arg, i = _argument(text, i + 1, quote)
        args.append(tuple(arg))
    if i >= len(text) or text[i] != ')':
        raise LaunchError(f"'$({name}' at character {start + 1} is not closed by ')'")
    least, most = SUBSTITUTIONS[name]
    if not least <= len(args) <= most:
        wanted = str(least) if least == most else f'{least} to {most}'
        raise LaunchError(f'$({name}) takes {wanted} argument(s), got {len(args)}')
    return Sub(name, tuple(args)), i + 1


def _argument(text, i, quote):
    if quote is None and i < len(text) and text[i] in '\'"':
        parts, j = _template(text, i + 1, text[i])
        if j >= len(text):
            raise LaunchError(f'the quote at character {i + 1} is not closed')
        return parts, j + 1
    parts, chunk = [], []
    stops = ' ()\'"' if quote is None else ' ()' + quote
    while i < len(text):
        c = text[i]
        if c == '\\' and i + 1 < len(text):
            chunk.append(text[i + 1])
            i += 2
        elif text.startswith('$(', i):
            if chunk:
                parts.append(''.join(chunk))
                chunk = []
            sub, i = _substitution(text, i, quote)
            parts.append(sub)
        elif c in stops:
            if c in '(\'"':
                raise LaunchError(f"unexpected '{c}' at character {i + 1} in a substitution "
                                  'argument (quote the argument, or escape it with \\)')
            break
        else:
            chunk.append(c)
            i += 1
    if chunk:
        parts.append(''.join(chunk))
    if not parts:
        raise LaunchError(f'an empty substitution argument at character {i + 1} (write '
                          "'' for an empty string)")
    return parts, i


def describe(parts):
    """Return how upstream describes parsed parts (the defaults of `--show-args`)."""
    return ' + '.join(_describe(part) for part in parts)


def _describe(part):
    if isinstance(part, str):
        return f"'{part}'"
    args = [describe(a) for a in part.args]
    if part.name == 'var':
        return f'LaunchConfig({args[0]})'
    if part.name == 'env':
        return f'EnvVar({args[0]})'
    if part.name in ('find-pkg-share', 'find-pkg-prefix'):
        kind = 'FindPackageShare' if part.name == 'find-pkg-share' else 'FindPackagePrefix'
        return f'{kind}(pkg={args[0]})'
    if part.name == 'dirname':
        return 'ThisLaunchFileDir()'
    if part.name == 'filename':
        return 'ThisLaunchFile()'
    modules = args[1:] or ["'math'"]
    return f"PythonExpr({args[0]}, [{', '.join(modules)}])"


class Context:
    """What substitutions read: launch configurations, environment, packages, current file."""

    def __init__(self, configurations, environ, packages, path):
        self.configurations = configurations
        self.environ = environ
        self.packages = packages
        self.path = path

    def perform(self, parts):
        """Return the text of parsed parts."""
        return ''.join(p if isinstance(p, str) else self._perform(p) for p in parts)

    def _perform(self, sub):
        args = [self.perform(a) for a in sub.args]
        if sub.name == 'var':
            if args[0] in self.configurations:
                return self.configurations[args[0]]
            if len(args) == 2:
                return args[1]
            raise LaunchError(f"launch configuration '{args[0]}' does not exist")
        if sub.name == 'env':
            value = self.environ.get(args[0], args[1] if len(args) == 2 else None)
            if value is None:
                raise LaunchError(f"environment variable '{args[0]}' does not exist")
            return value
        if sub.name == 'find-pkg-share':
            return self.packages.share(args[0])
        if sub.name == 'find-pkg-prefix':
            return self.packages.prefix(args[0])
        if sub.name == 'dirname':
            return os.path.dirname(self.path)
        if sub.name == 'filename':
            return self.path
        if len(args) == 2 and args[1].strip() not in ('', 'math'):
            raise LaunchError(f"$(eval): modules other than 'math' are not supported (got "
                              f"'{args[1]}')")
        return str(evaluate_expression(args[0]))


# -- $(eval) ----------------------------------------------------------------------------------

_BINARY = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
           ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b,
           ast.FloorDiv: lambda a, b: a // b, ast.Mod: lambda a, b: a % b}
_COMPARE = {ast.Eq: lambda a, b: a == b, ast.NotEq: lambda a, b: a != b,
            ast.Lt: lambda a, b: a < b, ast.LtE: lambda a, b: a <= b,
            ast.Gt: lambda a, b: a > b, ast.GtE: lambda a, b: a >= b,
            ast.In: lambda a, b: a in b, ast.NotIn: lambda a, b: a not in b}
_NAMES = {'True': True, 'False': False, 'None': None}
EVAL_SUPPORTED = ('literals, True/False/None, tuples and lists, and/or/not, comparisons '
                  "(== != < <= > >= in, not in), + - * / // % and 'a if c else b'")
MAX_TEXT = 100_000


def evaluate_expression(text):
    """Return the value of a Python expression of the $(eval) subset (LaunchError if not)."""
    try:
        tree = ast.parse(text.strip(), mode='eval')
    except SyntaxError as error:
        raise LaunchError(f'$(eval): {error.msg} in {text!r}') from None
    try:
        return _eval(tree.body, text)
    except (TypeError, ZeroDivisionError, OverflowError) as error:
        raise LaunchError(f'$(eval): {error} in {text!r}') from None


def _eval(node, text):
    if isinstance(node, ast.Constant) and isinstance(node.value, (str, int, float, bool,
                                                                  type(None))):
        return node.value
    if isinstance(node, ast.Name) and node.id in _NAMES:
        return _NAMES[node.id]
    if isinstance(node, (ast.Tuple, ast.List)):
        items = [_eval(e, text) for e in node.elts]
        return tuple(items) if isinstance(node, ast.Tuple) else items
    if isinstance(node, ast.BoolOp):
        value = None
        for operand in node.values:
            value = _eval(operand, text)
            if isinstance(node.op, ast.And) != bool(value):
                return value
        return value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.Not, ast.USub, ast.UAdd)):
        value = _eval(node.operand, text)
        if isinstance(node.op, ast.Not):
            return not value
        return -value if isinstance(node.op, ast.USub) else +value
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        left, right = _eval(node.left, text), _eval(node.right, text)
        if isinstance(node.op, ast.Mult) and any(
                isinstance(s, (str, list, tuple)) and isinstance(n, int) and n * len(s) > MAX_TEXT
                for s, n in ((left, right), (right, left))):
            raise LaunchError(f'$(eval): a result longer than {MAX_TEXT} in {text!r}')
        return _BINARY[type(node.op)](left, right)
    if isinstance(node, ast.Compare) and all(type(op) in _COMPARE for op in node.ops):
        left = _eval(node.left, text)
        for op, comparator in zip(node.ops, node.comparators):
            right = _eval(comparator, text)
            if not _COMPARE[type(op)](left, right):
                return False
            left = right
        return True
    if isinstance(node, ast.IfExp):
        return _eval(node.body if _eval(node.test, text) else node.orelse, text)
    raise LaunchError(f"$(eval): '{ast.unparse(node)}' is not supported in {text!r}; "
                      f'supported: {EVAL_SUPPORTED}')


# -- the file ---------------------------------------------------------------------------------

@dataclass
class Element:
    """One tag of a launch file: its attributes, children and where it is."""

    tag: str
    attrs: dict
    line: int
    path: str
    children: list = field(default_factory=list)
    parsed: dict = field(default_factory=dict)    # attribute -> parts (substitutions)

    def where(self):
        """Return 'FILE:LINE: <tag>' for messages."""
        return f'{self.path}:{self.line}: <{self.tag}>'


@dataclass
class LaunchFile:
    """A loaded launch file: its root <launch> element."""

    path: str
    root: Element


def _read_tree(path):
    try:
        with open(path, 'rb') as handle:
            data = handle.read()
    except OSError as error:
        raise LaunchError(f'cannot read the launch file {path}: {error.strerror}') from None
    parser = expat.ParserCreate()
    stack, roots = [], []

    def start(tag, attrs):
        element = Element(tag, dict(attrs), parser.CurrentLineNumber, path)
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(tag):
        stack.pop()

    parser.StartElementHandler, parser.EndElementHandler = start, end
    try:
        parser.Parse(data, True)
    except expat.ExpatError as error:
        raise LaunchError(f'{path}:{error.lineno}: not well-formed XML: '
                          f'{expat.ErrorString(error.code)}') from None
    return roots[0]


# Attributes read as plain text (upstream does not substitute them).
LITERAL = {'arg': ('name', 'description'), 'choice': ('value',), 'launch': ('version',
                                                                            'deprecated'),
           'node': ('on_exit', 'sigterm_timeout', 'sigkill_timeout'), 'group': ('scoped',)}


def _check(element, allowed):
    attributes, children = allowed
    for name in element.attrs:
        if name not in attributes:
            raise LaunchError(f"{element.where()}: unknown attribute '{name}'; supported: "
                              f"{', '.join(attributes) or 'none'}")
    for name in REQUIRED.get(element.tag, ()) if allowed is not INCLUDE_ARG else ('name',
                                                                                  'value'):
        if name not in element.attrs:
            raise LaunchError(f"{element.where()}: the attribute '{name}' is missing")
    if 'if' in element.attrs and 'unless' in element.attrs:
        raise LaunchError(f"{element.where()}: 'if' and 'unless' cannot be used together")
    for child in element.children:
        if child.tag not in children:
            raise LaunchError(f'{child.where()}: unknown tag in <{element.tag}>; supported '
                              f"there: {', '.join(children) or 'none'} (this ros2 launch "
                              'reads a subset of the launch XML format: docs/launch.md)')
        _check(child, INCLUDE_ARG if (element.tag, child.tag) == ('include', 'arg')
               else SUPPORTED[child.tag])
    literal = LITERAL.get(element.tag, ()) if allowed is not INCLUDE_ARG else ()
    for name, value in element.attrs.items():
        if name in literal:
            continue
        try:
            element.parsed[name] = parse_substitutions(value)
        except LaunchError as error:
            raise LaunchError(f"{element.where()}: attribute '{name}': {error}") from None
    _check_values(element)


def _check_values(element):
    attrs = element.attrs
    if element.tag == 'node':
        if attrs.get('on_exit', 'shutdown') != 'shutdown':
            raise LaunchError(f"{element.where()}: on_exit is '{attrs['on_exit']}'; supported: "
                              "'shutdown' (as upstream)")
        for name in ('sigterm_timeout', 'sigkill_timeout'):
            if name in attrs:
                try:
                    if float(attrs[name]) < 0:
                        raise ValueError()
                except ValueError:
                    raise LaunchError(f"{element.where()}: {name} is '{attrs[name]}'; "
                                      'expected seconds >= 0') from None
    elif element.tag == 'param':
        if ('name' in attrs) == ('from' in attrs):
            raise LaunchError(f"{element.where()}: give either 'name' (with 'value') or "
                              "'from' (a parameters file)")
        if 'name' in attrs and 'value' not in attrs:
            raise LaunchError(f"{element.where()}: the attribute 'value' is missing "
                              '(nested parameters are not supported)')
        if 'from' in attrs and 'value' in attrs:
            raise LaunchError(f"{element.where()}: 'value' goes with 'name', not 'from'")
    elif element.tag == 'group' and 'scoped' in attrs:
        if _boolean(attrs['scoped']) is None:
            raise LaunchError(f"{element.where()}: scoped is '{attrs['scoped']}'; expected "
                              'true or false')
    elif element.tag == 'arg':
        choices = [c.attrs['value'] for c in element.children]
        default = attrs.get('default')
        if choices and default is not None and '$(' not in default and default not in choices:
            raise LaunchError(f"{element.where()}: the default '{default}' is not one of its "
                              f'choices {choices}')


def _boolean(text):
    value = text.strip().lower()
    return True if value in ('true', '1') else False if value in ('false', '0') else None


def load(path):
    """Return the LaunchFile at path, checked; LaunchError naming the file and what is wrong."""
    path = os.path.abspath(path)
    root = _read_tree(path)
    if root.tag != 'launch':
        raise LaunchError(f'{root.where()}: the root tag must be <launch> (this is a launch '
                          'XML file?)')
    _check(root, SUPPORTED['launch'])
    return LaunchFile(path, root)


# -- arguments --------------------------------------------------------------------------------

@dataclass
class Argument:
    """A declared launch argument, as `--show-args` lists it."""

    name: str
    description: str
    default: tuple = None          # parts, or None when required
    choices: list = None
    conditional: bool = False      # inside an if/unless (upstream's '*')


def _unescape(text):
    # What upstream does to the attributes it does not substitute: a backslash escapes.
    return re.sub(r'\\(.)', r'\1', text) if text is not None else None


def _argument_of(element, conditional):
    choices = [_unescape(c.attrs['value']) for c in element.children] or None
    description = _unescape(element.attrs.get('description'))
    if description is None:
        description = 'no description given' if choices is None else f'One of: {choices}'
    elif choices is not None:
        description += ('' if description.endswith('.') else '.') + \
            f' Valid choices are: {choices}'
    return Argument(_unescape(element.attrs['name']), description, element.parsed.get('default'),
                    choices, conditional)


def declared_arguments(launch_file):
    """Return the Arguments the file declares (nested groups included), in order."""
    out = []

    def walk(element, conditional):
        for child in element.children:
            inner = conditional or any(c in child.attrs for c in CONDITIONS)
            if child.tag == 'arg':
                out.append(_argument_of(child, inner))
            elif child.tag == 'group':
                walk(child, inner)
    walk(launch_file.root, False)
    return out


def parse_arguments(items):
    """Return {name: value} of 'name:=value' items (the last wins); LaunchError if malformed."""
    out = {}
    for item in items:
        count = item.count(':=')
        if count == 0 or item.startswith(':=') or (count == 1 and item.endswith(':=')):
            raise LaunchError(f"malformed launch argument '{item}', expected format "
                              "'<name>:=<value>'")
        name, value = item.split(':=', 1)
        out[name] = value
    return out


# -- evaluation -------------------------------------------------------------------------------

@dataclass
class Process:
    """One node to start: its command line, less the parameter files it needs written."""

    label: str                     # upstream's process name, before its '-N'
    executable: str                # the full path
    arguments: list                # after the executable, before the ROS arguments
    ros_arguments: list            # the node's ros_args (after their own --ros-args)
    node_name: str = ''
    namespace: str = ''
    parameters: list = field(default_factory=list)   # a file path (str) or {name: value}
    remappings: list = field(default_factory=list)   # (from, to)
    env: dict = field(default_factory=dict)          # added to the launch's environment
    cwd: str = None
    output: str = 'log'
    on_exit_shutdown: bool = False
    sigterm_timeout: float = DEFAULT_TIMEOUT_S
    sigkill_timeout: float = DEFAULT_TIMEOUT_S
    where: str = ''

    def command(self, parameter_files):
        """Return argv, given the paths the {name: value} parameters were written to."""
        files = iter(parameter_files)
        cmd = [self.executable, *self.arguments]
        if self.ros_arguments:
            cmd += ['--ros-args', *self.ros_arguments]
        cmd.append('--ros-args')
        if self.node_name:
            cmd += ['-r', f'__node:={self.node_name}']
        if self.namespace:
            cmd += ['-r', f'__ns:={self.namespace}']
        for item in self.parameters:
            cmd += ['--params-file', item if isinstance(item, str) else next(files)]
        for source, target in self.remappings:
            cmd += ['-r', f'{source}:={target}']
        return cmd


@dataclass
class Launch:
    """What a launch file gives for some arguments: processes in start order, and notes."""

    processes: list
    declared: list                 # argument names declared by every file that was read
    configurations: dict           # the launch configurations at the end (top scope)


def parameter_value(text, name, where):
    """Return a parameter's value from its text with YAML's rules, as launch_ros does."""
    if text == '':
        return ''
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        return text
    if isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, list) and value and all(type(v) is type(value[0]) for v in value) \
            and type(value[0]) in (bool, int, float, str):
        return value
    raise LaunchError(f"{where}: parameter '{name}' is {text!r}; expected a bool, an integer, "
                      'a float, a string or a non-empty list of one of them')


class _Evaluator:

    def __init__(self, packages, environ, given):
        self.packages, self.environ = packages, environ
        self.processes, self.declared = [], []
        self.configurations = dict(given)

    def run(self, launch_file, depth=0):
        self._actions(launch_file.root, launch_file.path, depth)

    def _context(self, path):
        return Context(self.configurations, self.environ, self.packages, path)

    def _text(self, element, name, default=None):
        if name not in element.attrs:
            return default
        if name not in element.parsed:
            return element.attrs[name]
        try:
            return self._context(element.path).perform(element.parsed[name])
        except LaunchError as error:
            raise LaunchError(f"{element.where()}: attribute '{name}': {error}") from None

    def _enabled(self, element):
        for name, wanted in (('if', True), ('unless', False)):
            if name in element.attrs:
                text = self._text(element, name)
                value = _boolean(text)
                if value is None:
                    raise LaunchError(f"{element.where()}: {name}='{element.attrs[name]}' "
                                      f"gives '{text}'; expected true, false, 1 or 0")
                return value == wanted
        return True

    def _actions(self, element, path, depth):
        for child in element.children:
            if not self._enabled(child):
                continue
            getattr(self, '_' + child.tag)(child, path, depth)

    def _arg(self, element, path, depth):
        argument = _argument_of(element, False)
        self.declared.append(argument.name)
        if argument.name not in self.configurations:
            if argument.default is None:
                raise LaunchError(f'{element.where()}: required launch argument '
                                  f"'{argument.name}' was not provided (description: "
                                  f"'{argument.description}'); pass {argument.name}:=VALUE")
            self.configurations[argument.name] = self._text(element, 'default')
        value = self.configurations[argument.name]
        if argument.choices is not None and value not in argument.choices:
            raise LaunchError(f"argument '{argument.name}' provided value '{value}' is not "
                              f'valid. Valid options are: {argument.choices}')

    def _let(self, element, path, depth):
        self.configurations[self._text(element, 'name')] = self._text(element, 'value')

    def _group(self, element, path, depth):
        scoped = _boolean(element.attrs.get('scoped', 'true'))
        saved = dict(self.configurations)
        self._actions(element, path, depth)
        if scoped:
            self.configurations = saved

    def _include(self, element, path, depth):
        target = self._text(element, 'file')
        if depth >= MAX_INCLUDE_DEPTH:
            raise LaunchError(f'{element.where()}: includes nest deeper than '
                              f'{MAX_INCLUDE_DEPTH} (does a file include itself?)')
        if not target.endswith('.xml'):
            raise LaunchError(f"{element.where()}: '{target}' is not an XML launch file; this "
                              'ros2 launch reads launch XML only')
        values = [(self._text(a, 'name'), self._text(a, 'value')) for a in element.children]
        included = load(target)
        # As upstream: the arguments become launch configurations of the including scope.
        self.configurations.update(values)
        self._actions(included.root, included.path, depth + 1)

    def _node(self, element, path, depth):
        def text(name, default=None):
            return self._text(element, name, default)
        executable = text('exec')
        package = text('pkg')
        if package is not None:
            executable = self.packages.executable(package, executable)
        label = text('exec_name') or os.path.basename(executable)
        output = text('output', 'log')
        if output not in OUTPUTS:
            raise LaunchError(f"{element.where()}: output is '{output}'; supported: "
                              f"{', '.join(OUTPUTS)}")
        namespace = text('namespace', '')
        if namespace and not namespace.startswith('/'):
            namespace = '/' + namespace
        process = Process(
            label=label, executable=executable,
            arguments=self._cmdline(element, 'args'),
            ros_arguments=self._cmdline(element, 'ros_args'),
            node_name=text('name', ''), namespace=namespace,
            cwd=text('cwd'), output=output,
            on_exit_shutdown='on_exit' in element.attrs,
            sigterm_timeout=self._timeout(element, 'sigterm_timeout'),
            sigkill_timeout=self._timeout(element, 'sigkill_timeout'),
            where=element.where())
        for child in element.children:
            if child.tag == 'param' and 'from' in child.attrs:
                process.parameters.append(self._text(child, 'from'))
            elif child.tag == 'param':
                name = self._text(child, 'name')
                value = parameter_value(self._text(child, 'value'), name, child.where())
                if not process.parameters or isinstance(process.parameters[-1], str):
                    process.parameters.append({})
                process.parameters[-1][name] = value
            elif child.tag == 'remap':
                process.remappings.append((self._text(child, 'from'), self._text(child, 'to')))
            else:
                process.env[self._text(child, 'name')] = self._text(child, 'value')
        self.processes.append(process)

    def _timeout(self, element, name):
        text = element.attrs.get(name, self.configurations.get(name))
        if text is None:
            return DEFAULT_TIMEOUT_S
        try:
            value = float(text)
        except ValueError:
            value = -1.0
        if value < 0:
            raise LaunchError(f"{element.where()}: {name} is '{text}'; expected seconds >= 0")
        return value

    def _cmdline(self, element, name):
        """Split a command-line attribute as upstream: text by shlex, substitutions whole."""
        if name not in element.parsed:
            return []
        context = self._context(element.path)
        out, arg = [], []

        def close():
            # (upstream would also pass an empty argument here: ' $(var x)' gives '' first)
            if arg:
                out.append(''.join(arg))
                arg.clear()
        try:
            for part in element.parsed[name]:
                if not isinstance(part, str):
                    arg.append(context.perform((part,)))
                    continue
                tokens = shlex.split(part)
                if not tokens:
                    close()
                    continue
                if part[0].isspace():
                    close()
                arg.append(tokens[0])
                if len(tokens) > 1:
                    close()
                    out.extend(tokens[1:-1])
                    arg.append(tokens[-1])
                if part[-1].isspace():
                    close()
        except (LaunchError, ValueError) as error:
            raise LaunchError(f"{element.where()}: attribute '{name}': {error}") from None
        close()
        return out


def evaluate(launch_file, arguments, packages, environ):
    """
    Return the Launch of a loaded file for {name: value} arguments.

    packages: an object with share(pkg), prefix(pkg) and executable(pkg, exe), each returning
    a path or raising LaunchError; environ: the environment $(env) reads.
    """
    evaluator = _Evaluator(packages, environ, arguments)
    evaluator.run(launch_file)
    return Launch(evaluator.processes, evaluator.declared, evaluator.configurations)
