# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The layout's promises: dependencies run one way, and every import is a declared dependency.

Read from the sources (package.xml and each module's imports, parsed), nothing started.
"""

import ast
import re

from conftest import ROOT

SRC = ROOT / 'src'
PACKAGES = sorted(p.name for p in SRC.iterdir() if (p / 'package.xml').is_file())
LEAVES = {'cozmo_bridge', 'perception', 'grounding'}     # they talk through messages only
# Above the graph: the runner, and the live view (which reads wac's lexicon JSON with its reader).
ABOVE = {'curiosity_bringup', 'curiosity_viz'}


def _depends(package):
    text = (SRC / package / 'package.xml').read_text()
    return {d for d in re.findall(r'<(?:exec_|build_)?depend>([^<]+)</', text)
            if d in PACKAGES}


def _imports(package):
    """Return {workspace package imported} of a package's modules (its tests left out)."""
    found = set()
    for path in (SRC / package / package).rglob('*.py'):
        for node in ast.walk(ast.parse(path.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module] if isinstance(node, ast.ImportFrom) and node.module
                     and not node.level else [])
            found |= {n.split('.')[0] for n in names} & set(PACKAGES)
    return found - {package}


def test_every_import_of_a_workspace_package_is_declared():
    for package in PACKAGES:
        if (SRC / package / package).is_dir():
            missing = _imports(package) - _depends(package)
            assert not missing, f'{package} imports {sorted(missing)} without declaring them'


def test_the_core_and_the_shared_package_depend_on_no_other_package():
    assert _depends('curiosity_common') <= {'curiosity_msgs'}
    assert _depends('curiosity_core') == {'curiosity_common'}
    assert 'rclpy' not in (SRC / 'curiosity_core' / 'package.xml').read_text()
    for path in (SRC / 'curiosity_core' / 'curiosity_core').rglob('*.py'):
        assert not re.search(r'^\s*(import|from) (rclpy|rosbags|mcap)\b', path.read_text(),
                             re.MULTILINE), path


def test_only_the_bringup_sits_on_the_leaf_packages():
    for package in PACKAGES:
        if package not in ABOVE:
            assert not _depends(package) & LEAVES, f'{package} depends on a leaf package'
    assert LEAVES <= _depends('curiosity_bringup')


def test_dependencies_form_no_cycle():
    order, seen = [], set()

    def visit(package, path):
        assert package not in path, ' -> '.join(path + [package])
        if package in seen:
            return
        for dependency in sorted(_depends(package)):
            visit(dependency, path + [package])
        seen.add(package)
        order.append(package)

    for package in PACKAGES:
        visit(package, [])
    assert set(order) == set(PACKAGES)


def test_no_file_cites_a_document_the_project_does_not_hold():
    cited = ('DESIGN' + '.md', '../' + 'shared')     # spelt apart, so this file is no match
    tracked = [p for p in ROOT.rglob('*') if p.is_file() and p.suffix in (
        '.py', '.md', '.xml', '.yaml', '.sh', '.toml', '.cfg', '.txt')
        and not {'.venv', '.git', 'build', 'install', 'log', 'bags'} & set(p.parts)]
    for path in tracked:
        text = path.read_text(errors='replace')
        assert not any(name in text for name in cited), path
