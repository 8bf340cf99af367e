#!/usr/bin/env bash
# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# One bootstrap for the whole project: .venv (Python 3.11) with the pinned dependencies,
# the CMake path fix for the ROS message wheels, the `ros2` command shim, and a colcon build
# of src/ into ros2_ws/install. Each step is skipped when its inputs did not change, so a second
# run with nothing changed takes seconds.
#
#   ros2_ws/bootstrap.sh                   set up / bring up to date (every group)
#   ros2_ws/bootstrap.sh --without models  leave out the optional torch group (~5 GB): the
#                                          default perception runs, CLIP/DINOv2/SAM and their
#                                          tests do not (same as CURIOSITY_WITHOUT=models)
#   ros2_ws/bootstrap.sh --relock          rewrite ros2_ws/constraints.txt from the current .venv
#   ros2_ws/bootstrap.sh --rebuild         force the colcon build
set -euo pipefail

WS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(dirname "$WS")"
VENV="$ROOT/.venv"
REQ="$WS/requirements.txt"
CON="$WS/constraints.txt"
PY="${PYTHON:-python3.11}"

pip_q() {  # pip, quiet on success; on failure its output (less the index noise) and a stop
  local log; log="$(mktemp)"
  if ! "$VPY" -m pip "$@" >"$log" 2>&1; then
    grep -v "is neither a file nor a directory" "$log" >&2; rm -f "$log"; die "pip $* failed"
  fi
  rm -f "$log"
}
say() { printf '[bootstrap] %s\n' "$*"; }
die() { printf '[bootstrap] error: %s\n' "$*" >&2; exit 1; }

relock=0; rebuild=0; without="${CURIOSITY_WITHOUT:-}"
while [ $# -gt 0 ]; do
  case "$1" in
    --relock) relock=1 ;;
    --rebuild) rebuild=1 ;;
    --without) [ $# -ge 2 ] || die "--without needs a group (models)"; without="$2"; shift ;;
    --without=*) without="${1#--without=}" ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) die "unknown option '$1' (try --help)" ;;
  esac
  shift
done
# Only the model group is optional; anything else left out would break the build or the nodes.
case "$without" in
  ""|models) ;;
  *) die "--without '$without': only the group 'models' is optional" ;;
esac
# A lock written from a light venv would drop the model group's pins for everyone.
[ "$relock" = 0 ] || [ -z "$without" ] || die "--relock pins every group: run it without --without"
if [ "$without" = models ]; then
  groups=(ros rest); nodeps=(nodeps)
else
  groups=(models ros rest); nodeps=(nodeps models_nodeps)
fi

# --- 1. Python 3.11: the ROS 2 Jazzy wheels on PyPI are built for cp311 only. ---------------
if ! command -v "$PY" >/dev/null 2>&1; then
  die "'$PY' not found. This project needs CPython 3.11 (the ROS 2 Jazzy wheels are cp311 only); install it or set PYTHON=/path/to/python3.11"
fi
ver="$("$PY" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
[ "$ver" = "3.11" ] || die "'$PY' is Python $ver; this project needs Python 3.11 (the ROS 2 Jazzy wheels are cp311 only). Set PYTHON=/path/to/python3.11"
"$PY" -c 'import venv, ensurepip' 2>/dev/null || die "'$PY' lacks the venv/ensurepip modules (Debian: apt-get install python3.11-venv)"

if [ ! -x "$VENV/bin/python" ]; then
  say "creating $VENV"
  "$PY" -m venv "$VENV"
fi
VPY="$VENV/bin/python"
export VIRTUAL_ENV="$VENV" PATH="$VENV/bin:$PATH"
export PIP_DISABLE_PIP_VERSION_CHECK=1

if [ "$relock" = 1 ]; then
  "$VPY" "$WS/venv_tools.py" lock > "$CON.new" && mv "$CON.new" "$CON"
  say "wrote $CON ($(grep -vc '^#' "$CON") pins)"
  exit 0
fi

# --- 2. Dependencies, pinned by constraints.txt, installed group by group. --------------------
SHIM="$ROOT/tools/ros2cli"
dep_hash="$( (cat "$REQ" "$CON" "$SHIM/pyproject.toml" 2>/dev/null; echo "without=$without") \
  | sha256sum | cut -c1-16)"
if [ "$(cat "$VENV/.deps-stamp" 2>/dev/null)" != "$dep_hash" ]; then
  t0=$SECONDS
  [ -z "$without" ] || say "leaving out the group '$without' (an existing .venv keeps what it has)"
  for group in "${groups[@]}"; do
    mapfile -t pkgs < <("$VPY" "$WS/venv_tools.py" group "$REQ" "$group")
    say "installing group '$group' (${#pkgs[@]} packages)..."
    tg=$SECONDS
    pip_q install -q -c "$CON" "${pkgs[@]}"
    say "  group '$group' done in $((SECONDS - tg)) s"
  done
  for group in "${nodeps[@]}"; do
    mapfile -t pkgs < <("$VPY" "$WS/venv_tools.py" group "$REQ" "$group")
    pip_q install -q --no-deps -c "$CON" "${pkgs[@]}"
  done
  # The ros2 command shim, into this venv only (it defers to a real ROS 2 `ros2` when one exists).
  pip_q install -q --no-deps --no-build-isolation -e "$SHIM"
  "$VPY" -m pip check >/dev/null || { "$VPY" -m pip check; die "pip check found broken requirements"; }
  echo "$dep_hash" > "$VENV/.deps-stamp"
  rm -f "$WS/.stamp-build"
  say "dependencies installed in $((SECONDS - t0)) s"
fi

# --- 3. CMake path fix: the message wheels' exported CMake files name the wheel builder's -----
#        Python; point them at this venv's Python and numpy include dirs (idempotent).
"$VPY" "$WS/venv_tools.py" fix-cmake "$VENV"

# The venv is the underlay prefix of the overlay (the ROS wheels install their share/ there);
# like any ROS prefix it gets a local_setup script, which also keeps colcon-ros from warning.
for sh in sh bash; do
  [ -f "$VENV/local_setup.$sh" ] || cat > "$VENV/local_setup.$sh" <<'SETUP'
# Written by ros2_ws/bootstrap.sh: this venv as a ROS 2 prefix (the underlay of ros2_ws/install).
_venv_prefix="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)"
case ":${AMENT_PREFIX_PATH:-}:" in *":$_venv_prefix:"*) ;; *) export AMENT_PREFIX_PATH="$_venv_prefix${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;; esac
case ":${CMAKE_PREFIX_PATH:-}:" in *":$_venv_prefix:"*) ;; *) export CMAKE_PREFIX_PATH="$_venv_prefix${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" ;; esac
unset _venv_prefix
SETUP
done

# --- 4. colcon build of src/ (skipped when no source changed since the last good build). ------
export AMENT_PREFIX_PATH="$VENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export CMAKE_PREFIX_PATH="$VENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
# The sources: what git would track under src/ (ignored caches do not count), else every file.
if git -C "$ROOT" rev-parse --git-dir >/dev/null 2>&1; then
  list_src() { git -C "$ROOT" ls-files -co --exclude-standard -z src | (cd "$ROOT" && xargs -0 -r stat -c '%n %Y %s'); }
else
  list_src() { (cd "$ROOT" && find src -type f ! -path '*/__pycache__/*' ! -path '*/.pytest_cache/*' -printf '%p %T@ %s\n'); }
fi
src_hash="$(list_src | sort | sha256sum | cut -c1-16)"
if [ "$rebuild" = 1 ] || [ "$(cat "$WS/.stamp-build" 2>/dev/null)" != "$src_hash" ] || [ ! -f "$WS/install/setup.bash" ]; then
  say "colcon build (src/ changed)"
  t0=$SECONDS
  # (bytecode on, so that the installed packages get their .pyc files and setuptools is quiet)
  (cd "$WS" && env -u PYTHONDONTWRITEBYTECODE COLCON_DEFAULTS_FILE="$WS/colcon_defaults.yaml" \
      "$VENV/bin/colcon" build \
      --base-paths "$ROOT/src" \
      --cmake-args -DPython3_EXECUTABLE="$VPY" -DPYTHON_EXECUTABLE="$VPY" -DBUILD_TESTING=ON) \
    || die "colcon build failed; see $WS/log/latest_build"
  echo "$src_hash" > "$WS/.stamp-build"
  say "built in $((SECONDS - t0)) s"
fi
say "ready: source ros2_ws/setup.bash"
