# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The layout file: the paper's arena by default; every error names the key and the line."""

import math

from cozmo_bridge.sim.layout import default_layout_path, LayoutError, load_layout, parse_layout
import pytest

GOOD = """\
arena:
  size_mm: [762, 508]
objects:
  - name: cat
    look: cat
    bearing_deg: 55
    distance_mm: 230
    size_mm: [80, 95]
"""


def test_default_layout_is_the_papers_arena():
    layout = load_layout()
    assert layout.source == str(default_layout_path())
    assert layout.arena.size_mm == (762.0, 508.0)
    assert layout.camera.horizontal_fov_deg == 56.5
    assert (layout.camera.width_px, layout.camera.height_px) == (320, 240)
    assert layout.robot.turn_drift_deg == 2.0
    cat, elephant = layout.object_named('toy_cat'), layout.object_named('elephant')
    assert math.degrees(math.atan2(cat.position_mm[1], cat.position_mm[0])) == pytest.approx(55)
    assert abs(math.degrees(math.atan2(elephant.position_mm[1], elephant.position_mm[0]))) \
        == pytest.approx(180)
    assert layout.marker_object() is elephant
    # Both face the robot at the centre unless told otherwise.
    assert cat.facing_deg == pytest.approx(55 - 180)


def test_good_layout_and_defaults():
    layout = parse_layout(GOOD, 'good.yaml')
    assert layout.objects[0].name == 'cat' and layout.objects[0].line == 4
    assert layout.noise.pixel_sigma == 4.0


@pytest.mark.parametrize('text,where,what', [
    (GOOD.replace('  size_mm: [762, 508]', '  size_mm: [762, 508]\n  colour: red'),
     'bad.yaml:3: arena.colour', 'unknown key'),
    (GOOD.replace('size_mm: [80, 95]', 'size_mm: [80, -5]'),
     'bad.yaml:8: objects[0].size_mm', 'outside [1.0, 2000.0]'),
    (GOOD.replace('size_mm: [80, 95]', 'size_mm: 80'),
     'bad.yaml:8: objects[0].size_mm', 'expected a list of 2 numbers'),
    (GOOD.replace('    look: cat\n', ''), 'bad.yaml:4: objects[0].look',
     'required key is missing'),
    (GOOD.replace('look: cat', 'look: dog'), 'bad.yaml:5: objects[0].look', "'dog' is not one"),
    (GOOD.replace('distance_mm: 230', 'distance_mm: 900'),
     'bad.yaml:6: objects[0].bearing_deg', 'lies outside the 762 x 508 mm arena'),
    (GOOD + '  - name: cat\n    look: cat\n    position_mm: [0, 100]\n    size_mm: [10, 10]\n',
     'bad.yaml:9: objects[1].name', "'cat' is used twice"),
    (GOOD.replace('    bearing_deg: 55\n', '    bearing_deg: 55\n    position_mm: [1, 2]\n'),
     'bad.yaml:7: objects[0].position_mm', 'exactly one of'),
    (GOOD.replace('size_mm: [762, 508]', 'size_mm: [762, 508'), 'bad.yaml:3:', 'not valid YAML'),
    (GOOD.replace('arena:', 'arena:\n  wall_height_mm: tall'),
     'bad.yaml:2: arena.wall_height_mm', "expected a number, got 'tall'"),
    (GOOD.replace('arena:\n', 'arena:\n  wall_height_mm: 10\n  wall_height_mm: 20\n'),
     'bad.yaml:3:', "duplicate key 'wall_height_mm'"),
    ('- 1\n- 2\n', 'bad.yaml:1: the layout', 'expected a mapping'),
    ('', 'bad.yaml:1:', 'the layout is empty'),
    ('camera:\n  horizontal_fov_deg: .nan\n', 'bad.yaml:2: camera.horizontal_fov_deg',
     'expected a number'),
    ('objects: {name: cat}\n', 'bad.yaml:1: objects', 'expected a list of objects'),
])
def test_malformed_layout_names_the_key_and_the_line(text, where, what):
    with pytest.raises(LayoutError) as caught:
        parse_layout(text, 'bad.yaml')
    message = str(caught.value)
    assert message.startswith(where), message
    assert what in message, message


def test_missing_file_is_a_layout_error(tmp_path):
    with pytest.raises(LayoutError, match='cannot read the layout'):
        load_layout(tmp_path / 'nope.yaml')
