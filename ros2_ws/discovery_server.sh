#!/usr/bin/env bash
# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# bash ros2_ws/discovery_server.sh [--tcp] [ADDRESS] [PORT] — a Fast DDS discovery server
# (server id 0) listening on ADDRESS:PORT (default 0.0.0.0:11811, or 42100 with --tcp), for
# graphs across several hosts (docs/two_hosts.md). Every node's shell then sets
# ROS_DISCOVERY_SERVER=ADDRESS:PORT, or with --tcp ROS_DISCOVERY_SERVER=TCPv4:[ADDRESS]:PORT
# (discovery and data over TCP: frames that survive a lossy link).
# The pip wheels ship the server's binary without a library path; this sets it. A ROS 2 Jazzy
# install's own `fastdds discovery` is used where the bootstrap built on one.
set -euo pipefail
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
VENV="$(dirname "$WS")/.venv"
tcp=0
if [ "${1:-}" = --tcp ]; then tcp=1; shift; fi
address="${1:-0.0.0.0}"
if [ "$tcp" = 1 ]; then
  port="${2:-42100}"
  listen=(--tcp-address "$address" --tcp-port "$port")
  client="TCPv4:[<this host's address>]:$port"
else
  port="${2:-11811}"
  listen=(--udp-address "$address" --udp-port "$port")
  client="<this host's address>:$port"
fi
if [ "$(cut -d' ' -f1 "$VENV/.ros-mode" 2>/dev/null)" = system ] && command -v fastdds >/dev/null; then
  exec fastdds discovery --server-id 0 "${listen[@]}"
fi
server="$VENV/bin/fast-discovery-server"
if [ ! -x "$server" ]; then
  echo "ros2_ws/discovery_server.sh: $server not found; run ros2_ws/bootstrap.sh first" >&2
  exit 1
fi
site="$(echo "$VENV"/lib/python3.*/site-packages)"
libs="$VENV/lib:$site/ros_fastrtps.libs:$site/ros_rmw_fastrtps_cpp.libs"
echo "discovery server on $address:$port$([ "$tcp" = 1 ] && echo ' (TCP)'): on every host, ROS_DISCOVERY_SERVER=$client"
LD_LIBRARY_PATH="$libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$server" -i 0 "${listen[@]}"
