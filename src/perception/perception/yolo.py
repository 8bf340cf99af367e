# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `yolo` detector: YOLOv4 from local darknet .cfg/.weights; the most confident box.

As in the paper, YOLO only says that an object is there and where: the label is ignored and the
detection of highest confidence (objectness x best class probability) is kept when it reaches
``confidence``. The frame is resized to the network's input (darknet's default for YOLOv4,
no letterbox). See perception.darknet for why this is not OpenCV DNN.
"""

import cv2
import numpy as np

from perception.checkpoints import CheckpointError, require_file
from perception.darknet import build, DarknetError
from perception.detection import from_box
from perception.embedding import torch_device

CFG_EXPECTED = 'a darknet network file (.cfg, e.g. yolov4.cfg)'
WEIGHTS_EXPECTED = 'the darknet weights of that network (.weights, e.g. yolov4.weights)'


class YoloDetector:
    """The most confident darknet YOLO box, label ignored."""

    name = 'yolo'

    def __init__(self, cfg_path, weights_path, confidence=0.25, device='cpu'):
        """Build the network of ``cfg_path`` with the weights of ``weights_path``."""
        if not 0 <= confidence <= 1:
            raise ValueError(f"parameter 'yolo_confidence' is {confidence}; expected in [0, 1]")
        self.confidence = float(confidence)
        self.device = torch_device(device)
        require_file('yolo_cfg', cfg_path, CFG_EXPECTED)
        require_file('yolo_weights', weights_path, WEIGHTS_EXPECTED)
        with open(cfg_path, 'rb') as stream:
            cfg = stream.read()
        with open(weights_path, 'rb') as stream:
            weights = stream.read()
        try:
            self.model = build(cfg, weights).to(self.device)
        except DarknetError as error:
            # The weights' length is what tells a wrong pair apart from a broken cfg.
            weights_side = str(error).startswith('weights')
            raise CheckpointError(
                'yolo_weights' if weights_side else 'yolo_cfg',
                weights_path if weights_side else cfg_path,
                WEIGHTS_EXPECTED if weights_side else CFG_EXPECTED, str(error)) from None

    def detect(self, frame):
        """Return the Detection of the most confident box, or None below ``confidence``."""
        import torch
        net = self.model
        resized = cv2.resize(frame, (net.width, net.height), interpolation=cv2.INTER_LINEAR)
        x = torch.from_numpy(resized.transpose(2, 0, 1)[None].astype(np.float32) / 255.0)
        with torch.inference_mode():
            rows = net(x.to(self.device))
        if len(rows) == 0:
            return None
        scores = rows[:, 4] * rows[:, 5:].max(dim=1).values
        best = int(torch.argmax(scores))
        score = float(scores[best])
        if score < self.confidence:
            return None
        cx, cy, w, h = (float(v) for v in rows[best, :4])
        height, width = frame.shape[:2]
        return from_box(frame, (cx - w / 2) * width, (cy - h / 2) * height,
                        (cx + w / 2) * width, (cy + h / 2) * height, score)
