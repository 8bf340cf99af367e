#!/usr/bin/env bash
# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# `make demo`: experiment 2 of the paper on the simulator, 300 turns, seed 0, through the
# experiment runner (`ros2 run curiosity_bringup experiment`): it starts bridge, perception,
# curiosity, recorder and wac, each its own process on a DDS domain of its own, shows the
# progress, records bags/<run-id>/, asks the WAC evaluation, stops every process it started
# (also on Ctrl-C) and ends by printing where the report is.
# Extra arguments go to the runner, e.g. `bash ros2_ws/demo.sh --turns 100 --seed 3`.
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck disable=SC1091
source "$WS/setup.bash" || exit 1     # before `set -u`: colcon's setup reads unset variables
set -uo pipefail
cd "$WS/.." || exit 1
# exec: Ctrl-C reaches the runner itself, which stops its processes in order.
exec ros2 run curiosity_bringup experiment --preset experiment2 --turns 300 --seed 0 --out bags "$@"
