#!/usr/bin/env bash
# The main demo (make run). Prints where its report is.
set -euo pipefail
cli=${1:-build/swarmmap}
"$cli" version
