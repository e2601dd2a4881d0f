#!/usr/bin/env bash
# Runs every benchmark in BUILD/bench and writes the results to bench/results/<name>.json.
set -euo pipefail
build=${1:-build}
mkdir -p bench/results
shopt -s nullglob
for b in "$build"/bench/*_bench; do
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_out="bench/results/$name.json" --benchmark_out_format=json
done
