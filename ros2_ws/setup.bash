# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# source ros2_ws/setup.bash — a shell with the project's venv, the colcon overlay and
# discovery kept on this host. Run ros2_ws/bootstrap.sh (or `make test`) once before. When the
# bootstrap built on a ROS 2 Jazzy install (CURIOSITY_ROS=system), the overlay's setup sources
# that install too.
#
# DDS discovery stays on localhost unless you set it (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST,
# ROS_STATIC_PEERS=127.0.0.1). What you set is kept, exported before or after a first source, or
# given on the line (`ROS_STATIC_PEERS=10.0.0.2 source ros2_ws/setup.bash` keeps it after the
# source). Two or more hosts: docs/two_hosts.md.

_cc_ws="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)"
_cc_root="$(dirname "$_cc_ws")"

if [ ! -x "$_cc_root/.venv/bin/python" ] || [ ! -f "$_cc_ws/install/setup.bash" ]; then
  echo "ros2_ws/setup.bash: the workspace is not built; run $_cc_ws/bootstrap.sh first" >&2
  unset _cc_ws _cc_root _cc_nounset
  return 1 2>/dev/null || exit 1
fi

# A real ROS 2 `ros2` already on PATH stays the one that runs: the venv's shim defers to it.
if [ -z "${CURIOSITY_REAL_ROS2:-}" ] && command -v ros2 >/dev/null 2>&1; then
  _cc_found="$(command -v ros2)"
  case "$_cc_found" in
    "$_cc_root/.venv/"*) ;;
    *) export CURIOSITY_REAL_ROS2="$_cc_found" ;;
  esac
  unset _cc_found
fi

export VIRTUAL_ENV="$_cc_root/.venv"
case ":$PATH:" in *":$VIRTUAL_ENV/bin:"*) ;; *) export PATH="$VIRTUAL_ENV/bin:$PATH" ;; esac
# pip mode: the ROS wheels install their share/ into the venv, so it is the underlay of the
# overlay. system mode (a ROS 2 Jazzy install): the install is, and install/setup.bash below
# sources it; the venv then only holds Python packages.
if [ "$(cut -d' ' -f1 "$VIRTUAL_ENV/.ros-mode" 2>/dev/null)" != system ]; then
  case ":${AMENT_PREFIX_PATH:-}:" in
    *":$VIRTUAL_ENV:"*) ;;
    *) export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;;
  esac
  case ":${CMAKE_PREFIX_PATH:-}:" in
    *":$VIRTUAL_ENV:"*) ;;
    *) export CMAKE_PREFIX_PATH="$VIRTUAL_ENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" ;;
  esac
fi

# colcon's scripts read unset variables: source them without `set -u` (restored after).
case $- in *u*) _cc_nounset=1; set +u ;; *) _cc_nounset=0 ;; esac
# shellcheck disable=SC1091
COLCON_CURRENT_PREFIX="$_cc_ws/install" . "$_cc_ws/install/setup.bash"
[ "$_cc_nounset" = 1 ] && set -u

# No COLCON_DEFAULTS_FILE: exported, it would point every colcon run (a user's own overlay
# workspace too) at our sources. colcon reads ros2_ws/colcon_defaults.yaml by itself when run
# from ros2_ws/; our scripts name it. An older setup.bash exported it: drop that one.
if [ "${COLCON_DEFAULTS_FILE:-}" = "$_cc_ws/colcon_defaults.yaml" ]; then
  unset COLCON_DEFAULTS_FILE
fi
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export ROS_DISTRO="${ROS_DISTRO:-jazzy}"
# A setting given on the source line (`ROS_STATIC_PEERS=... source setup.bash`) would be undone
# when the source ends; exported again from here it stays.
for _cc_var in ROS_DOMAIN_ID ROS_AUTOMATIC_DISCOVERY_RANGE ROS_STATIC_PEERS ROS_DISCOVERY_SERVER \
    ROS_SUPER_CLIENT FASTDDS_BUILTIN_TRANSPORTS FASTRTPS_DEFAULT_PROFILES_FILE; do
  if [ -n "${!_cc_var+x}" ]; then
    _cc_val="${!_cc_var}"; unset "$_cc_var"; export "$_cc_var=$_cc_val"
  fi
done
# Discovery: this host only in a shell that has no setting of its own; a setting is kept (so a
# second source never undoes what was exported after the first).
_cc_wide=0
if [ "${CURIOSITY_KEEP_DISCOVERY:-0}" != 1 ] && [ -z "${ROS_AUTOMATIC_DISCOVERY_RANGE+x}" ] \
    && [ -z "${ROS_STATIC_PEERS+x}" ] && [ -z "${ROS_DISCOVERY_SERVER:-}" ]; then
  export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_STATIC_PEERS=127.0.0.1
elif [ "${ROS_AUTOMATIC_DISCOVERY_RANGE:-SUBNET}" != LOCALHOST ] \
    || [ -n "${ROS_DISCOVERY_SERVER:-}" ] \
    || [ -n "$(printf '%s' "${ROS_STATIC_PEERS:-}" | tr ';' '\n' | grep -vE '^(127\.|localhost$|$)')" ]; then
  _cc_wide=1
  echo "ros2_ws/setup.bash: discovery reaches beyond this host, as your shell sets it:" \
    "ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE-<unset, so SUBNET>}" \
    "ROS_STATIC_PEERS=${ROS_STATIC_PEERS-<unset>}" \
    "${ROS_DISCOVERY_SERVER:+ROS_DISCOVERY_SERVER=$ROS_DISCOVERY_SERVER}" \
    "(docs/two_hosts.md; unset them and source again for this host only)" >&2
fi
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-0}"
# Our Fast DDS profile (faster announcements: see the file); when discovery reaches other hosts
# by static peers, SUBNET or a TCP discovery server (TCPv4:[address]:port), its variant with the
# LARGE_DATA transports (TCP between hosts; not with a UDP discovery server, through which such
# nodes never found each other). A user's own profile wins; sourcing again after changing the
# discovery settings switches between ours.
_cc_profile="$_cc_ws/fastdds_profile.xml"
if [ "$_cc_wide" = 1 ] && { [ -z "${ROS_DISCOVERY_SERVER:-}" ] \
    || [ "${ROS_DISCOVERY_SERVER#TCPv4:}" != "$ROS_DISCOVERY_SERVER" ]; }; then
  _cc_profile="$_cc_ws/fastdds_profile_large_data.xml"
fi
case "${FASTRTPS_DEFAULT_PROFILES_FILE:-}" in
  ""|"$_cc_ws/fastdds_profile.xml"|"$_cc_ws/fastdds_profile_large_data.xml")
    export FASTRTPS_DEFAULT_PROFILES_FILE="$_cc_profile" ;;
esac

unset _cc_ws _cc_root _cc_nounset _cc_var _cc_val _cc_profile _cc_wide
