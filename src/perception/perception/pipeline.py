# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Perception: a frame in, at most one salient object, and its fixed-length sensory vector out.

`Perception.from_config` builds the detector and embedder a configuration names (the node's
parameters); `perceive` runs them. No object is the embedder's vector of -1s, object_present
false. The torch back-ends are imported only when chosen, so threshold + presence needs no torch.
"""

from dataclasses import dataclass, field, fields
import typing

import numpy as np

from curiosity_common.nothing_seen import nothing_seen_vector

DETECTORS = ('threshold', 'sam', 'yolo')
EMBEDDERS = ('efficientnet', 'clip', 'dinov2', 'presence')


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
    clip_model: str = ''
    dinov2_model: str = ''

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
        return EfficientNetEmbedder(config.efficientnet_weights, config.device)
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


class Perception:
    """One detector and one embedder."""

    def __init__(self, detector, embedder):
        """Keep the two back-ends."""
        self.detector = detector
        self.embedder = embedder

    @classmethod
    def from_config(cls, config):
        """Build the pipeline of a PerceptionConfig; raises ValueError / CheckpointError."""
        for name, allowed in (('detector', DETECTORS), ('embedder', EMBEDDERS)):
            value = getattr(config, name)
            if value not in allowed:
                raise ValueError(f"parameter '{name}' is '{value}'; expected one of {allowed}")
        if config.device != 'cpu':
            from perception.embedding import torch_device
            torch_device(config.device)   # fail before loading anything
        return cls(make_detector(config), make_embedder(config))

    @property
    def dimension(self):
        """Return the length of every vector this pipeline gives."""
        return self.embedder.dimension

    def perceive(self, frame):
        """Return the Percept of an RGB uint8 (height, width, 3) frame."""
        detection = self.detector.detect(frame)
        if detection is None:
            vector = nothing_seen_vector(self.embedder.dimension)
        else:
            vector = self.embedder.embed(frame, detection)
        return Percept(object_present=detection is not None, vector=vector,
                       detector_name=self.detector.name, encoder_name=self.embedder.name,
                       detection=detection)
