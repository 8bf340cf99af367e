# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import pathlib

import pytest

# ament_copyright is not on PyPI; this checks the same promise: every source file of the
# package opens with the project's copyright and SPDX licence line.
HEADER = '# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0'
PACKAGE = pathlib.Path(__file__).resolve().parents[1]


@pytest.mark.copyright
@pytest.mark.linter
def test_copyright():
    missing = [str(p.relative_to(PACKAGE)) for p in sorted(PACKAGE.rglob('*.py'))
               if 'build' not in p.parts and not p.read_text().startswith(HEADER)]
    assert not missing, 'Files without the copyright line: ' + ', '.join(missing)
