# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The `presence` embedder: the paper's baseline, 1 when an object is in view, else -1."""

import numpy as np


class PresenceEmbedder:
    """One number: 1 for an object (whatever it looks like); the pipeline gives -1 for none."""

    name = 'presence'
    dimension = 1

    def embed(self, frame, detection):
        """Return [1.0]."""
        return np.ones(1, dtype=np.float32)
