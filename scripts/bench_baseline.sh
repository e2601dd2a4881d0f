#!/usr/bin/env bash
# Old code against new, built rather than copied: builds BENCH (default planning_maps_bench) from
# this checkout's bench/ source against the library of BASELINE (a commit, default fb9895c, the
# commit before issue 14 item 34's speed work) in a temporary git worktree, builds the same bench
# in BUILD (default build) from the checkout, then runs the two binaries RUNS times (default 2)
# in alternating order, each pinned to CPU 0, and prints per benchmark the medians of both and
# baseline/current (> 1: the current code is faster), with the load average before each run.
# The bench must only use what BASELINE has (planning_maps_bench leaves out its jps_modes with
# SWARMMAP_BENCH_NO_JUMP_MODES). Extra arguments go to both binaries (e.g.
# --benchmark_filter='rooms64/').
# Usage: scripts/bench_baseline.sh [-c BASELINE] [-b BENCH] [-r RUNS] [-B BUILD] [-- bench args]
set -euo pipefail
baseline=fb9895c bench=planning_maps_bench runs=2 build=build
while getopts "c:b:r:B:" opt; do
  case $opt in
    c) baseline=$OPTARG ;;
    b) bench=$OPTARG ;;
    r) runs=$OPTARG ;;
    B) build=$OPTARG ;;
    *) echo "usage: $0 [-c BASELINE] [-b BENCH] [-r RUNS] [-B BUILD] [-- bench args]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
root=$(git rev-parse --show-toplevel)
cd "$root"
src=bench/$bench.cpp
[[ -f $src ]] || { echo "$0: $src does not exist" >&2; exit 2; }
commit=$(git rev-parse --verify "$baseline^{commit}")
tmp=$(mktemp -d /tmp/swarmmap-baseline.XXXXXX)
base=$tmp/base
cleanup() { git worktree remove --force "$base" >/dev/null 2>&1 || true; rm -rf "$tmp"; }
trap cleanup EXIT
git worktree add --detach "$base" "$commit" >/dev/null
cp "$src" "$base/$src"  # the same bench source on both sides
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
jobs=${JOBS:-2}
echo "== building $bench at ${commit:0:7} (baseline) in $tmp" >&2
# The build sits inside the worktree as build/ does in a checkout, and ccache takes paths
# relative to the temporary directory, so files unchanged since BASELINE hit the cache.
(
  export CCACHE_BASEDIR=$tmp CCACHE_NOHASHDIR=1
  cmake -S "$base" -B "$base/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS=-DSWARMMAP_BENCH_NO_JUMP_MODES >/dev/null
  cmake --build "$base/build" -j"$jobs" --target "$bench" >/dev/null
)
echo "== building $bench in $build (current)" >&2
cmake --build "$build" -j"$jobs" --target "$bench" >/dev/null
export SWARMMAP_DATASETS=${SWARMMAP_DATASETS:-$root/../shared/datasets}
out=$tmp/out
mkdir -p "$out"
for ((i = 0; i < runs; ++i)); do
  order=(base cur)
  ((i % 2)) && order=(cur base)
  for side in "${order[@]}"; do
    bin=$build/bench/$bench
    [[ $side == base ]] && bin=$base/build/bench/$bench
    echo "== run $i $side: load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%H:%M:%S) UTC" >&2
    taskset -c 0 "$bin" --benchmark_format=json "$@" >"$out/$side.$i.json"
  done
done
python3 - "$out" "$runs" <<'PY'
import json, statistics, sys
out, runs = sys.argv[1], int(sys.argv[2])
def load(side):
    per = {}
    for i in range(runs):
        for b in json.load(open(f"{out}/{side}.{i}.json"))["benchmarks"]:
            if "median_us" in b:
                per.setdefault(b["name"].split("/iterations")[0], []).append(b)
    return per
base, cur = load("base"), load("cur")
print(f"{'benchmark':32} {'base median us':>16} {'cur median us':>16} {'base/cur':>10}  mismatches")
for name, cs in cur.items():
    if name not in base:
        continue
    bm = statistics.median(b["median_us"] for b in base[name])
    cm = statistics.median(b["median_us"] for b in cs)
    ratios = [b["median_us"] / c["median_us"] for b, c in zip(base[name], cs)]
    mm = sum(b["mismatches"] for b in base[name] + cs)
    print(f"{name:32} {bm:16.3f} {cm:16.3f} {statistics.median(ratios):10.2f}  {int(mm)}"
          f"  (per run: {', '.join(f'{r:.2f}' for r in ratios)})")
PY
