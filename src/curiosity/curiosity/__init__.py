# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
