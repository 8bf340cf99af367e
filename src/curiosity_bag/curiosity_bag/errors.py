# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The one error of the run-bag package: every reader and tool raises it, naming what is wrong."""


class BagError(Exception):
    """A bag (folder or file) that cannot be used; the message names it and the problem."""
