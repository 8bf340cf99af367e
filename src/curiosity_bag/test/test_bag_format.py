# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Bag format versions: older ones read and upgrade, newer and foreign ones are refused."""

import functools
import types

from curiosity_bag import synthetic
from curiosity_bag.bag_reader import RunBag
from curiosity_bag.bag_writer import BagWriter
from curiosity_bag.errors import BagError
from curiosity_bag.recorder_node import run_description
from curiosity_bag.recovery import reindex
from curiosity_bag.run_metadata import (decode_run_info, encode_run_info, FORMAT,
                                        FORMAT_VERSION)
from curiosity_bag.synthetic import write_run
from curiosity_bag.upgrade import main as upgrade_main, upgrade
from mcap.records import Chunk
from mcap.stream_reader import StreamReader
import pytest
import yaml


def _version_1(custom_data):
    """Return custom_data as format 1 wrote it: no messages_version."""
    old = dict(custom_data, bag_format='curiosity-cozmo-run/1')
    old.pop('messages_version')
    return old


def _custom_data(bag):
    document = yaml.safe_load((bag / 'metadata.yaml').read_text())
    return document['rosbag2_bagfile_information']['custom_data']


def test_the_current_format_round_trips():
    data = encode_run_info({'run_id': 'r', 'preset': 'experiment2', 'seed': 4,
                            'parameters': {'seed': 4}, 'messages_version': 2})
    assert data['bag_format'] == FORMAT == f'curiosity-cozmo-run/{FORMAT_VERSION}'
    info = decode_run_info(data)
    assert info['bag_format_version'] == FORMAT_VERSION and info['parameters'] == {'seed': 4}
    assert info['messages_version'] == '2'


def test_a_format_1_bag_reads_and_upgrades(tmp_path):
    bag = tmp_path / 'old'
    write_run(bag, 5, custom_data=_version_1(encode_run_info(
        {'run_id': 'old', 'preset': 'experiment2', 'seed': 2})))
    run = RunBag(bag)
    assert run.info['bag_format_version'] == 1 and run.info['messages_version'] == '1'
    assert len(run.turns()) == 5
    line = upgrade(bag)
    assert f'bag format 1 -> {FORMAT_VERSION}' in line and (bag / 'metadata.yaml.v1').is_file()
    assert _custom_data(bag)['bag_format'] == FORMAT
    assert _custom_data(bag)['messages_version'] == '1' and _custom_data(bag)['seed'] == '2'
    assert RunBag(bag).info['bag_format_version'] == FORMAT_VERSION
    assert len(RunBag(bag).turns()) == 5
    assert 'nothing to do' in upgrade(bag)


def test_a_bag_of_uncompressed_chunks_reads_and_reindexes_as_before(tmp_path, monkeypatch):
    # Chunk compression is the storage's, not the layout's: bags recorded before zstd chunks
    # (one uncompressed chunk a message) keep their format version and read as they did.
    monkeypatch.setattr(synthetic, 'BagWriter', functools.partial(BagWriter, compression=''))
    bag = tmp_path / 'plain'
    write_run(bag, 12, split_turns=5, close=False)
    assert 'rebuilt from 3 files' in reindex(bag)[-1]
    assert [t.index for t in RunBag(bag).turns()] == list(range(12))
    for path in bag.glob('*.mcap'):
        with open(path, 'rb') as handle:
            assert {r.compression for r in StreamReader(handle, emit_chunks=True).records
                    if isinstance(r, Chunk)} == {''}, path


def test_a_newer_format_is_refused_with_a_message(tmp_path):
    bag = tmp_path / 'new'
    write_run(bag, 2, custom_data=dict(encode_run_info({'run_id': 'new'}),
                                       bag_format=f'curiosity-cozmo-run/{FORMAT_VERSION + 1}'))
    with pytest.raises(BagError, match=f'bag format {FORMAT_VERSION + 1}, newer than this'):
        RunBag(bag)
    with pytest.raises(BagError, match='newer'):
        upgrade(bag)


def test_another_projects_bag_is_not_a_run_bag(tmp_path, capsys):
    bag = tmp_path / 'other'
    write_run(bag, 2, custom_data={'owner': 'someone else'})
    with pytest.raises(BagError, match='not a Curious Cozmo run bag'):
        RunBag(bag)
    assert upgrade_main([str(bag), str(tmp_path / 'missing')]) == 1
    err = capsys.readouterr().err
    assert 'not a Curious Cozmo run bag' in err and 'missing' in err and 'Traceback' not in err


def test_the_run_description_comes_from_run_info():
    stamp = types.SimpleNamespace(sec=1797480000, nanosec=0)
    run = types.SimpleNamespace(
        run_id='20261217T000000Z_experiment1_s7', preset='experiment1', seed=7,
        turns_requested=15, parameters_json='{"seed": 7, "k": 10}', parent_run_id='',
        parent_path='', messages_version=2, header=types.SimpleNamespace(stamp=stamp))
    info = run_description(run, {'bag_root': 'bags'})
    assert (info['run_id'], info['preset'], info['seed']) == (run.run_id, 'experiment1', 7)
    assert info['parameters'] == {'seed': 7, 'k': 10} and info['turns_requested'] == 15
    assert info['started'].startswith('2026-12-17T') and info['recorder'] == {'bag_root': 'bags'}
    unknown = run_description(None, {})
    assert unknown['preset'] == 'unknown' and unknown['parameters'] == {}
