#!/usr/bin/env bash
# The main demo (make run): the thesis's three-robot team run on map 1. Three robots explore for
# 2 minutes, send their maps to the fusion node over the simulated radio, receive the merged
# map and the checkpoint, plan and drive there. Prints whether each reached it and where the
# report is.
set -euo pipefail
cli=${1:-build/swarmmap}
out=runs/demo-team-map1
"$cli" run scenarios/team-map1.yaml --out "$out"
echo
echo "report: $(cd "$out" && pwd)/report.html"
