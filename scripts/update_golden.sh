#!/usr/bin/env bash
# update_golden.sh [BUILD_DIR]: accept a change of results on purpose. Reruns the golden-output
# runs (tests/golden_outputs_test.cpp) with the current build and rewrites tests/golden/*.sha256;
# commit them with the reason for the change (docs/determinism.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
[[ -x "$build/cli_tests" ]] || { echo "$0: $build/cli_tests not built (make build first)" >&2; exit 2; }
SWARMMAP_UPDATE_GOLDEN=1 "$build/cli_tests" --gtest_filter='GoldenOutputs.*'
git -C "$root" --no-pager diff --stat -- tests/golden || true
