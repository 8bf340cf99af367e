# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The words a teacher attached to categories: validation, look-up, and a file that keeps them.

A category carries at most one word (attaching again replaces it); several categories may carry
the same word. When a labelled category later splits, its word is not lost: a category without
a word of its own answers with the word of its nearest labelled ancestor region (the children
of a split are parts of what the teacher named). Every change is validated first: an error
changes nothing.

File format (JSON; YAML with the same keys loads too)::

    {"format": "grounding-lexicon", "version": 1,
     "words": [{"category_id": 3, "word": "cat"}, ...]}
"""

import json
import os
import pathlib
import tempfile

import yaml

MAX_WORD_LENGTH = 64
FORMAT = 'grounding-lexicon'
VERSION = 1


class LexiconError(ValueError):
    """A word or a lexicon file was refused; the message says why."""


def validate_word(word):
    """Return the word without surrounding white space, or raise LexiconError saying why."""
    if not isinstance(word, str):
        raise LexiconError(f'word must be a string, got {type(word).__name__}')
    # Checked before stripping: str.strip() would silently drop control characters such as
    # '\x1f' or '\x85' at either end.
    bad = next((n for n, ch in enumerate(word) if not ch.isprintable()), None)
    if bad is not None:
        name = ' (NUL)' if word[bad] == '\x00' else ''
        raise LexiconError(f'word holds a non-printable character {word[bad]!r}{name} at '
                           f'position {bad}; a word is 1-{MAX_WORD_LENGTH} printable characters')
    word = word.strip()
    if not word:
        raise LexiconError('word is empty')
    if len(word) > MAX_WORD_LENGTH:
        raise LexiconError(f'word is {len(word)} characters long; at most {MAX_WORD_LENGTH}')
    return word


def _category_id(value, where='category id'):
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise LexiconError(f'{where} must be an integer >= 0, got {value!r}')
    return value


class Lexicon:
    """Words by category id."""

    def __init__(self, words=None):
        """Start from {category id: word} (validated), or empty."""
        self._words = {}
        for category_id, word in (words or {}).items():
            self._words[_category_id(category_id)] = validate_word(word)

    def __len__(self):
        """Return the number of labelled categories."""
        return len(self._words)

    def __eq__(self, other):
        """Return True when both hold the same words."""
        return isinstance(other, Lexicon) and self._words == other._words

    @property
    def words(self):
        """Return a copy of {category id: word}."""
        return dict(self._words)

    def attach(self, word, category_id, known_categories):
        """
        Attach word to category_id, one of known_categories; return the cleaned word.

        Raises LexiconError (and changes nothing) for a bad word or an unknown category.
        """
        word = validate_word(word)
        known = sorted(int(c) for c in known_categories)
        if isinstance(category_id, bool) or not isinstance(category_id, int) \
                or category_id not in known:
            raise LexiconError(f'unknown category id {category_id!r}; the categories now are '
                               f'{known}')
        self._words[category_id] = word
        return word

    def word_for(self, category_id, ancestors=()):
        """Return the category's word, else its nearest labelled ancestor's, else ''."""
        for node in (category_id, *ancestors):
            if node in self._words:
                return self._words[node]
        return ''

    def to_dict(self):
        """Return the file's content as a dict."""
        return {'format': FORMAT, 'version': VERSION,
                'words': [{'category_id': c, 'word': w} for c, w in sorted(self._words.items())]}

    def to_json(self):
        """Return the lexicon as one line of JSON."""
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_dict(cls, data):
        """Build from a dict in the file format; raise LexiconError naming what is wrong."""
        if not isinstance(data, dict) or data.get('format') != FORMAT:
            raise LexiconError(f"not a lexicon: expected a mapping with format '{FORMAT}'")
        if data.get('version') != VERSION:
            raise LexiconError(f"lexicon version {data.get('version')!r}; this reads {VERSION}")
        entries = data.get('words')
        if not isinstance(entries, list):
            raise LexiconError("lexicon 'words' must be a list")
        words = {}
        for n, entry in enumerate(entries):
            if not isinstance(entry, dict) or set(entry) != {'category_id', 'word'}:
                raise LexiconError(f'lexicon entry {n}: expected keys category_id and word')
            category_id = _category_id(entry['category_id'], f'lexicon entry {n}: category_id')
            try:
                words[category_id] = validate_word(entry['word'])
            except LexiconError as error:
                raise LexiconError(f'lexicon entry {n}: {error}') from None
        return cls(words)

    @classmethod
    def from_json(cls, text):
        """Build from JSON text."""
        try:
            return cls.from_dict(json.loads(text))
        except json.JSONDecodeError as error:
            raise LexiconError(f'lexicon is not valid JSON: {error}') from None

    @classmethod
    def load(cls, path):
        """Read a lexicon file (.json, or .yaml / .yml); raise LexiconError when unreadable."""
        path = pathlib.Path(path)
        try:
            text = path.read_text(encoding='utf-8')
        except (OSError, UnicodeDecodeError) as error:
            raise LexiconError(f'cannot read lexicon file {path}: {error}') from None
        if path.suffix in ('.yaml', '.yml'):
            try:
                return cls.from_dict(yaml.safe_load(text))
            except yaml.YAMLError as error:
                raise LexiconError(f'lexicon file {path} is not valid YAML: {error}') from None
        try:
            return cls.from_json(text)
        except LexiconError as error:
            raise LexiconError(f'lexicon file {path}: {error}') from None

    def save(self, path):
        """Write the lexicon as JSON, atomically (a crash never leaves half a file)."""
        path = pathlib.Path(path)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix='.tmp')
        try:
            with os.fdopen(fd, 'w', encoding='utf-8') as out:
                json.dump(self.to_dict(), out, indent=2, sort_keys=True)
                out.write('\n')
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise
