#!/usr/bin/env bash
# `make fuzz`: runs every libFuzzer target (build-fuzz/fuzz/fuzz_NAME, clang, ASan + UBSan) for
# FUZZ_SECONDS each (default 60) on its corpus fuzz/corpus/NAME, and prints per target the
# executions run, the corpus growth and the crashes found. New inputs go to build-fuzz/corpus/NAME;
# FUZZ_MERGE=1 merges those that add coverage into fuzz/corpus/NAME (to commit). A crash's input
# is left in build-fuzz/crashes/NAME/: fix it, then copy it into fuzz/corpus/NAME so that
# `make test` replays it for ever.
set -uo pipefail
build=${1:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
printf '%-14s %12s %8s %8s %s\n' target executions corpus crashes "(${seconds} s each)"
for exe in "$build"/fuzz/fuzz_*; do
  name=$(basename "$exe"); name=${name#fuzz_}
  work="$build/corpus/$name" crashes="$build/crashes/$name"
  mkdir -p "$work" "$crashes"
  log="$build/fuzz-$name.log"
  # -rss_limit_mb/-malloc_limit_mb: an input that makes a loader allocate more than 2 GiB is a
  # finding (sizes must be checked against the data before allocating).
  "$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$crashes/" "$work" "$root/fuzz/corpus/$name" \
    >"$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  found=$(find "$crashes" -type f | wc -l)
  units=$(find "$work" -type f | wc -l)
  printf '%-14s %12s %8s %8s\n' "$name" "${execs:-?}" "+$units" "$found"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    echo "  $name: finding, see $log and $crashes/" >&2
  fi
  if [ "${FUZZ_MERGE:-0}" = 1 ]; then
    "$exe" -merge=1 "$root/fuzz/corpus/$name" "$work" >>"$log" 2>&1
  fi
done
exit $status
