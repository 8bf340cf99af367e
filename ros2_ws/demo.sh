#!/usr/bin/env bash
# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# `make demo`: starts the five nodes with `ros2 run`, as a user would in five terminals, shows
# them talking with the ros2 commands, then stops them with Ctrl-C (SIGINT) by pid.
# Until the experiment lands this shows the node graph; the curiosity run comes with its issue.
set -uo pipefail

WS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck disable=SC1091
source "$WS/setup.bash" || exit 1
logs="$(mktemp -d -t curiosity-demo.XXXXXX)"
pids=()

stop_all() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
}
trap stop_all EXIT

step() { printf '\n\033[1m$ %s\033[0m\n' "$*"; }

start() {  # start NAME PKG EXE [args]: one "terminal"
  local name="$1"; shift
  step "ros2 run $*  &   # log: $logs/$name.log"
  ros2 run "$@" >"$logs/$name.log" 2>&1 &
  pids+=($!)
}

echo "ROS_DOMAIN_ID=$ROS_DOMAIN_ID, discovery $ROS_AUTOMATIC_DISCOVERY_RANGE (peers $ROS_STATIC_PEERS)"
start bridge cozmo_bridge bridge
start perception perception perception
start curiosity curiosity_core curiosity --ros-args -p preset:=experiment2 -p seed:=7
start recorder curiosity_core recorder
start wac grounding wac
sleep 3

step "ros2 node list"; ros2 node list
step "ros2 topic list -t"; ros2 topic list -t
step "ros2 topic info /curiosity/interest_tree"; ros2 topic info /curiosity/interest_tree
step "ros2 topic echo --once /cozmo/pose"; timeout 10 ros2 topic echo --once /cozmo/pose
step "ros2 topic echo --once /curiosity/interest_tree"
timeout 10 ros2 topic echo --once /curiosity/interest_tree
step "ros2 topic hz /cozmo/pose   # 3 s"; timeout -s INT 3 ros2 topic hz /cozmo/pose

step "Ctrl-C to every node (SIGINT by pid)"
trap - EXIT
stop_all
for name in bridge perception curiosity recorder wac; do
  printf '\n--- %s ---\n' "$name"; cat "$logs/$name.log"
done
rm -rf "$logs"
