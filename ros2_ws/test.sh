#!/usr/bin/env bash
# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
#
# `make test`: colcon test of every package (a failing test fails this script), then the
# cross-package tests in test/, then one summary line. Run after ros2_ws/bootstrap.sh.
set -uo pipefail

WS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(dirname "$WS")"
# shellcheck disable=SC1091
source "$WS/setup.bash" || exit 1
# Tests get a DDS domain of their own (0 is where users run their nodes) and stay on this host.
export ROS_DOMAIN_ID="${CURIOSITY_TEST_DOMAIN_ID:-$((100 + $$ % 100))}"
export CURIOSITY_TEST_DOMAIN_ID="$ROS_DOMAIN_ID"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_STATIC_PEERS=127.0.0.1
unset ROS_DISCOVERY_SERVER ROS_SUPER_CLIENT FASTDDS_BUILTIN_TRANSPORTS
# The one-host profile, whatever profile the shell's settings chose.
export FASTRTPS_DEFAULT_PROFILES_FILE="$WS/fastdds_profile.xml"
results="$ROOT/test-results"
mkdir -p "$results"

echo "== colcon test (packages in src/, ROS_DOMAIN_ID=$ROS_DOMAIN_ID) =="
# The workspace's defaults (base paths ../src) named for these two runs only: setup.bash does
# not export them (they would capture every colcon run, a test's own overlay build too).
defaults="$WS/colcon_defaults.yaml"
(cd "$WS" && COLCON_DEFAULTS_FILE="$defaults" colcon test --event-handlers console_direct- summary+)
colcon_rc=$?
(cd "$WS" && COLCON_DEFAULTS_FILE="$defaults" colcon test-result --verbose) | tee "$results/colcon-summary.txt"
colcon_line="$(grep -E '^Summary:' "$results/colcon-summary.txt" | tail -1)"

echo
echo "== cross-package tests (test/) =="
(cd "$ROOT" && python -m pytest test -q -p no:cacheprovider --junitxml="$results/test.xml")
pytest_rc=$?

python - "$WS/build" "$results/test.xml" "$colcon_rc" "$pytest_rc" <<'PY'
import pathlib, sys, xml.etree.ElementTree as ET
build, cross, colcon_rc, pytest_rc = sys.argv[1:]
passed = failed = skipped = 0
files = list(pathlib.Path(build).glob('*/pytest.xml')) + [pathlib.Path(cross)]
for f in files:
    if not f.exists():
        continue
    for suite in ET.parse(f).getroot().iter('testsuite'):
        n = int(suite.get('tests', 0))
        bad = int(suite.get('failures', 0)) + int(suite.get('errors', 0))
        skip = int(suite.get('skipped', 0))
        passed += n - bad - skip; failed += bad; skipped += skip
print()
print(f'colcon test rc={colcon_rc}, cross-package pytest rc={pytest_rc}')
print(f'make test: {passed} passed, {failed} failed, {skipped} skipped')
PY
if [ "$colcon_rc" != 0 ] || [ "$pytest_rc" != 0 ]; then
  exit 1
fi
