#!/usr/bin/env bash
# The main demo (make run): the thesis's prototype 2 with laser sensors explores map 1 from the
# end of the section-1 corridor for 5 simulated minutes; prints where its report is.
set -euo pipefail
cli=${1:-build/swarmmap}
out=runs/demo-p2-laser-s1-5min
"$cli" run scenarios/thesis/p2-laser-s1-60min.yaml --duration 300 --set name=p2-laser-s1-5min --out "$out"
echo
echo "report: $(cd "$out" && pwd)/report.html"
