# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Words: validation (an error changes nothing), inheritance through splits, the file."""

import json

from grounding.lexicon import Lexicon, LexiconError, MAX_WORD_LENGTH, validate_word
import pytest


@pytest.mark.parametrize('word,reason', [
    ('', 'word is empty'),
    ('   ', 'word is empty'),
    ('x' * (MAX_WORD_LENGTH + 1), 'word is 65 characters long; at most 64'),
    ('cat\nfish', "non-printable character '\\\\n'"),
    ('ca\x00t', 'non-printable character'),
    ('cat\x00', r"non-printable character '\\x00' \(NUL\) at position 3; a word is 1-64 "
     'printable characters'),
    ('cat\x1f', 'non-printable character'),    # str.strip() used to drop it silently
    ('\x85cat', 'non-printable character'),
    ('cat\x1b[0m', 'non-printable character'),
    ('\u200bcat', 'non-printable character'),
    (None, 'word must be a string, got NoneType'),
    (b'cat', 'word must be a string, got bytes'),
])
def test_bad_words_are_refused_with_their_fault(word, reason):
    with pytest.raises(LexiconError, match=reason):
        validate_word(word)


def test_good_words_are_kept_without_surrounding_space():
    assert validate_word('  toy cat ') == 'toy cat'
    assert validate_word('x' * MAX_WORD_LENGTH) == 'x' * MAX_WORD_LENGTH
    assert validate_word('éléphant') == 'éléphant'


def test_attach_checks_the_category_and_an_error_changes_nothing():
    lexicon = Lexicon({3: 'cat'})
    assert lexicon.attach('elephant', 4, known_categories=[3, 4]) == 'elephant'
    before = lexicon.words
    with pytest.raises(LexiconError,
                       match=r'unknown category id 9; the categories now are \[3, 4\]'):
        lexicon.attach('dog', 9, known_categories=[4, 3])
    with pytest.raises(LexiconError, match='word is empty'):
        lexicon.attach('', 3, known_categories=[3, 4])
    with pytest.raises(LexiconError, match='unknown category id'):
        lexicon.attach('dog', True, known_categories=[1])
    assert lexicon.words == before
    lexicon.attach('kitten', 3, known_categories=[3])
    assert lexicon.words == {3: 'kitten', 4: 'elephant'}


def test_a_split_category_lends_its_word_to_its_parts():
    lexicon = Lexicon({1: 'cat', 6: 'tail'})
    assert lexicon.word_for(6, ancestors=[1, 0]) == 'tail'
    assert lexicon.word_for(5, ancestors=[1, 0]) == 'cat'
    assert lexicon.word_for(2, ancestors=[0]) == ''


def test_json_and_yaml_files_round_trip(tmp_path):
    lexicon = Lexicon({3: 'cat', 12: 'toy elephant'})
    path = tmp_path / 'words.json'
    lexicon.save(path)
    assert Lexicon.load(path) == lexicon
    assert Lexicon.from_json(lexicon.to_json()) == lexicon
    assert json.loads(path.read_text())['words'][0] == {'category_id': 3, 'word': 'cat'}
    yaml_path = tmp_path / 'words.yaml'
    yaml_path.write_text('format: grounding-lexicon\nversion: 1\nwords:\n'
                         '  - {category_id: 3, word: cat}\n')
    assert Lexicon.load(yaml_path).words == {3: 'cat'}
    # No temporary file is left behind by the atomic save.
    assert sorted(p.name for p in tmp_path.iterdir()) == ['words.json', 'words.yaml']


@pytest.mark.parametrize('text,reason', [
    ('{', 'not valid JSON'),
    ('[]', 'not a lexicon'),
    ('{"format": "grounding-lexicon", "version": 2, "words": []}', 'version 2'),
    ('{"format": "grounding-lexicon", "version": 1, "words": {}}', "'words' must be a list"),
    ('{"format": "grounding-lexicon", "version": 1, "words": [{"category_id": 1}]}',
     'entry 0: expected keys'),
    ('{"format": "grounding-lexicon", "version": 1, "words": '
     '[{"category_id": -2, "word": "a"}]}', 'entry 0: category_id must be an integer >= 0'),
    ('{"format": "grounding-lexicon", "version": 1, "words": '
     '[{"category_id": 1, "word": ""}]}', 'entry 0: word is empty'),
])
def test_bad_lexicon_files_are_refused_naming_the_fault(tmp_path, text, reason):
    path = tmp_path / 'words.json'
    path.write_text(text)
    with pytest.raises(LexiconError, match=reason):
        Lexicon.load(path)


def test_a_missing_file_is_a_clear_error(tmp_path):
    with pytest.raises(LexiconError, match='cannot read lexicon file'):
        Lexicon.load(tmp_path / 'absent.json')
