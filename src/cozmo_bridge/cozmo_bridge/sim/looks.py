# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What the objects look like: RGBA sprites, drawn procedurally or cut from a shipped photo.

No package here ships a toy cat or an elephant photo, so both are drawn with OpenCV: distinct
silhouettes, colours and textures (a ginger tabby with stripes, a grey elephant with a trunk,
big ear and a docking marker) that an image embedder tells apart from each other and from the
reddish-white arena; a yellow rubber duck and a stack of toy blocks make more objects for the
other arenas. A look ``image`` cuts a photo that an installed package ships, e.g.
``sklearn.datasets:images/flower.jpg`` or ``matplotlib:mpl-data/sample_data/grace_hopper.jpg``.
"""

import importlib.util
import pathlib
import zlib

import cv2
import numpy as np

SPRITE_HEIGHT_PX = 192          # detail enough for an object filling the frame's height


def resolve_image(spec, base_dir=None):
    """Return the path of an image given as 'package:relative/path' or a file path."""
    package, sep, relative = spec.partition(':')
    if sep and '/' not in package and '\\' not in package:
        try:
            found = importlib.util.find_spec(package)
        except (ImportError, ValueError):       # a missing parent package, an empty name
            found = None
        if found is None or not found.submodule_search_locations:
            raise FileNotFoundError(f'cannot read the image {spec!r}: '
                                    f'no installed package {package!r}')
        return pathlib.Path(list(found.submodule_search_locations)[0]) / relative
    path = pathlib.Path(spec)
    if not path.is_absolute() and base_dir is not None:
        path = pathlib.Path(base_dir) / path
    return path


def image_problem(spec, base_dir=None):
    """Return why the image spec cannot be an object's look (one line), or None."""
    try:
        path = resolve_image(spec, base_dir)
    except FileNotFoundError as error:
        return str(error)
    try:
        data = path.read_bytes()
    except OSError as error:
        return f'cannot read the image {path}: {error.strerror or error}'
    # Decoded from memory: cv2.imread would print its own warning for a file it cannot open.
    if not data or cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR) is None:
        return f'cannot read the image {path}: ' + (
            'the file is empty' if not data else 'not an image that OpenCV can decode')
    return None


def _sprite_size(size_mm):
    width_mm, height_mm = size_mm
    return max(8, int(round(SPRITE_HEIGHT_PX * width_mm / height_mm))), SPRITE_HEIGHT_PX


def _texture(shape, seed, scale, strength):
    """Smooth multiplicative texture (fur, skin) from a fixed per-object seed."""
    rng = np.random.default_rng(seed)
    small = rng.standard_normal((max(2, shape[0] // scale), max(2, shape[1] // scale)))
    field = cv2.resize(small.astype(np.float32), (shape[1], shape[0]),
                       interpolation=cv2.INTER_CUBIC)
    return 1.0 + strength * field[..., None]


def _finish(rgb, alpha, seed, scale=6, strength=0.08):
    rgb = np.clip(rgb.astype(np.float32) * _texture(rgb.shape, seed, scale, strength), 0, 255)
    return np.dstack([rgb.astype(np.uint8), alpha])


def draw_cat(width, height, seed):
    """Draw a sitting ginger tabby, front view: ears, green eyes, stripes, whiskers, tail."""
    rgb = np.zeros((height, width, 3), np.uint8)
    alpha = np.zeros((height, width), np.uint8)
    w, h = width, height
    ginger, dark, cream = (226, 126, 44), (150, 70, 20), (246, 222, 190)

    def both(draw):
        draw(rgb, ginger)
        draw(alpha, 255)

    # Body, head, ears, tail: the silhouette.
    both(lambda img, c: cv2.ellipse(img, (w // 2, int(h * 0.70)), (int(w * 0.40), int(h * 0.29)),
                                    0, 0, 360, c, -1, cv2.LINE_AA))
    both(lambda img, c: cv2.circle(img, (w // 2, int(h * 0.33)), int(min(w * 0.33, h * 0.22)),
                                   c, -1, cv2.LINE_AA))
    for side in (-1, 1):
        ear = np.array([[w // 2 + side * int(w * 0.30), int(h * 0.05)],
                        [w // 2 + side * int(w * 0.08), int(h * 0.22)],
                        [w // 2 + side * int(w * 0.33), int(h * 0.30)]], np.int32)
        both(lambda img, c: cv2.fillConvexPoly(img, ear, c, cv2.LINE_AA))
        inner = ((ear * 3 + ear.mean(axis=0)) / 4).astype(np.int32)
        cv2.fillConvexPoly(rgb, inner, (236, 150, 150), cv2.LINE_AA)
    tail = np.array([[int(w * 0.80), int(h * 0.90)], [int(w * 0.95), int(h * 0.70)],
                     [int(w * 0.90), int(h * 0.50)]], np.int32)
    for img, colour in ((rgb, ginger), (alpha, 255)):
        cv2.polylines(img, [tail], False, colour, max(3, w // 14), cv2.LINE_AA)
    # Tabby stripes on the head and body.
    for k in range(4):
        y = int(h * (0.52 + 0.1 * k))
        cv2.ellipse(rgb, (w // 2, y), (int(w * 0.36), int(h * 0.05)), 0, 200, 340, dark,
                    max(2, w // 30), cv2.LINE_AA)
    for dx in (-1, 0, 1):
        x = w // 2 + dx * int(w * 0.07)
        cv2.line(rgb, (x, int(h * 0.14)), (x, int(h * 0.22)), dark, max(2, w // 40), cv2.LINE_AA)
    # Muzzle, chest, face.
    cv2.ellipse(rgb, (w // 2, int(h * 0.70)), (int(w * 0.17), int(h * 0.20)), 0, 0, 360, cream,
                -1, cv2.LINE_AA)
    cv2.ellipse(rgb, (w // 2, int(h * 0.41)), (int(w * 0.14), int(h * 0.07)), 0, 0, 360, cream,
                -1, cv2.LINE_AA)
    for side in (-1, 1):
        eye = (w // 2 + side * int(w * 0.12), int(h * 0.31))
        cv2.ellipse(rgb, eye, (int(w * 0.065), int(h * 0.035)), 0, 0, 360, (70, 170, 60), -1,
                    cv2.LINE_AA)
        cv2.ellipse(rgb, eye, (int(w * 0.015), int(h * 0.03)), 0, 0, 360, (10, 10, 10), -1,
                    cv2.LINE_AA)
        for dy in (-1, 0, 1):
            start = (w // 2 + side * int(w * 0.10), int(h * 0.41) + dy * int(h * 0.015))
            end = (w // 2 + side * int(w * 0.42), int(h * 0.39) + dy * int(h * 0.035))
            cv2.line(rgb, start, end, (60, 40, 30), 1, cv2.LINE_AA)
    nose = np.array([[w // 2 - int(w * 0.035), int(h * 0.38)],
                     [w // 2 + int(w * 0.035), int(h * 0.38)], [w // 2, int(h * 0.41)]],
                    np.int32)
    cv2.fillConvexPoly(rgb, nose, (200, 90, 110), cv2.LINE_AA)
    return _finish(rgb, alpha, seed, scale=4, strength=0.10)


def draw_elephant(width, height, seed, marker=False):
    """Draw a grey elephant, side view (trunk, ear, tusk, legs); the docking marker if asked."""
    rgb = np.zeros((height, width, 3), np.uint8)
    alpha = np.zeros((height, width), np.uint8)
    w, h = width, height
    grey, dark = (128, 130, 140), (88, 90, 100)
    shapes = [
        lambda img, c: cv2.ellipse(img, (int(w * 0.55), int(h * 0.45)),
                                   (int(w * 0.33), int(h * 0.27)), 0, 0, 360, c, -1, cv2.LINE_AA),
        lambda img, c: cv2.circle(img, (int(w * 0.25), int(h * 0.33)), int(h * 0.20), c, -1,
                                  cv2.LINE_AA),
        lambda img, c: cv2.polylines(img, [np.array([[int(w * 0.14), int(h * 0.38)],
                                                     [int(w * 0.08), int(h * 0.62)],
                                                     [int(w * 0.10), int(h * 0.85)],
                                                     [int(w * 0.16), int(h * 0.92)]], np.int32)],
                                     False, c, max(4, int(h * 0.09)), cv2.LINE_AA),
        lambda img, c: cv2.polylines(img, [np.array([[int(w * 0.87), int(h * 0.35)],
                                                     [int(w * 0.96), int(h * 0.60)]], np.int32)],
                                     False, c, max(2, int(h * 0.025)), cv2.LINE_AA),
    ]
    for x in (0.30, 0.43, 0.66, 0.80):
        shapes.append(lambda img, c, x=x: cv2.rectangle(
            img, (int(w * (x - 0.05)), int(h * 0.55)), (int(w * (x + 0.05)), int(h * 0.98)), c,
            -1, cv2.LINE_AA))
    for shape in shapes:
        shape(rgb, grey)
        shape(alpha, 255)
    # The big ear, the tusk, the eye, skin folds.
    cv2.ellipse(rgb, (int(w * 0.34), int(h * 0.36)), (int(w * 0.11), int(h * 0.19)), 10, 0, 360,
                dark, -1, cv2.LINE_AA)
    cv2.ellipse(rgb, (int(w * 0.34), int(h * 0.36)), (int(w * 0.11), int(h * 0.19)), 10, 0, 360,
                (60, 60, 68), max(1, w // 60), cv2.LINE_AA)
    cv2.ellipse(rgb, (int(w * 0.12), int(h * 0.50)), (int(w * 0.07), int(h * 0.03)), -20, 0, 180,
                (245, 242, 230), max(2, int(h * 0.025)), cv2.LINE_AA)
    cv2.circle(rgb, (int(w * 0.20), int(h * 0.27)), max(2, int(h * 0.02)), (20, 20, 20), -1,
               cv2.LINE_AA)
    for k in range(5):
        y = int(h * (0.62 + 0.07 * k))
        cv2.line(rgb, (int(w * 0.085), y), (int(w * 0.135), y), dark, 1, cv2.LINE_AA)
    if marker:
        # Cozmo's cube markers are black-framed symbols; a plain one on the flank.
        side = int(min(w * 0.22, h * 0.30))
        x0, y0 = int(w * 0.58) - side // 2, int(h * 0.42) - side // 2
        cv2.rectangle(rgb, (x0, y0), (x0 + side, y0 + side), (250, 250, 250), -1)
        cv2.rectangle(rgb, (x0, y0), (x0 + side, y0 + side), (15, 15, 15), max(2, side // 8))
        centre = (x0 + side // 2, y0 + side // 2)
        cv2.circle(rgb, centre, side // 4, (15, 15, 15), max(2, side // 10), cv2.LINE_AA)
        cv2.line(rgb, (centre[0], y0 + side // 6), (centre[0], y0 + side - side // 6),
                 (15, 15, 15), max(2, side // 10))
    return _finish(rgb, alpha, seed, scale=8, strength=0.06)


def draw_duck(width, height, seed):
    """Draw a yellow rubber duck, side view: round body, head, orange beak, black eye."""
    rgb = np.zeros((height, width, 3), np.uint8)
    alpha = np.zeros((height, width), np.uint8)
    w, h = width, height
    yellow, orange = (246, 206, 40), (236, 110, 20)
    shapes = [
        lambda img, c: cv2.ellipse(img, (int(w * 0.52), int(h * 0.70)),
                                   (int(w * 0.42), int(h * 0.27)), 0, 0, 360, c, -1, cv2.LINE_AA),
        lambda img, c: cv2.circle(img, (int(w * 0.36), int(h * 0.33)), int(min(w, h) * 0.24), c,
                                  -1, cv2.LINE_AA),
        # The tail: a point up at the back.
        lambda img, c: cv2.fillConvexPoly(img, np.array([[int(w * 0.80), int(h * 0.55)],
                                                         [int(w * 0.98), int(h * 0.36)],
                                                         [int(w * 0.92), int(h * 0.66)]],
                                                        np.int32), c, cv2.LINE_AA),
    ]
    for shape in shapes:
        shape(rgb, yellow)
        shape(alpha, 255)
    beak = np.array([[int(w * 0.14), int(h * 0.32)], [int(w * 0.01), int(h * 0.40)],
                     [int(w * 0.15), int(h * 0.44)]], np.int32)
    for img, colour in ((rgb, orange), (alpha, 255)):
        cv2.fillConvexPoly(img, beak, colour, cv2.LINE_AA)
    cv2.circle(rgb, (int(w * 0.30), int(h * 0.27)), max(2, int(h * 0.035)), (15, 15, 15), -1,
               cv2.LINE_AA)
    # The wing: a darker yellow arc on the body.
    cv2.ellipse(rgb, (int(w * 0.58), int(h * 0.66)), (int(w * 0.20), int(h * 0.12)), -15, 0, 360,
                (214, 168, 20), max(2, w // 40), cv2.LINE_AA)
    return _finish(rgb, alpha, seed, scale=10, strength=0.04)


def draw_blocks(width, height, seed):
    """Draw a stack of three toy blocks (red, blue, green), each with a white letter."""
    rgb = np.zeros((height, width, 3), np.uint8)
    alpha = np.zeros((height, width), np.uint8)
    w, h = width, height
    side = min(w // 2, h // 3)
    spots = [(w // 2 - side, h - side, (200, 40, 40), 'A'), (w // 2, h - side, (40, 70, 200), 'B'),
             (w // 2 - side // 2, h - 2 * side, (40, 160, 60), 'C')]
    for x0, y0, colour, letter in spots:
        cv2.rectangle(rgb, (x0, y0), (x0 + side - 1, y0 + side - 1), colour, -1)
        cv2.rectangle(rgb, (x0, y0), (x0 + side - 1, y0 + side - 1), (30, 30, 30),
                      max(1, side // 24))
        cv2.rectangle(alpha, (x0, y0), (x0 + side - 1, y0 + side - 1), 255, -1)
        scale = side / 40.0
        (tw, th), _ = cv2.getTextSize(letter, cv2.FONT_HERSHEY_SIMPLEX, scale, max(1, side // 12))
        cv2.putText(rgb, letter, (x0 + (side - tw) // 2, y0 + (side + th) // 2),
                    cv2.FONT_HERSHEY_SIMPLEX, scale, (250, 250, 250), max(1, side // 12),
                    cv2.LINE_AA)
    return _finish(rgb, alpha, seed, scale=12, strength=0.03)


def load_image(path, width, height):
    """Cut the largest centred crop of the photo with the object's aspect, resized; opaque."""
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise FileNotFoundError(f'cannot read the image {path}')
    rows, cols = bgr.shape[:2]
    aspect = width / height
    if cols / rows > aspect:
        crop = int(rows * aspect)
        bgr = bgr[:, (cols - crop) // 2:(cols - crop) // 2 + crop]
    else:
        crop = int(cols / aspect)
        bgr = bgr[(rows - crop) // 2:(rows - crop) // 2 + crop]
    rgb = cv2.cvtColor(cv2.resize(bgr, (width, height), interpolation=cv2.INTER_AREA),
                       cv2.COLOR_BGR2RGB)
    return np.dstack([rgb, np.full((height, width), 255, np.uint8)])


def make_sprite(obj, base_dir=None):
    """Return the RGBA sprite (uint8, H x W x 4) of a layout object."""
    width, height = _sprite_size(obj.size_mm)
    seed = zlib.crc32(obj.name.encode())    # same name, same texture, on every machine
    if obj.look == 'cat':
        return draw_cat(width, height, seed)
    if obj.look == 'elephant':
        return draw_elephant(width, height, seed, marker=obj.marker)
    if obj.look == 'duck':
        return draw_duck(width, height, seed)
    if obj.look == 'blocks':
        return draw_blocks(width, height, seed)
    return load_image(resolve_image(obj.image, base_dir), width, height)
