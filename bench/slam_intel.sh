#!/usr/bin/env bash
# The Intel Research Lab benchmark of issue 11 (docs/slam.md): the whole log replayed on one
# core, scored on the Kummerle et al. 2009 relations, with wall time, CPU time and peak RSS
# from /usr/bin/time -v. Usage: bench/slam_intel.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/runs/bench-slam-intel}"
data="$root/../shared/datasets/radish"
echo "date $(date -u +%Y-%m-%dT%H:%M:%SZ)"
echo "loadavg $(cat /proc/loadavg)"
echo "cpu $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
/usr/bin/time -v -o "$out.time" taskset -c 0 "$build/swarmmap" replay --quiet \
  "$data/intel.clf.bz2" --relations "$data/intel.relations" --out "$out"
grep -E "Elapsed|User time|System time|Percent of CPU|Maximum resident" "$out.time"
echo "loadavg $(cat /proc/loadavg)"
