# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The arena layout: a YAML file read into frozen dataclasses, validated key by key.

Every error names the file, the line and the key (``objects[1].size_mm``), so that a user who
edits the layout knows what to fix; PyYAML's node marks give the lines.
"""

from dataclasses import dataclass, field
import math
import pathlib

import yaml

from .camera import NEAR_MM
from .looks import image_problem

DEFAULT_LAYOUT_NAME = 'paper_arena.yaml'
PROCEDURAL_LOOKS = ('cat', 'elephant', 'duck', 'blocks')


class LayoutError(ValueError):
    """A layout file that cannot be used; the message names the file, the line and the key."""


@dataclass(frozen=True)
class Arena:
    """The walled floor: centred on the origin, x towards heading 0, y to its left."""

    size_mm: tuple = (762.0, 508.0)
    wall_height_mm: float = 150.0
    floor_rgb: tuple = (214, 184, 176)
    wall_rgb: tuple = (200, 170, 163)
    outside_rgb: tuple = (140, 128, 124)


@dataclass(frozen=True)
class Camera:
    """A pinhole camera on the robot's head; Cozmo's is 320x240 with a 56.5 deg horizontal FOV."""

    width_px: int = 320
    height_px: int = 240
    horizontal_fov_deg: float = 56.5
    height_mm: float = 45.0
    forward_mm: float = 0.0
    head_angle_deg: float = 0.0

    @property
    def focal_px(self):
        """Focal length in pixels (square pixels)."""
        return 0.5 * self.width_px / math.tan(math.radians(self.horizontal_fov_deg) / 2)


@dataclass(frozen=True)
class Robot:
    """Motion model: turns drift uniformly within +-turn_drift_deg; speeds for real-time runs."""

    turn_drift_deg: float = 2.0
    drive_noise_mm: float = 1.0
    turn_speed_dps: float = 90.0
    drive_speed_mmps: float = 50.0
    radius_mm: float = 30.0


@dataclass(frozen=True)
class Noise:
    """Lighting noise: per-pixel sensor noise, a per-frame brightness change, vignetting."""

    pixel_sigma: float = 4.0
    brightness_sigma: float = 0.03
    vignetting: float = 0.12


@dataclass(frozen=True)
class ArenaObject:
    """An upright flat object standing on the floor, facing the arena's centre by default."""

    name: str
    look: str                  # 'cat', 'elephant', 'duck', 'blocks' (drawn) or 'image'
    position_mm: tuple         # (x, y) of the middle of its base
    size_mm: tuple             # (width, height)
    facing_deg: float          # direction its front faces, degrees
    image: str = ''            # for look 'image': a file path or 'package:relative/path'
    marker: bool = False       # carries the docking marker (the paper's elephant)
    line: int = 0              # line of the object in the layout file


@dataclass(frozen=True)
class Layout:
    """A whole arena: walls, camera, motion and noise models, objects."""

    arena: Arena = field(default_factory=Arena)
    camera: Camera = field(default_factory=Camera)
    robot: Robot = field(default_factory=Robot)
    noise: Noise = field(default_factory=Noise)
    objects: tuple = ()
    source: str = '<defaults>'

    def object_named(self, name):
        """Return the object called name (KeyError if none)."""
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)

    def marker_object(self):
        """Return the object carrying the docking marker, or None."""
        return next((obj for obj in self.objects if obj.marker), None)


class _Map(dict):
    """A YAML mapping that remembers its line and the line of each key."""

    line = 0

    def __init__(self):
        super().__init__()
        self.lines = {}


class _Seq(list):
    """A YAML sequence that remembers its line and the line of each item."""

    line = 0

    def __init__(self):
        super().__init__()
        self.lines = []


class _Loader(yaml.SafeLoader):
    """SafeLoader building _Map/_Seq with line numbers and refusing duplicate keys."""


def _construct_map(loader, node):
    loader.flatten_mapping(node)
    result = _Map()
    result.line = node.start_mark.line + 1
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        line = key_node.start_mark.line + 1
        if key in result:
            raise LayoutError(f'{loader.name}:{line}: duplicate key {key!r}')
        result[key] = loader.construct_object(value_node, deep=True)
        result.lines[key] = line
    return result


def _construct_seq(loader, node):
    result = _Seq()
    result.line = node.start_mark.line + 1
    for item in node.value:
        result.append(loader.construct_object(item, deep=True))
        result.lines.append(item.start_mark.line + 1)
    return result


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_map)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_seq)


class _Section:
    """Reads the keys of one mapping; each read checks type and range and names key and line."""

    def __init__(self, source, mapping, path, line):
        self.source, self.path = source, path
        if not isinstance(mapping, _Map):
            raise LayoutError(f'{source}:{line}: {path or "the layout"}: expected a mapping, '
                              f'got {_kind(mapping)}')
        self.mapping, self.used = mapping, set()

    def _key_path(self, key):
        return f'{self.path}.{key}' if self.path else key

    def error(self, key, message):
        """Raise a LayoutError at the key's line (or the mapping's when the key is missing)."""
        line = self.mapping.lines.get(key, self.mapping.line)
        raise LayoutError(f'{self.source}:{line}: {self._key_path(key)}: {message}')

    def has(self, key):
        """Tell whether key is present."""
        return key in self.mapping

    def get(self, key, default):
        """Return the raw value of key, or default when absent (None = required)."""
        self.used.add(key)
        if key not in self.mapping:
            if default is None:
                self.error(key, 'required key is missing')
            return default
        return self.mapping[key]

    def number(self, key, default=None, low=-math.inf, high=math.inf, integer=False):
        """Return a finite number in [low, high]."""
        value = self.get(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                not math.isfinite(value) or (integer and value != int(value)):
            self.error(key, f'expected {"an integer" if integer else "a number"}, '
                            f'got {value!r}')
        if not low <= value <= high:
            self.error(key, f'{value} is outside [{low}, {high}]')
        return int(value) if integer else float(value)

    def numbers(self, key, count, default=None, low=-math.inf, high=math.inf, integer=False):
        """Return a tuple of count finite numbers, each in [low, high]."""
        value = self.get(key, default)
        if value is default and default is not None:
            return tuple(default)
        ok = isinstance(value, list) and len(value) == count and all(
            not isinstance(v, bool) and isinstance(v, (int, float)) and math.isfinite(v)
            and (not integer or v == int(v)) for v in value)
        if not ok:
            self.error(key, f'expected a list of {count} {"integers" if integer else "numbers"}'
                            f', got {value!r}')
        if not all(low <= v <= high for v in value):
            self.error(key, f'{value} has a value outside [{low}, {high}]')
        return tuple(int(v) if integer else float(v) for v in value)

    def string(self, key, default=None, choices=None):
        """Return a non-empty text value (one of choices when given)."""
        value = self.get(key, default)
        if not isinstance(value, str) or not value:
            self.error(key, f'expected a non-empty string, got {value!r}')
        if choices and value not in choices:
            self.error(key, f'{value!r} is not one of {choices}')
        return value

    def flag(self, key, default):
        """Return a boolean."""
        value = self.get(key, default)
        if not isinstance(value, bool):
            self.error(key, f'expected true or false, got {value!r}')
        return value

    def section(self, key):
        """Return the nested mapping at key (an empty one when absent)."""
        self.used.add(key)
        if key not in self.mapping:
            empty = _Map()
            empty.line = self.mapping.line
            return _Section(self.source, empty, self._key_path(key), empty.line)
        return _Section(self.source, self.mapping[key], self._key_path(key),
                        self.mapping.lines[key])

    def done(self):
        """Refuse keys that were never read: a typo must not be silently ignored."""
        for key in self.mapping:
            if key not in self.used:
                self.error(key, 'unknown key (expected one of: '
                                f'{", ".join(sorted(map(str, self.used)))})')


def _kind(value):
    return {_Map: 'a mapping', _Seq: 'a list'}.get(type(value), repr(value))


def _read_arena(section):
    defaults = Arena()
    arena = Arena(
        size_mm=section.numbers('size_mm', 2, defaults.size_mm, low=100.0, high=10000.0),
        wall_height_mm=section.number('wall_height_mm', defaults.wall_height_mm, 0.0, 2000.0),
        floor_rgb=section.numbers('floor_rgb', 3, defaults.floor_rgb, 0, 255, integer=True),
        wall_rgb=section.numbers('wall_rgb', 3, defaults.wall_rgb, 0, 255, integer=True),
        outside_rgb=section.numbers('outside_rgb', 3, defaults.outside_rgb, 0, 255,
                                    integer=True))
    section.done()
    return arena


def _read_camera(section):
    defaults = Camera()
    camera = Camera(
        width_px=section.number('width_px', defaults.width_px, 16, 4096, integer=True),
        height_px=section.number('height_px', defaults.height_px, 16, 4096, integer=True),
        horizontal_fov_deg=section.number('horizontal_fov_deg', defaults.horizontal_fov_deg,
                                          1.0, 170.0),
        height_mm=section.number('height_mm', defaults.height_mm, 1.0, 1000.0),
        forward_mm=section.number('forward_mm', defaults.forward_mm, -100.0, 100.0),
        head_angle_deg=section.number('head_angle_deg', defaults.head_angle_deg, -25.0, 44.5))
    section.done()
    return camera


def _read_robot(section):
    defaults = Robot()
    robot = Robot(
        turn_drift_deg=section.number('turn_drift_deg', defaults.turn_drift_deg, 0.0, 45.0),
        drive_noise_mm=section.number('drive_noise_mm', defaults.drive_noise_mm, 0.0, 50.0),
        turn_speed_dps=section.number('turn_speed_dps', defaults.turn_speed_dps, 1.0, 1000.0),
        drive_speed_mmps=section.number('drive_speed_mmps', defaults.drive_speed_mmps,
                                        1.0, 1000.0),
        radius_mm=section.number('radius_mm', defaults.radius_mm, 0.0, 500.0))
    section.done()
    return robot


def _read_noise(section):
    defaults = Noise()
    noise = Noise(
        pixel_sigma=section.number('pixel_sigma', defaults.pixel_sigma, 0.0, 64.0),
        brightness_sigma=section.number('brightness_sigma', defaults.brightness_sigma, 0.0, 0.5),
        vignetting=section.number('vignetting', defaults.vignetting, 0.0, 0.9))
    section.done()
    return noise


def robot_clearance(robot, camera):
    """
    Return (mm, what): how far objects must keep from the robot's start at the centre.

    The robot's footprint is the disc of robot.radius_mm it keeps from the walls; a camera
    further forward than that sweeps a larger disc when the robot turns, and nothing nearer to
    it than its near plane is drawn.
    """
    camera_reach = abs(camera.forward_mm) + NEAR_MM
    if camera_reach > robot.radius_mm:
        return camera_reach, f"camera.forward_mm + the camera's {NEAR_MM:g} mm near plane"
    return robot.radius_mm, 'robot.radius_mm'


def _distance_from_centre(position, width, facing_deg):
    """Return how near to the origin the object's base (width wide, across its facing) comes."""
    across = (-math.sin(math.radians(facing_deg)), math.cos(math.radians(facing_deg)))
    along = -(position[0] * across[0] + position[1] * across[1])
    t = min(max(along, -width / 2), width / 2)
    return math.hypot(position[0] + t * across[0], position[1] + t * across[1])


def _read_object(source, raw, path, line, arena, clearance, base_dir):
    section = _Section(source, raw, path, line)
    name = section.string('name')
    look = section.string('look', choices=PROCEDURAL_LOOKS + ('image',))
    image = section.string('image') if look == 'image' else ''
    if image:
        problem = image_problem(image, base_dir)
        if problem is not None:
            section.error('image', problem)
    if look != 'image' and section.has('image'):
        section.error('image', f"only look 'image' takes an image (this look is {look!r})")
    half_x, half_y = arena.size_mm[0] / 2, arena.size_mm[1] / 2
    if section.has('position_mm') == section.has('bearing_deg'):
        section.error('position_mm', 'give exactly one of position_mm: [x, y] or '
                                     'bearing_deg + distance_mm')
    if section.has('position_mm'):
        position = section.numbers('position_mm', 2)
        key = 'position_mm'
    else:
        bearing = section.number('bearing_deg', low=-180.0, high=180.0)
        distance = section.number('distance_mm', low=0.0, high=10000.0)
        position = (distance * math.cos(math.radians(bearing)),
                    distance * math.sin(math.radians(bearing)))
        key = 'bearing_deg'
    if abs(position[0]) > half_x or abs(position[1]) > half_y:
        section.error(key, f'({position[0]:.0f}, {position[1]:.0f}) mm lies outside the '
                           f'{arena.size_mm[0]:.0f} x {arena.size_mm[1]:.0f} mm arena')
    size = section.numbers('size_mm', 2, low=1.0, high=2000.0)
    towards_centre = math.degrees(math.atan2(-position[1], -position[0]))
    facing = section.number('facing_deg', towards_centre, -360.0, 360.0)
    nearest = _distance_from_centre(position, size[0], facing)
    if nearest < clearance[0]:
        section.error(key, f'({position[0]:.0f}, {position[1]:.0f}) mm: the object '
                           f"({size[0]:g} mm wide) comes {nearest:.4g} mm from the robot's "
                           f"start at the arena centre, inside the robot's "
                           f'{clearance[0]:g} mm footprint ({clearance[1]})')
    marker = section.flag('marker', False)
    section.done()
    return ArenaObject(name=name, look=look, position_mm=position, size_mm=size,
                       facing_deg=facing, image=image, marker=marker, line=line)


def parse_layout(text, source='<string>', base_dir=None):
    """
    Parse and validate layout YAML text; raise LayoutError naming the key and the line.

    Image looks are read here, relative to base_dir (None: the working directory), so that a
    missing or unreadable photo stops the layout, not the renderer; give the Renderer the same.
    """
    loader = _Loader(text)
    loader.name = source
    try:
        raw = loader.get_single_data()
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line = mark.line + 1 if mark else 0
        raise LayoutError(f'{source}:{line}: not valid YAML: {error.problem}') from None
    except yaml.YAMLError as error:
        raise LayoutError(f'{source}: not valid YAML: {error}') from None
    finally:
        loader.dispose()
    if raw is None:
        raise LayoutError(f'{source}:1: the layout is empty')
    top = _Section(source, raw, '', 1)
    arena = _read_arena(top.section('arena'))
    camera = _read_camera(top.section('camera'))
    robot = _read_robot(top.section('robot'))
    noise = _read_noise(top.section('noise'))
    raw_objects = top.get('objects', _Seq())
    if not isinstance(raw_objects, _Seq):
        top.error('objects', f'expected a list of objects, got {_kind(raw_objects)}')
    objects = []
    for index, (item, line) in enumerate(zip(raw_objects, raw_objects.lines)):
        obj = _read_object(source, item, f'objects[{index}]', line, arena,
                           robot_clearance(robot, camera), base_dir)
        if any(other.name == obj.name for other in objects):
            raise LayoutError(f'{source}:{line}: objects[{index}].name: '
                              f'{obj.name!r} is used twice')
        objects.append(obj)
    if sum(obj.marker for obj in objects) > 1:
        top.error('objects', 'at most one object may carry the docking marker')
    top.done()
    return Layout(arena=arena, camera=camera, robot=robot, noise=noise,
                  objects=tuple(objects), source=source)


def default_layout_path():
    """Return the paper's arena file: in the source tree, or in the install's share/."""
    here = pathlib.Path(__file__).resolve()
    # src/cozmo_bridge/cozmo_bridge/sim/ -> src/cozmo_bridge/config; an install keeps the module
    # under <prefix>/lib/python3.X/site-packages/ and the file under <prefix>/share/cozmo_bridge.
    candidates = [here.parents[2] / 'config']
    if len(here.parents) > 5:
        candidates.append(here.parents[5] / 'share' / 'cozmo_bridge' / 'config')
    for folder in candidates:
        if (folder / DEFAULT_LAYOUT_NAME).is_file():
            return folder / DEFAULT_LAYOUT_NAME
    return candidates[0] / DEFAULT_LAYOUT_NAME


def read_layout(path=None, base_dir=None):
    """
    Read a layout file (the paper's arena when path is empty); return (Layout, its text).

    The text is the file's bytes decoded as UTF-8, line ends kept, so that the SHA-256 of its
    UTF-8 encoding is the file's own (what `sha256sum FILE` prints). Raises LayoutError.
    """
    path = pathlib.Path(path) if path else default_layout_path()
    try:
        text = path.read_bytes().decode('utf-8')
    except (OSError, UnicodeDecodeError) as error:
        raise LayoutError(f'{path}: cannot read the layout: {error}') from None
    return parse_layout(text, str(path), base_dir), text


def load_layout(path=None, base_dir=None):
    """Read a layout file (the paper's arena when path is empty); raise LayoutError."""
    return read_layout(path, base_dir)[0]
