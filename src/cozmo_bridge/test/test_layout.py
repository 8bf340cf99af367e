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


IMAGE = """\
objects:
  - name: photo
    look: image
    image: {image}
    position_mm: [200, 0]
    size_mm: [90, 70]
"""


@pytest.mark.parametrize('content', [None, b'', b'not an image'])
def test_image_that_cannot_be_loaded_is_refused_at_load_time(tmp_path, content):
    image = tmp_path / 'photo.png'
    if content is not None:
        image.write_bytes(content)
    with pytest.raises(LayoutError) as caught:
        parse_layout(IMAGE.format(image=image), 'bad.yaml')
    message = str(caught.value)
    assert message.startswith('bad.yaml:4: objects[0].image: cannot read the image '
                              f'{image}'), message
    assert '\n' not in message


def test_image_of_a_missing_package_is_refused_at_load_time():
    with pytest.raises(LayoutError, match=r'^bad\.yaml:4: objects\[0\]\.image: .*no installed '
                                          r"package 'no_such_package_xyz'"):
        parse_layout(IMAGE.format(image='"no_such_package_xyz:images/a.jpg"'), 'bad.yaml')


def test_relative_image_is_read_from_base_dir(tmp_path):
    import cv2
    import numpy as np
    cv2.imwrite(str(tmp_path / 'photo.png'), np.full((20, 30, 3), 128, np.uint8))
    layout = parse_layout(IMAGE.format(image='photo.png'), 'good.yaml', base_dir=tmp_path)
    assert layout.objects[0].image == 'photo.png'


@pytest.mark.parametrize('where,size,facing,what', [
    ('bearing_deg: 0\n    distance_mm: 0', '[80, 95]', None, 'comes 0 mm from'),
    ('bearing_deg: 55\n    distance_mm: 20', '[80, 95]', None, 'comes 20 mm from'),
    ('position_mm: [29, 0]', '[10, 10]', None, 'comes 29 mm from'),
    # Edge-on to the centre: its position is 160 mm away, its near end 160 - 150 = 10 mm.
    ('position_mm: [160, 0]', '[300, 95]', 90, 'comes 10 mm from'),
])
def test_object_inside_the_robots_footprint_is_refused(where, size, facing, what):
    text = (GOOD.replace('bearing_deg: 55\n    distance_mm: 230', where)
            .replace('size_mm: [80, 95]', f'size_mm: {size}'))
    if facing is not None:
        text += f'    facing_deg: {facing}\n'
    with pytest.raises(LayoutError) as caught:
        parse_layout(text, 'bad.yaml')
    message = str(caught.value)
    assert message.startswith('bad.yaml:6: objects[0].'), message
    assert what in message and "the robot's start" in message and '30 mm' in message, message


@pytest.mark.parametrize('where,size,facing', [
    ('position_mm: [30, 0]', '[80, 95]', None),         # facing the robot, just clear of it
    ('position_mm: [10, 60]', '[400, 100]', -90),       # a long one beside it (test_camera)
    ('position_mm: [190, 0]', '[300, 95]', 90),         # edge-on, its near end 40 mm away
])
def test_object_just_clear_of_the_robot_is_accepted(where, size, facing):
    text = (GOOD.replace('bearing_deg: 55\n    distance_mm: 230', where)
            .replace('size_mm: [80, 95]', f'size_mm: {size}'))
    if facing is not None:
        text += f'    facing_deg: {facing}\n'
    assert parse_layout(text, 'good.yaml').objects[0].name == 'cat'


def test_robot_footprint_follows_the_layouts_robot_radius():
    text = GOOD.replace('bearing_deg: 55\n    distance_mm: 230', 'position_mm: [50, 0]')
    parse_layout(text, 'good.yaml')
    with pytest.raises(LayoutError, match="comes 50 mm from the robot's start"):
        parse_layout(text + 'robot:\n  radius_mm: 60\n', 'bad.yaml')
