# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 run grounding evaluate [BAG]` and `ros2 run grounding categories [BAG]`: for a terminal.

With a BAG (a run's bag folder) both work offline, from the bag alone (grounding.bag_input; no
ROS graph): `evaluate` computes the WAC evaluation with the parameters of the evaluation the run
recorded (else wac's defaults), `--set NAME=VALUE` past them; `categories` lists the categories
of the run's end. Without a BAG they ask the running wac node (/grounding/evaluate,
/grounding/categories) and print its answer as lines. What was loaded goes to stderr, the
Markdown to stdout. Exit codes: 0 done, 1 no answer or a refused evaluation, 2 bad arguments or
an unreadable bag.
"""

import argparse
import json
import os
import sys

import yaml

SERVICE_TIMEOUT_S = 10.0
ANSWER_TIMEOUT_S = 120.0


class Failed(Exception):
    """The command failed; the message says why, the code is the exit code."""

    def __init__(self, message, code=1):
        super().__init__(message)
        self.code = code


def parse_sets(items):
    """Return {name: value} of NAME=VALUE items (YAML scalars or lists); Failed(2) if bad."""
    from .grounder import GroundingParameters
    from .options import check_value
    out = {}
    defaults = GroundingParameters()
    for item in items:
        name, sep, text = item.partition('=')
        if not sep or not name:
            raise Failed(f"--set '{item}': expected NAME=VALUE", 2)
        try:
            value = yaml.safe_load(text) if text else ''
        except yaml.YAMLError:
            value = text
        if isinstance(getattr(defaults, name, None), float) and isinstance(value, str):
            try:                      # YAML 1.1 reads 1e-3 as text
                value = float(value)
            except ValueError:
                pass
        try:
            out[name] = check_value(name, value)
        except ValueError as error:
            raise Failed(f'--set {item}: {error}', 2) from None
    return out


def offline_grounder(bag, sets=None, recorded_parameters=True):
    """Return (Grounder fed from bag, BagInput, {name: (value, source)}); Failed(2) if bad."""
    from curiosity_bag.errors import BagError
    from .bag_input import load_bag
    from .grounder import Grounder
    from .options import from_evaluation, grounding_parameters
    grounder = Grounder()
    try:
        loaded = load_bag(bag, grounder)
    except (BagError, ValueError) as error:
        raise Failed(str(error), 2) from None
    values, sources = {}, {}
    if recorded_parameters and isinstance(loaded.evaluation, dict):
        recorded = from_evaluation(loaded.evaluation)
        values.update(recorded)
        sources.update(dict.fromkeys(recorded, 'recorded'))
    values.update(sets or {})
    sources.update(dict.fromkeys(sets or {}, '--set'))
    try:
        grounder.parameters = grounding_parameters(values)
    except ValueError as error:
        raise Failed(f'{bag}: the recorded evaluation: {error}', 2) from None
    if loaded.lexicon is not None:
        grounder.lexicon = loaded.lexicon
    return grounder, loaded, sources


def describe(parameters, sources):
    """Return the parameters in one line, saying where they came from."""
    from dataclasses import asdict
    if any(source == 'recorded' for source in sources.values()):
        origin = "(the run's recorded evaluation's"
    else:
        origin = "(wac's defaults"
    given = sorted(n for n, source in sources.items() if source == '--set')
    origin += (f"; --set {', '.join(given)})" if given else ')')
    shown = []
    for name, value in asdict(parameters).items():
        if isinstance(value, (list, tuple)):
            value = '[' + ', '.join(f'{v:g}' for v in value) + ']'
        shown.append(f'{name} {value}')
    return f"{origin}: {', '.join(shown)}"


def _say(text):
    print(text, file=sys.stderr, flush=True)


def _call(service, timeout):
    """Call a std_srvs/Trigger service of the running graph; return its message or Failed."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from std_srvs.srv import Trigger
    rclpy.init()
    try:
        node = rclpy.create_node(f'grounding_cli_{os.getpid()}', enable_rosout=False)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        client = node.create_client(Trigger, service)
        if not client.wait_for_service(timeout_sec=timeout):
            domain = os.environ.get('ROS_DOMAIN_ID', '0')
            raise Failed(f'no node serves {service} on ROS_DOMAIN_ID {domain} within '
                         f'{timeout:g} s: start `ros2 run grounding wac` (in a shell with the '
                         "same ROS_DOMAIN_ID), or give a run's bag: BAG")
        future = client.call_async(Trigger.Request())
        executor.spin_until_future_complete(future, timeout_sec=ANSWER_TIMEOUT_S)
        if not future.done():
            raise Failed(f'{service} gave no answer within {ANSWER_TIMEOUT_S:g} s')
        answer = future.result()
        if not answer.success:
            raise Failed(f'{service}: {answer.message}')
        return answer.message
    finally:
        rclpy.try_shutdown()


def _parser(prog, what):
    parser = argparse.ArgumentParser(prog=prog, description=what)
    parser.add_argument('bag', nargs='?', default='',
                        help="a run's bag folder (bags/<run-id>): computed from it, offline; "
                        'without: asked of the running wac node')
    parser.add_argument('--timeout', type=float, default=SERVICE_TIMEOUT_S,
                        help='seconds to wait for the wac node (without BAG; default '
                        f'{SERVICE_TIMEOUT_S:g})')
    return parser


def _run(body):
    try:
        text = body()
    except Failed as error:
        print(f'{sys.argv[0].rsplit("/", 1)[-1]}: {error}', file=sys.stderr)
        return error.code
    except KeyboardInterrupt:
        return 130
    sys.stdout.write(text if text.endswith('\n') else text + '\n')
    return 0


def evaluate_main(argv=None):
    """Print the WAC evaluation: of a bag, offline, or of the running wac node."""
    parser = _parser('evaluate', "The WAC evaluation as Markdown: of a run's bag (offline) or "
                     'of the running wac node.')
    parser.add_argument('--set', action='append', default=[], metavar='NAME=VALUE',
                        help="a wac parameter (BAG only), past the recorded evaluation's, e.g. "
                        'seed=3 or scale_features=true (repeatable)')
    parser.add_argument('--defaults', action='store_true',
                        help="BAG only: wac's default parameters, not the recorded evaluation's")
    parser.add_argument('--json', action='store_true',
                        help='BAG only: the evaluation as JSON (as on /grounding/evaluation)')
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)

    def body():
        if not args.bag:
            if args.set or args.json or args.defaults:
                raise Failed('--set, --defaults and --json need a BAG: the running wac uses its '
                             'own parameters (ros2 param set /wac NAME VALUE)', 2)
            from curiosity_common.topics import EVALUATE_SERVICE
            return _call(EVALUATE_SERVICE, args.timeout)
        from .report import render_markdown
        grounder, loaded, sources = offline_grounder(args.bag, parse_sets(args.set),
                                                     not args.defaults)
        _say(f'evaluate: {loaded.summary()}')
        for note in loaded.notes:
            _say(f'evaluate: note: {note}')
        _say('evaluate: WAC parameters ' + describe(grounder.parameters, sources))
        try:
            result = grounder.evaluate()
        except ValueError as error:
            raise Failed(f'{args.bag}: {error}') from None
        if args.json:
            data = result.to_dict()
            data['markdown'] = render_markdown(result)
            return json.dumps(data, sort_keys=True, indent=1)
        return render_markdown(result)
    return _run(body)


def categories_main(argv=None):
    """Print the categories (id, word, region, exemplars, object): of a bag or of the wac node."""
    parser = _parser('categories', "The categories of a run, to teach words: of a run's bag "
                     '(offline) or of the running wac node.')
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)

    def body():
        if not args.bag:
            from curiosity_common.topics import CATEGORIES_SERVICE
            return _call(CATEGORIES_SERVICE, args.timeout)
        from .categories import category_rows, render_categories
        grounder, loaded, _ = offline_grounder(args.bag)
        _say(f'categories: {loaded.summary()}')
        tree = grounder.tree
        return render_categories(category_rows(grounder),
                                 None if tree is None else tree.turn_index, f'run {loaded.run_id}')
    return _run(body)


if __name__ == '__main__':
    sys.exit(evaluate_main())
