# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `yolo` detector: YOLOv4 through OpenCV DNN from local darknet .cfg/.weights files.

As in the paper, YOLO only says that an object is there and where: the label is ignored and the
detection of highest confidence (objectness x best class probability) is kept when it reaches
``confidence``. The frame is resized to the network's input (darknet's default for YOLOv4, no
letterbox). OpenCV's [yolo] layer already multiplies the class probabilities by the objectness
and zeroes products below the layer's own ``thresh`` (0.2 unless the .cfg says otherwise), so a
``confidence`` below that threshold admits nothing more.

OpenCV's darknet importer does not check that the .weights file is long enough (it leaves the
missing weights uninitialised), so the file's length is checked here against the weights that
OpenCV built from the .cfg.
"""

import os

import cv2
import numpy as np

from perception.checkpoints import CheckpointError, require_file
from perception.detection import from_box

CFG_EXPECTED = 'a darknet network file (.cfg, e.g. yolov4.cfg)'
WEIGHTS_EXPECTED = 'the darknet weights of that network (.weights, e.g. yolov4.weights)'
NMS_OVERLAP = 0.45                  # IoU above which NMS drops the less confident box
WEIGHTED_LAYERS = ('Convolution', 'InnerProduct', 'BatchNorm')   # what the .weights fill


def dnn_backend(device):
    """Return OpenCV DNN's (backend, target) of the 'device' parameter, or raise naming it."""
    if device == 'cpu':
        return cv2.dnn.DNN_BACKEND_OPENCV, cv2.dnn.DNN_TARGET_CPU
    if device != 'cuda' and not str(device).startswith('cuda:'):
        raise ValueError(f"parameter 'device' is '{device}'; expected one of ('cpu', 'cuda')")
    count = cv2.cuda.getCudaEnabledDeviceCount()
    targets = cv2.dnn.getAvailableTargets(cv2.dnn.DNN_BACKEND_CUDA)
    if count <= 0 or cv2.dnn.DNN_TARGET_CUDA not in targets:
        raise ValueError(
            f"parameter 'device' is '{device}' but OpenCV {cv2.__version__} has no CUDA DNN "
            'backend here (the PyPI opencv-python wheels are CPU-only; CUDA needs an OpenCV '
            'built with CUDA and cuDNN); use device:=cpu for the yolo detector')
    index = int(device.split(':')[1]) if ':' in device else 0
    if not 0 <= index < count:
        raise ValueError(f"parameter 'device' is '{device}' but OpenCV sees {count} CUDA "
                         'device(s)')
    cv2.cuda.setDevice(index)
    return cv2.dnn.DNN_BACKEND_CUDA, cv2.dnn.DNN_TARGET_CUDA


def input_size(cfg_path):
    """Return the (width, height) of the .cfg's [net] section, read as OpenCV reads it."""
    size, in_net = {'width': 416, 'height': 416}, False
    with open(cfg_path, encoding='utf-8', errors='replace') as stream:
        for line in stream:
            # OpenCV drops every space and control character before parsing a line.
            line = ''.join(c for c in line if ' ' < c <= 'z')
            if line.startswith('['):
                in_net = line == '[net]'
            elif in_net and '=' in line:
                key, value = line.split('=', 1)
                if key in size and value.isdigit():
                    size[key] = int(value)
    return size['width'], size['height']


def header_bytes(weights_path):
    """Return the length of a .weights file's header: 3 int32, then a 64- or 32-bit 'seen'."""
    with open(weights_path, 'rb') as stream:
        version = np.frombuffer(stream.read(8).ljust(8, b'\0'), np.int32)
    return 20 if version[0] * 10 + version[1] >= 2 else 16


def opencv_reason(error):
    """Return the short reason of a cv2.error (its message without file, line and version)."""
    return getattr(error, 'err', '') or str(error).strip().splitlines()[-1]


class YoloDetector:
    """The most confident darknet YOLO box through OpenCV DNN, label ignored."""

    name = 'yolo'

    def __init__(self, cfg_path, weights_path, confidence=0.25, device='cpu'):
        """Load the network of ``cfg_path`` with ``weights_path`` and run it once."""
        if not 0 <= confidence <= 1:
            raise ValueError(f"parameter 'yolo_confidence' is {confidence}; expected in [0, 1]")
        self.confidence = float(confidence)
        backend, target = dnn_backend(device)
        require_file('yolo_cfg', cfg_path, CFG_EXPECTED)
        require_file('yolo_weights', weights_path, WEIGHTS_EXPECTED)
        self.width, self.height = input_size(cfg_path)
        try:
            self.net = cv2.dnn.readNetFromDarknet(cfg_path, weights_path)
        except cv2.error as error:
            raise CheckpointError('yolo_cfg', cfg_path, CFG_EXPECTED,
                                  f'OpenCV cannot read this network: {opencv_reason(error)}'
                                  ) from None
        self._check_weights_length(cfg_path, weights_path)
        self.net.setPreferableBackend(backend)
        self.net.setPreferableTarget(target)
        self.outputs = self.net.getUnconnectedOutLayersNames()
        kinds = {self.net.getLayer(name).type for name in self.outputs}
        if kinds != {'Region'}:
            raise CheckpointError('yolo_cfg', cfg_path, CFG_EXPECTED,
                                  f'its outputs {self.outputs} are no YOLO detections: the '
                                  'network must end in [yolo] layers')
        # One forward now, so that a network OpenCV cannot run stops the node at start-up.
        try:
            self._rows(np.zeros((self.height, self.width, 3), np.uint8))
        except cv2.error as error:
            raise CheckpointError(
                'yolo_cfg', cfg_path, CFG_EXPECTED,
                f'OpenCV cannot run this network: {opencv_reason(error)} (a usual cause: the '
                'filters of the convolution before a [yolo] layer are not (classes + 5) x its '
                'number of masks)'
            ) from None

    def _check_weights_length(self, cfg_path, weights_path):
        """Raise CheckpointError unless the file holds exactly the weights the .cfg needs."""
        needed = 0
        for name in self.net.getLayerNames():
            layer = self.net.getLayer(name)
            if layer.type in WEIGHTED_LAYERS:
                needed += sum(blob.size for blob in layer.blobs)
        header = header_bytes(weights_path)
        held = os.path.getsize(weights_path) - header
        if held != 4 * needed:
            what = 'truncated, or' if held < 4 * needed else 'longer:'
            raise CheckpointError(
                'yolo_weights', weights_path, WEIGHTS_EXPECTED,
                f'{what} the weights of another network: it holds {max(held, 0)} bytes after '
                f'its {header}-byte header, the network of {cfg_path} needs {needed} float32 '
                f'({4 * needed} bytes)')

    def _rows(self, frame):
        """Return the network's detections on ``frame``: rows (cx, cy, w, h, obj, scores...)."""
        blob = cv2.dnn.blobFromImage(frame, 1 / 255.0, (self.width, self.height),
                                     swapRB=False, crop=False)   # frames are RGB, as darknet's
        self.net.setInput(blob)
        return np.concatenate(self.net.forward(self.outputs))   # one row per anchor and cell

    def detect(self, frame):
        """Return the Detection of the most confident box, or None below ``confidence``."""
        rows = self._rows(frame)
        scores = rows[:, 5:].max(axis=1)      # objectness x class probability, by OpenCV
        candidates = np.flatnonzero((scores > 0) & (scores >= self.confidence))
        if len(candidates) == 0:
            return None
        height, width = frame.shape[:2]
        cx, cy, w, h = (rows[candidates, i] for i in range(4))
        boxes = np.stack([(cx - w / 2) * width, (cy - h / 2) * height, w * width, h * height], 1)
        # YOLO's usual NMS; it never drops the most confident box, which is the one kept.
        kept = np.ravel(cv2.dnn.NMSBoxes(boxes.tolist(), scores[candidates].tolist(),
                                         0.0, NMS_OVERLAP))
        if len(kept) == 0:
            return None
        best = int(kept[np.argmax(scores[candidates][kept])])
        x, y, w, h = boxes[best]
        return from_box(frame, x, y, x + w, y + h, float(scores[candidates][best]))
