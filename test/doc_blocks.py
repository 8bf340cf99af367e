# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The shell commands of README.md and docs/*.md, as a reader would type them.

A command is a line of a ```bash block, with its backslash continuations joined and its
trailing comment (two spaces or more, then `#`) dropped; comment-only lines are not commands.
A shell loop (`for ...; do` up to `done`) is one command. test_doc_commands.py holds every one
to a test that runs it or a reason why none can.
"""

import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]
BLOCK = re.compile(r'^```bash\n(.*?)^```', re.S | re.M)


def doc_files(root=ROOT):
    """README.md and every docs/*.md page."""
    return [root / 'README.md'] + sorted((root / 'docs').glob('*.md'))


def _strip_comment(line):
    # A trailing comment is set off by spaces; a `#` inside a word or quotes stays.
    return re.split(r'\s{2,}#|^#', line, maxsplit=1)[0].rstrip()


def commands(text):
    """Return the commands of every bash block of a Markdown text, in order."""
    out = []
    for block in BLOCK.findall(text):
        pending, loop = '', []
        for raw in block.splitlines():
            line = _strip_comment(raw)
            if not line.strip():
                continue
            if pending:
                line = pending + ' ' + line.strip()
                pending = ''
            if line.endswith('\\'):
                pending = line[:-1].rstrip()
                continue
            if loop or re.match(r'\s*(for|while)\b.*;\s*do\s*$', line):
                loop.append(line.strip())
                if line.strip() == 'done':
                    out.append('; '.join(loop).replace('do;', 'do'))
                    loop = []
                continue
            out.append(' '.join(line.split()))
    return out


def doc_commands(root=ROOT):
    """Return {(page relative to root, command)} for every page."""
    return {(str(path.relative_to(root)), command)
            for path in doc_files(root) for command in commands(path.read_text())}
