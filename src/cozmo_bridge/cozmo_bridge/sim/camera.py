# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The simulated camera: a pinhole on the robot's head rendering the arena with OpenCV and numpy.

World frame: x at heading 0, y to its left, z up, millimetres. Camera frame (OpenCV): x right,
y down, z along the optical axis. A world point P projects to K R (P - C), with R's rows the
camera's right, down and forward axes in world coordinates.

Each object is an upright flat sprite. Its sprite-pixel -> image-pixel map is one homography
H = K [R du | R dv | R (P0 - C)] (du, dv: the world step of one sprite pixel, P0 its first
pixel), so cv2.warpPerspective draws it with perspective, shrinking with distance and cut at the
frame's edge; the part of it behind the camera is clipped off at the near plane. Walls and floor
are ray-cast per pixel at half resolution (they are smooth) and scaled up. Lighting noise is a
per-frame brightness change, vignetting and sensor noise taken at a random offset from a noise
field made once: drawing 230 000 normals per frame would cost more than the rest of the render.

Ground truth is read from the render itself: each object's image-area fraction counts the pixels
where it was drawn on top (occlusion included); its visible fraction is the share of its
silhouette (sampled in sprite space) that projects inside the frame, in front of the camera.
Renderer.in_view gives the same ground truth without drawing the picture (walls, floor, colour,
noise), for sim.chance's thousands of views.
"""

from dataclasses import dataclass
import math

import cv2
import numpy as np

from .looks import make_sprite

NEAR_MM = 5.0                 # near plane: closer than this is not drawn
PYRAMID_LEVELS = 4            # pre-filtered sprite levels, so far objects do not alias
SILHOUETTE_SAMPLES = 600      # sprite points whose projection gives the visible fraction
NOISE_MARGIN_PX = 48          # the noise field is this much larger than the frame


@dataclass(frozen=True)
class ObjectInView:
    """Ground truth for one object in one frame."""

    name: str
    visible_fraction: float       # share of its silhouette inside the frame, [0, 1]
    image_area_fraction: float    # share of the frame's pixels it covers (on top), [0, 1]


@dataclass(frozen=True)
class Frame:
    """One rendered camera frame and its ground truth."""

    rgb: np.ndarray               # H x W x 3 uint8
    pose: object                  # the robot's true pose (sim.pose.Pose)
    in_view: tuple                # ObjectInView per object drawn, nearest last

    def fraction_of(self, name):
        """Return the ObjectInView of name, or None if it is not in view."""
        return next((item for item in self.in_view if item.name == name), None)


def camera_axes(heading_deg, pitch_deg):
    """Return R (3x3): rows are the camera's right, down and forward axes in world frame."""
    h, p = math.radians(heading_deg), math.radians(pitch_deg)
    right = (math.sin(h), -math.cos(h), 0.0)
    down = (math.cos(h) * math.sin(p), math.sin(h) * math.sin(p), -math.cos(p))
    forward = (math.cos(h) * math.cos(p), math.sin(h) * math.cos(p), math.sin(p))
    return np.array([right, down, forward])


def _clip_near(points):
    """Sutherland-Hodgman: the part of a convex polygon (camera frame, N x 3) with z >= near."""
    out = []
    count = len(points)
    for i in range(count):
        a, b = points[i], points[(i + 1) % count]
        a_in, b_in = a[2] >= NEAR_MM, b[2] >= NEAR_MM
        if a_in:
            out.append(a)
        if a_in != b_in:
            t = (NEAR_MM - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
    return np.array(out)


class _Sprite:
    """An object's sprite pyramid, world geometry and silhouette samples."""

    def __init__(self, obj, base_dir):
        rgba = make_sprite(obj, base_dir)
        self.name = obj.name
        self.levels = [rgba]
        for _ in range(PYRAMID_LEVELS - 1):
            if min(self.levels[-1].shape[:2]) < 8:
                break
            self.levels.append(cv2.pyrDown(self.levels[-1]))
        rows, cols = rgba.shape[:2]
        width, height = obj.size_mm
        facing = math.radians(obj.facing_deg)
        # Seen from the front, the sprite's columns run to the viewer's right, rows downwards.
        across = np.array([-math.sin(facing), math.cos(facing), 0.0])
        base = np.array([obj.position_mm[0], obj.position_mm[1], 0.0])
        top_left = base - across * width / 2 + np.array([0.0, 0.0, height])
        self.du = across * width / cols
        self.dv = np.array([0.0, 0.0, -height / rows])
        self.p0 = top_left + 0.5 * self.du + 0.5 * self.dv    # centre of sprite pixel (0, 0)
        self.corners = np.array([top_left, top_left + across * width,
                                 base + across * width / 2, base - across * width / 2])
        self.centre = base + np.array([0.0, 0.0, height / 2])
        ys, xs = np.nonzero(rgba[..., 3] > 127)
        step = max(1, len(xs) // SILHOUETTE_SAMPLES)
        self.samples = np.stack([xs[::step], ys[::step], np.ones_like(xs[::step])]).astype(float)
        self.rows = rows
        self._alpha_levels = {}

    def alpha_level(self, level):
        """Return the alpha channel of a pyramid level, contiguous (made once)."""
        if level not in self._alpha_levels:
            self._alpha_levels[level] = np.ascontiguousarray(self.levels[level][..., 3])
        return self._alpha_levels[level]


class Renderer:
    """Renders frames of a layout; frames are a pure function of (pose, noise key, seed)."""

    def __init__(self, layout, seed=0, base_dir=None, noise=True):
        self.layout, self.seed, self.noise = layout, int(seed), noise
        cam = layout.camera
        self.width, self.height = cam.width_px, cam.height_px
        f = cam.focal_px
        self.k = np.array([[f, 0.0, self.width / 2 - 0.5], [0.0, f, self.height / 2 - 0.5],
                           [0.0, 0.0, 1.0]])
        self.sprites = [_Sprite(obj, base_dir) for obj in layout.objects]
        # Rays of the half-resolution background grid, camera frame, one column per pixel.
        self.bg_w, self.bg_h = (self.width + 1) // 2, (self.height + 1) // 2
        u = (2 * np.arange(self.bg_w) + 0.5 - self.k[0, 2]) / f
        v = (2 * np.arange(self.bg_h) + 0.5 - self.k[1, 2]) / f
        uu, vv = np.meshgrid(u, v)
        self.rays = np.stack([uu.ravel(), vv.ravel(), np.ones(uu.size)])
        yy, xx = np.mgrid[0:self.height, 0:self.width]
        radius2 = ((xx - self.width / 2) ** 2 + (yy - self.height / 2) ** 2) / \
            ((self.width / 2) ** 2 + (self.height / 2) ** 2)
        self.vignette = (1.0 - layout.noise.vignetting * radius2).astype(np.float32)[..., None]
        field_rng = np.random.default_rng([self.seed, 0xCA3])
        self.noise_field = (layout.noise.pixel_sigma * field_rng.standard_normal(
            (self.height + NOISE_MARGIN_PX, self.width + NOISE_MARGIN_PX, 3))).astype(np.float32)

    def camera_centre(self, pose):
        """Return the camera's optical centre in world coordinates for a robot pose."""
        h = math.radians(pose.heading_deg)
        forward = self.layout.camera.forward_mm
        return np.array([pose.x_mm + forward * math.cos(h), pose.y_mm + forward * math.sin(h),
                         self.layout.camera.height_mm])

    def _background(self, rot, centre):
        arena = self.layout.arena
        half_x, half_y = arena.size_mm[0] / 2, arena.size_mm[1] / 2
        d = rot.T @ self.rays                                  # world directions
        with np.errstate(divide='ignore', invalid='ignore'):
            tx = np.where(d[0] > 0, half_x - centre[0], -half_x - centre[0]) / d[0]
            ty = np.where(d[1] > 0, half_y - centre[1], -half_y - centre[1]) / d[1]
            tx[~np.isfinite(tx)] = np.inf
            ty[~np.isfinite(ty)] = np.inf
            t_wall = np.minimum(tx, ty)
            t_floor = np.where(d[2] < 0, -centre[2] / d[2], np.inf)
        wall_z = centre[2] + t_wall * d[2]
        # Coverage of the wall's foot and top edges within the ray's pixel (analytic
        # anti-aliasing): the pixel spans about t_wall * 2 / f millimetres on the wall.
        pixel_mm = np.maximum(t_wall * 2.0 / self.k[0, 0], 1e-3)
        w_floor = np.clip(0.5 - wall_z / pixel_mm, 0.0, 1.0)
        w_out = np.clip(0.5 + (wall_z - arena.wall_height_mm) / pixel_mm, 0.0, 1.0)
        w_wall = np.clip(1.0 - w_floor - w_out, 0.0, 1.0)
        # Floor: a soft shadow along the walls and a slight fall-off with distance.
        t_seen = np.minimum(t_floor, t_wall)
        fx, fy = centre[0] + t_seen * d[0], centre[1] + t_seen * d[1]
        to_wall = np.minimum(half_x - np.abs(fx), half_y - np.abs(fy))
        floor_shade = (1.0 - 0.12 * np.exp(-np.maximum(to_wall, 0) / 20.0)
                       - 0.05 * np.minimum(t_seen, 800.0) / 800.0)
        # Walls: the x walls and the y walls catch different light; darker towards the top.
        wall_shade = np.where(tx < ty, 0.97, 0.91) - 0.06 * np.clip(
            wall_z / max(arena.wall_height_mm, 1.0), 0.0, 1.0)
        colour = (np.outer(w_floor * floor_shade, arena.floor_rgb)
                  + np.outer(w_wall * wall_shade, arena.wall_rgb)
                  + np.outer(w_out, arena.outside_rgb))
        image = colour.astype(np.float32).reshape(self.bg_h, self.bg_w, 3)
        return cv2.resize(image, (self.width, self.height), interpolation=cv2.INTER_LINEAR)

    def _draw(self, image, owner, index, sprite, rot, centre):
        """
        Draw one sprite; return (its visible fraction, its pixel box (x0, y0, x1, y1) or None).

        image None: only mark the pixels it owns (ground truth without the picture).
        """
        cam_corners = (rot @ (sprite.corners - centre).T).T
        if np.all(cam_corners[:, 2] < NEAR_MM):
            return 0.0, None
        m = rot @ np.column_stack([sprite.du, sprite.dv, sprite.p0 - centre])
        hom = self.k @ m
        clipped = _clip_near(cam_corners) if np.any(cam_corners[:, 2] < NEAR_MM) else cam_corners
        outline = (self.k @ clipped.T)
        outline = (outline[:2] / outline[2]).T
        x0 = max(0, int(math.floor(outline[:, 0].min() + 0.5)))
        y0 = max(0, int(math.floor(outline[:, 1].min() + 0.5)))
        x1 = min(self.width, int(math.ceil(outline[:, 0].max() + 0.5)) + 1)
        y1 = min(self.height, int(math.ceil(outline[:, 1].max() + 0.5)) + 1)
        if x0 >= x1 or y0 >= y1:
            return 0.0, None
        projected = hom @ sprite.samples
        front = projected[2] > NEAR_MM
        with np.errstate(divide='ignore', invalid='ignore'):
            px, py = projected[0] / projected[2], projected[1] / projected[2]
        inside = front & (px >= -0.5) & (px < self.width - 0.5) & \
            (py >= -0.5) & (py < self.height - 0.5)
        visible = float(np.count_nonzero(inside)) / max(1, inside.size)
        # Pyramid level whose pixels are about one image pixel: no aliasing far away.
        drawn_rows = (y1 - y0) if len(clipped) == 4 else self.height
        level = 0
        while level + 1 < len(sprite.levels) and sprite.rows / 2 ** (level + 1) >= drawn_rows:
            level += 1
        scale = 2.0 ** level
        to_level0 = np.array([[scale, 0, (scale - 1) / 2], [0, scale, (scale - 1) / 2],
                              [0, 0, 1.0]])
        shift = np.array([[1.0, 0, -x0], [0, 1.0, -y0], [0, 0, 1.0]])
        # OpenCV warps each channel alike: the alpha channel alone gives the same alpha.
        source = sprite.levels[level] if image is not None else sprite.alpha_level(level)
        warped = cv2.warpPerspective(source, shift @ hom @ to_level0,
                                     (x1 - x0, y1 - y0), flags=cv2.INTER_LINEAR,
                                     borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        alpha = (warped[..., 3] if image is not None else warped).astype(np.float32) * \
            (1.0 / 255.0)
        if len(clipped) != 4 or np.any(cam_corners[:, 2] < NEAR_MM):
            mask = np.zeros_like(alpha)
            poly = np.clip(outline - (x0, y0), -1e5, 1e5).round().astype(np.int32)
            cv2.fillConvexPoly(mask, poly, 1.0)
            alpha *= mask
        if image is not None:
            roi = image[y0:y1, x0:x1]
            a = alpha[..., None]
            roi *= 1.0 - a
            roi += warped[..., :3].astype(np.float32) * a
        owner[y0:y1, x0:x1][alpha > 0.5] = index
        return visible, (x0, y0, x1, y1)

    def render(self, pose, key=(0, 0)):
        """
        Render the frame the robot sees at pose.

        key: (stream, index) picks the frame's noise; the same seed, pose and key give the same
        frame, whatever else was rendered before.
        """
        rot = camera_axes(pose.heading_deg, self.layout.camera.head_angle_deg)
        centre = self.camera_centre(pose)
        image = self._background(rot, centre)
        in_view = self._draw_objects(image, rot, centre)
        if self.noise:
            rng = np.random.default_rng([self.seed, *key])
            gain = 1.0 + self.layout.noise.brightness_sigma * rng.standard_normal()
            oy, ox = rng.integers(0, NOISE_MARGIN_PX + 1, size=2)
            image *= self.vignette * np.float32(gain)
            image += self.noise_field[oy:oy + self.height, ox:ox + self.width]
        rgb = np.clip(image, 0, 255).astype(np.uint8)
        return Frame(rgb=rgb, pose=pose, in_view=in_view)

    def _draw_objects(self, image, rot, centre):
        """Draw the sprites far to near onto image; return the ground truth (ObjectInView)."""
        owner = np.full((self.height, self.width), -1, np.int16)
        order = sorted(range(len(self.sprites)),
                       key=lambda i: -np.linalg.norm(self.sprites[i].centre - centre))
        visible, boxes = {}, []
        for index in order:
            visible[index], box = self._draw(image, owner, index, self.sprites[index], rot,
                                             centre)
            if box is not None:
                boxes.append(box)
        if not boxes:
            return ()           # no pixel is any object's
        # Only the boxes drawn into can hold an object's pixel: count there.
        x0, y0 = min(b[0] for b in boxes), min(b[1] for b in boxes)
        x1, y1 = max(b[2] for b in boxes), max(b[3] for b in boxes)
        counts = np.bincount(owner[y0:y1, x0:x1].ravel() + 1,
                             minlength=len(self.sprites) + 1)[1:]
        total = float(self.width * self.height)
        return tuple(ObjectInView(self.sprites[i].name, visible[i], counts[i] / total)
                     for i in order if counts[i] > 0)

    def in_view(self, pose):
        """
        Return the ground truth render(pose) would give, without drawing walls, floor or noise.

        Who owns a pixel depends on the sprites' alpha only, never on what lies under them or on
        the lighting, so this is the same tuple of ObjectInView, at a fraction of the cost.
        """
        if not self.sprites:
            return ()
        rot = camera_axes(pose.heading_deg, self.layout.camera.head_angle_deg)
        return self._draw_objects(None, rot, self.camera_centre(pose))
