# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Perception: a frame in, at most one salient object, and its fixed-length sensory vector out.

`Perception.from_config` builds the detector and embedder a configuration names (the node's
parameters); `perceive` runs them. The torch back-ends are imported only when chosen, so
threshold + presence needs no torch, and neither does the default
threshold + efficientnet (its ONNX runtime); `needs_torch` says which configurations do.

Three options, all off by default so that the paper's presets keep their vectors bit for bit
(and a weight, 1 by default):

- `positional_features`: the embedder's vector is followed by the 7 positional features of the
  object's box (perception.positional: width, height, centre x, centre y, left, top, area, each
  relative to the frame), the "+" of the paper's CLIP+; the vector is then dimension + 7 long.
  The `clip` embedder already ends with them and gets nothing more.
- `nothing_seen`: what the vector is when no object is isolated (object_present is false
  either way). 'paper': the vector of -1s (curiosity_common.nothing_seen), all dimension (+ 7)
  values of it, as the paper's [-1] * 519. 'embed_frame': the embedder's vector of the whole
  frame (the view itself is the crop), followed by NO_BOX_FEATURES (zeros) where the vector has
  the "+"; see `Perception.embed_empty_view` for why the curiosity core stays sound with it.
- `view_layout` (ours): the view's layout, a 16 x 12 colour thumbnail of the whole frame
  (perception.view_layout), follows every vector that is not the all -1 one: LAYOUT_FEATURES
  values more. It tells apart views that an embedder's pooled features see alike.
- `positional_weight` (ours): the 7 positional features multiplied by it. Their norm is about 1
  against ~15 for an embedding, so in the curiosity core's cosines (competence, the split) the
  box barely counts; a weight makes it count. WAC with `scale_features` standardises every
  feature, so it sees the same, up to rounding.
"""

from dataclasses import dataclass, field, fields
import typing

from curiosity_common.nothing_seen import is_nothing_seen, nothing_seen_vector
import numpy as np
from perception.detection import from_box
from perception.positional import NO_BOX_FEATURES, position_features
from perception.view_layout import LAYOUT_FEATURES, view_layout

DETECTORS = ('threshold', 'sam', 'yolo')
EMBEDDERS = ('efficientnet', 'clip', 'dinov2', 'presence')
NOTHING_SEEN_RULES = ('paper', 'embed_frame')
EFFICIENTNET_RUNTIMES = ('onnx', 'torch')
POSITIONAL_WEIGHT_RANGE = (1.0, 100.0)     # >= 1: below, the box would count even less
CHOICES = (('detector', DETECTORS), ('embedder', EMBEDDERS), ('nothing_seen', NOTHING_SEEN_RULES),
           ('efficientnet_runtime', EFFICIENTNET_RUNTIMES))


@dataclass
class PerceptionConfig:
    """The choices and paths of a pipeline; the node's parameters of the same names."""

    detector: str = 'threshold'
    embedder: str = 'efficientnet'
    device: str = 'cpu'
    threshold: float = 40.0                 # threshold detector: colour distance to the arena
    min_area_fraction: float = 0.002        # smaller objects are noise
    mean_pixel_threshold: float = 191.25    # sam: the paper's average-pixel rule
    sam_checkpoint: str = ''
    sam_model_type: str = 'vit_b'
    sam_points_per_side: int = 16
    yolo_cfg: str = ''
    yolo_weights: str = ''
    yolo_confidence: float = 0.25
    efficientnet_weights: str = ''          # empty: the ImageNet weights the package ships
    efficientnet_runtime: str = 'onnx'      # 'onnx' (ONNX Runtime, no torch) or 'torch'
    onnx_threads: int = 1                   # ONNX Runtime intra-op threads (0: its default)
    clip_model: str = ''
    dinov2_model: str = ''
    positional_features: bool = False       # append the box's 7 positional features (the "+")
    nothing_seen: str = 'paper'             # no object: 'paper' (-1s) or 'embed_frame'
    view_layout: bool = False               # append the frame's 16 x 12 colour thumbnail
    positional_weight: float = 1.0          # the 7 positional features multiplied by it

    @classmethod
    def names(cls):
        """Return the field names; the node declares one parameter per field."""
        return [f.name for f in fields(cls)]


@dataclass(frozen=True)
class Percept:
    """What one frame gave: the vector, whether an object was seen, and its detection."""

    object_present: bool
    vector: np.ndarray
    detector_name: str
    encoder_name: str
    detection: typing.Any = field(default=None)


def needs_torch(config):
    """Return whether the back-ends ``config`` names run on torch (sam, clip, dinov2, ...)."""
    return (config.detector == 'sam' or config.embedder in ('clip', 'dinov2')
            or (config.embedder == 'efficientnet' and config.efficientnet_runtime == 'torch'))


def make_detector(config):
    """Return the detector ``config.detector`` names, loaded."""
    if config.detector == 'threshold':
        from perception.threshold import ThresholdDetector
        return ThresholdDetector(config.threshold, config.min_area_fraction)
    if config.detector == 'sam':
        from perception.sam import SamDetector
        return SamDetector(config.sam_checkpoint, config.sam_model_type, config.device,
                           config.sam_points_per_side, config.mean_pixel_threshold,
                           config.min_area_fraction)
    if config.detector == 'yolo':
        from perception.yolo import YoloDetector
        return YoloDetector(config.yolo_cfg, config.yolo_weights, config.yolo_confidence,
                            config.device)
    raise ValueError(f"parameter 'detector' is '{config.detector}'; expected one of {DETECTORS}")


def make_embedder(config):
    """Return the embedder ``config.embedder`` names, loaded."""
    if config.embedder == 'efficientnet':
        from perception.efficientnet import EfficientNetEmbedder
        return EfficientNetEmbedder(config.efficientnet_weights, config.device,
                                    runtime=config.efficientnet_runtime,
                                    threads=config.onnx_threads)
    if config.embedder == 'clip':
        from perception.clip import ClipEmbedder
        return ClipEmbedder(config.clip_model, config.device)
    if config.embedder == 'dinov2':
        from perception.dinov2 import Dinov2Embedder
        return Dinov2Embedder(config.dinov2_model, config.device)
    if config.embedder == 'presence':
        from perception.presence import PresenceEmbedder
        return PresenceEmbedder()
    raise ValueError(f"parameter 'embedder' is '{config.embedder}'; expected one of {EMBEDDERS}")


def check_nothing_seen(rule, embedder):
    """Raise ValueError naming the parameter unless ``rule`` suits the embedder named."""
    if rule not in NOTHING_SEEN_RULES:
        raise ValueError(f"parameter 'nothing_seen' is '{rule}'; expected one of "
                         f'{NOTHING_SEEN_RULES}')
    if rule == 'embed_frame' and embedder == 'presence':
        # Its one value says "an object": an embedded empty view would claim one.
        raise ValueError("parameter 'nothing_seen' is 'embed_frame' but embedder 'presence' "
                         'has no image features to embed a view with; use nothing_seen:=paper '
                         'or an image embedder')


def check_positional_weight(weight, has_position):
    """Raise ValueError naming the parameter if the weight is bad or weighs nothing."""
    if not isinstance(weight, (int, float)) or not POSITIONAL_WEIGHT_RANGE[0] <= weight <= \
            POSITIONAL_WEIGHT_RANGE[1]:
        raise ValueError(f"parameter 'positional_weight' is {weight!r}; expected a number in "
                         f'[{POSITIONAL_WEIGHT_RANGE[0]}, {POSITIONAL_WEIGHT_RANGE[1]}]')
    if weight != 1.0 and not has_position:
        raise ValueError(f"parameter 'positional_weight' is {weight} but the vectors have no "
                         'positional features; set positional_features:=true (or use clip)')


def check_view_layout(flag, embedder):
    """Raise ValueError naming the parameter if ``view_layout`` is on for 'presence'."""
    if flag and embedder == 'presence':
        # Its one value says "an object or not"; a thumbnail would make it an image embedder.
        raise ValueError("parameter 'view_layout' is true but embedder 'presence' gives no "
                         'image features; use view_layout:=false or an image embedder')


class Perception:
    """One detector, one embedder, and the options of the module doc."""

    def __init__(self, detector, embedder, positional_features=False, nothing_seen='paper',
                 view_layout=False, positional_weight=1.0):
        """Keep the two back-ends and the options; raises ValueError for a bad option."""
        check_nothing_seen(nothing_seen, embedder.name)
        check_view_layout(view_layout, embedder.name)
        self.view_layout = bool(view_layout)
        self.detector = detector
        self.embedder = embedder
        self.nothing_seen = nothing_seen
        self.positional_features = bool(positional_features)
        # Whether perceive appends the 7 features itself (clip carries them already).
        self._append_position = self.positional_features and not getattr(
            embedder, 'positional', False)
        self._has_position = self._append_position or getattr(embedder, 'positional', False)
        check_positional_weight(positional_weight, self._has_position)
        self.positional_weight = float(positional_weight)

    @classmethod
    def from_config(cls, config):
        """Build the pipeline of a PerceptionConfig; raises ValueError / CheckpointError."""
        for name, allowed in CHOICES:
            value = getattr(config, name)
            if value not in allowed:
                raise ValueError(f"parameter '{name}' is '{value}'; expected one of {allowed}")
        check_nothing_seen(config.nothing_seen, config.embedder)   # before loading anything
        if not isinstance(config.onnx_threads, int) or config.onnx_threads < 0:
            raise ValueError(f"parameter 'onnx_threads' is {config.onnx_threads!r}; expected "
                             'an integer >= 0')
        from perception.embedding import check_device, torch_device
        check_device(config.device)
        if config.device != 'cpu' and needs_torch(config):
            torch_device(config.device)   # fail before loading anything
        check_view_layout(config.view_layout, config.embedder)   # before loading anything
        return cls(make_detector(config), make_embedder(config), config.positional_features,
                   config.nothing_seen, config.view_layout, config.positional_weight)

    @property
    def dimension(self):
        """Return the length of every vector this pipeline gives (+ 7 with positional, ...)."""
        return (self.embedder.dimension + (len(NO_BOX_FEATURES) if self._append_position else 0)
                + (LAYOUT_FEATURES if self.view_layout else 0))

    def embed_object(self, frame, detection):
        """Return the vector of an isolated object: the embedding (+ its box's 7 features)."""
        vector = self.embedder.embed(frame, detection)
        if self._append_position:
            vector = np.concatenate([vector, position_features(detection.box, frame.shape)])
        if self.positional_weight != 1.0:        # the last 7 are the box's (appended or clip's)
            vector = np.asarray(vector, np.float32).copy()
            vector[-len(NO_BOX_FEATURES):] *= np.float32(self.positional_weight)
        if self.view_layout:
            vector = np.concatenate([vector, view_layout(frame)])
        return vector.astype(np.float32, copy=False)

    def embed_empty_view(self, frame):
        """
        Return the 'embed_frame' vector of a view with no object: the whole frame embedded.

        The whole frame is the crop (and the mask, for dinov2); where the vector carries the
        "+" its 7 values are NO_BOX_FEATURES (zeros: there is no box).

        Why the curiosity core stays sound (curiosity_core.competence, .split_rules): they treat
        only the all -1 vector apart (is_nothing_seen: cosine 1 between two of them, 0 with
        anything else). This vector is never that one: with the "+" its 7 zeros are not -1;
        EfficientNet-Lite's features are averages of ReLU6 outputs, >= 0; a CLIP or DINOv2
        embedding within 1e-6 of -1 in all of its 384+ values is not an embedding of an image,
        and perceive raises rather than let one through. So no special rule ever fires: the
        competence exp(-2 (1 - cos)) compares a predicted and an observed vector that are both
        embeddings or, for the prediction, a locally weighted linear fit of them (all -1 only by
        a coincidence of every value), and the variance-of-cosine split sees plain cosines
        between real embeddings, under which empty views of the arena are alike (high cosine,
        low variance) and unlike object views. The cosine stays in [-1, 1] and the competence
        in [e^-4, 1], as for object views. Only a run that mixes the two rules would compare a
        -1 vector with an embedded empty view.
        """
        height, width = frame.shape[:2]
        vector = self.embedder.embed(frame, from_box(frame, 0, 0, width, height, 0.0))
        if self._append_position:
            vector = np.concatenate([vector, NO_BOX_FEATURES])
        elif self._has_position:   # clip: its last 7 are the whole frame's box, not "no box"
            vector = np.concatenate([vector[:-len(NO_BOX_FEATURES)], NO_BOX_FEATURES])
        if self.view_layout:
            vector = np.concatenate([vector, view_layout(frame)])
        vector = vector.astype(np.float32, copy=False)
        if is_nothing_seen(vector):
            raise ValueError(f"embedder '{self.embedder.name}' embedded an empty view as the "
                             'all -1 "nothing seen" vector; the curiosity core would take it '
                             'for no view at all')
        return vector

    def perceive(self, frame):
        """Return the Percept of an RGB uint8 (height, width, 3) frame."""
        detection = self.detector.detect(frame)
        if detection is not None:
            vector = self.embed_object(frame, detection)
        elif self.nothing_seen == 'embed_frame':
            vector = self.embed_empty_view(frame)
        else:
            vector = nothing_seen_vector(self.dimension)
        return Percept(object_present=detection is not None, vector=vector,
                       detector_name=self.detector.name, encoder_name=self.embedder.name,
                       detection=detection)
