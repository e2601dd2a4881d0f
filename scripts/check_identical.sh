#!/usr/bin/env bash
# check_identical.sh BASE_BIN NEW_BIN [SCENARIO ...]
#
# Proof that a refactor changed nothing: runs every scenario under scenarios/ (recursively, or
# the ones given) with both swarmmap binaries and compares every file of the two run directories
# byte for byte. Exit 0 when all are identical, 1 naming each file that differs, 2 on bad usage.
#
# What is not compared byte for byte, and why:
#   metrics.json         wall_time_s and real_time_factor are deleted (jq) before the diff;
#                        a key only the new binary writes (a new metric: metrics.json's keys
#                        are only ever added, docs/metrics.md) is listed, not failed, and left
#                        out of the diff; STRICT_NEW=1 fails it. Every baseline key must be there
#                        with the same value;
#   report.html          the "wall time" and "real-time factor" rows are deleted (sed), so are
#                        the per-robot table's rows of metrics keys only the new binary writes
#                        (above), and the
#                        "Scenario (resolved)" section, which is the text of
#                        scenario.resolved.yaml, is compared through that file (below);
#   scenario.resolved.yaml  compared as YAML: every setting of the baseline must be present in
#                        the new file with the same value; settings only the new binary knows
#                        (a new key, written with its default) are listed, not failed. A new key
#                        whose default changed behaviour shows up in every other file anyway.
#   stdout of `run`      the "simulated in ... real time" line and the run directory line are
#                        dropped.
#   a file only the new binary writes (a new output, such as viewer.jsonl) is listed, not
#                        failed; STRICT_NEW=1 fails it. A file only the baseline wrote fails.
#
# Durations (to keep the whole check to a few minutes on a loaded 2-core machine): a scenario
# longer than CAP_S (default 60 s) is run with --duration CAP_S, except the missions below, whose
# phases are shortened instead so that every phase (explore, share, plan, follow) still runs:
#   return-to-start-s1        explore 120 s, follow at most 300 s (the run ends when done)
#   team-map1*                explore 60 s, share 60 s, follow at most 300 s
# Override with CAP_S=... ; JOBS=N runs N scenarios at once (default 2). KEEP=1 keeps the run
# directories (printed at the end).
set -euo pipefail

usage() {
  echo "usage: $0 BASE_BIN NEW_BIN [SCENARIO.yaml ...]" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage
BASE=$(readlink -f "$1")
NEW=$(readlink -f "$2")
shift 2
[[ -x "$BASE" ]] || { echo "$0: $BASE is not an executable" >&2; exit 2; }
[[ -x "$NEW" ]] || { echo "$0: $NEW is not an executable" >&2; exit 2; }
for tool in jq python3 sed cmp; do
  command -v "$tool" >/dev/null || { echo "$0: needs $tool" >&2; exit 2; }
done
python3 -c 'import yaml' 2>/dev/null || { echo "$0: needs python3 with PyYAML" >&2; exit 2; }

ROOT=$(cd "$(dirname "$0")/.." && pwd)
CAP_S=${CAP_S:-60}
JOBS=${JOBS:-2}
if [[ $# -gt 0 ]]; then
  SCENARIOS=("$@")
else
  mapfile -t SCENARIOS < <(cd "$ROOT" && find scenarios -name '*.yaml' | sort)
fi
WORK=$(mktemp -d "${TMPDIR:-/tmp}/check_identical.XXXXXX")
[[ "${KEEP:-0}" == 1 ]] || trap 'rm -rf "$WORK"' EXIT

# The extra arguments for one scenario (see the header).
args_for() {
  local scen=$1 name dur
  name=$(basename "$scen" .yaml)
  case "$name" in
    return-to-start-s1)
      echo "--set behaviour.mission.0.duration_s=120 --set behaviour.mission.2.duration_s=300"
      return ;;
    team-map1*)
      echo "--set behaviour.mission.0.duration_s=60 --set behaviour.mission.3.duration_s=300"
      return ;;
  esac
  dur=$(python3 -c 'import sys, yaml; print(yaml.safe_load(open(sys.argv[1])).get("duration_s", 300))' "$scen")
  if python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) > float(sys.argv[2]) else 1)' "$dur" "$CAP_S"; then
    echo "--duration $CAP_S"
  fi
}

# Runs one scenario with one binary: WORK/<tag>/<scenario path>/ (run dir) and .stdout.
run_one() {
  local bin=$1 tag=$2 scen=$3 out
  out="$WORK/$tag/${scen%.yaml}"
  mkdir -p "$(dirname "$out")"
  # shellcheck disable=SC2046
  (cd "$ROOT" && "$bin" run "$scen" --out "$out" --quiet $(args_for "$scen")) \
    >"$out.stdout" 2>"$out.stderr" || echo "exit $?" >>"$out.stderr"
}
export -f run_one args_for
export WORK ROOT CAP_S

echo "check_identical: ${#SCENARIOS[@]} scenarios, cap ${CAP_S} s, ${JOBS} jobs, in $WORK"
for s in "${SCENARIOS[@]}"; do
  echo "$BASE base $s"
  echo "$NEW new $s"
done | xargs -P "$JOBS" -L 1 bash -c 'run_one "$0" "$1" "$2"'

# Normalised copy of a file for comparison (prints the path to compare).
normalise() {
  local f=$1 rel=$2 dst=$3
  case "$(basename "$rel")" in
    metrics.json) jq -S 'del(.wall_time_s, .real_time_factor)' "$f" >"$dst" ;;
    report.html)
      sed -e '/<tr><th>wall time<\/th>/d' -e '/<tr><th>real-time factor<\/th>/d' \
        -e '/<h2>Scenario (resolved)<\/h2>/,/<\/pre>/d' "$f" >"$dst" ;;
    *.stdout) sed -e '/ simulated in .* real time)$/d' -e '\#^/#d' "$f" >"$dst" ;;
    *) cp "$f" "$dst" ;;
  esac
}

# Baseline settings must all be in the new resolved YAML with the same values.
yaml_subset() {
  python3 - "$1" "$2" <<'EOF'
import sys, yaml
base = yaml.safe_load(open(sys.argv[1]))
new = yaml.safe_load(open(sys.argv[2]))
bad, added = [], []
def walk(b, n, path):
    if isinstance(b, dict) and isinstance(n, dict):
        for k in b:
            if k not in n: bad.append(f"{path}{k}: missing"); continue
            walk(b[k], n[k], f"{path}{k}.")
        for k in n:
            if k not in b: added.append(f"{path}{k}: {n[k]!r}")
    elif isinstance(b, list) and isinstance(n, list) and len(b) == len(n):
        for i, (x, y) in enumerate(zip(b, n)): walk(x, y, f"{path}{i}.")
    elif b != n:
        bad.append(f"{path.rstrip('.')}: {b!r} -> {n!r}")
walk(base, new, "")
for a in added: print(f"    added {a}")
for b in bad: print(f"    CHANGED {b}")
sys.exit(1 if bad else 0)
EOF
}

# metrics.json: prints the added key paths (one per line, as "robots.0.rpe_m_per_m") and writes
# the new file without them to $3, so that the diff compares the baseline's keys only.
json_added() {
  python3 - "$1" "$2" "$3" <<'EOF2'
import json, sys
base = json.load(open(sys.argv[1]))
new = json.load(open(sys.argv[2]))
added = []
def prune(b, n, path):
    if isinstance(b, dict) and isinstance(n, dict):
        for k in list(n):
            if k not in b:
                added.append(f"{path}{k}")
                del n[k]
            else:
                prune(b[k], n[k], f"{path}{k}.")
    elif isinstance(b, list) and isinstance(n, list) and len(b) == len(n):
        for i, (x, y) in enumerate(zip(b, n)): prune(x, y, f"{path}{i}.")
prune(base, new, "")
json.dump(new, open(sys.argv[3], "w"))
for a in added: print(a)
EOF2
}

fail=0
declare -A added_seen=()
declare -A added_keys=()
for s in "${SCENARIOS[@]}"; do
  b="$WORK/base/${s%.yaml}" n="$WORK/new/${s%.yaml}"
  before=$fail
  fail=0
  for d in "$b" "$n"; do
    if [[ -s "$d.stderr" ]]; then
      echo "FAIL $s: $(basename "$(dirname "$d")") run: $(tail -1 "$d.stderr")"
      fail=1
    fi
  done
  files=$( (cd "$b" 2>/dev/null && find . -type f; cd "$n" 2>/dev/null && find . -type f) | sort -u)
  nfiles=0
  added_keys=()
  for rel in $files ./run.stdout; do
    nfiles=$((nfiles + 1))
    if [[ "$rel" == ./run.stdout ]]; then bf="$b.stdout" nf="$n.stdout"; else bf="$b/$rel" nf="$n/$rel"; fi
    if [[ -f "$nf" && ! -f "$bf" && "${STRICT_NEW:-0}" != 1 ]]; then
      # An output only the new binary writes (a new feature's file): listed, not failed, as
      # new settings are; STRICT_NEW=1 fails it too.
      if [[ -z "${added_seen[file:${rel#./}]:-}" ]]; then
        added_seen[file:${rel#./}]=1
        echo "note: new output file ${rel#./} (from $s on)"
      fi
      continue
    fi
    if [[ ! -f "$bf" || ! -f "$nf" ]]; then
      echo "FAIL $s: ${rel#./} only in $([[ -f "$bf" ]] && echo base || echo new)"
      fail=1
      continue
    fi
    if [[ "$(basename "$rel")" == scenario.resolved.yaml ]]; then
      if ! report=$(yaml_subset "$bf" "$nf"); then
        echo "FAIL $s: scenario.resolved.yaml"
        echo "$report"
        fail=1
      elif [[ -n "$report" && -z "${added_seen[$report]:-}" ]]; then
        added_seen[$report]=1
        echo "note: new settings in scenario.resolved.yaml (from $s on):"
        echo "$report"
      fi
      continue
    fi
    if [[ "$(basename "$rel")" == metrics.json && "${STRICT_NEW:-0}" != 1 ]]; then
      added=$(json_added "$bf" "$nf" "$WORK/pruned.json")
      if [[ -n "$added" && -z "${added_seen[metrics:$added]:-}" ]]; then
        added_seen[metrics:$added]=1
        echo "note: new metrics keys (from $s on): $(echo "$added" | tr '\n' ' ')"
      fi
      added_keys["$(dirname "$rel")"]=$(echo "$added" | sed 's/.*\.//' | sort -u | tr '\n' ' ')
      normalise "$bf" "$rel" "$WORK/a"
      normalise "$WORK/pruned.json" "$rel" "$WORK/b"
    else
      normalise "$bf" "$rel" "$WORK/a"
      normalise "$nf" "$rel" "$WORK/b"
    fi
    if [[ "$(basename "$rel")" == report.html ]]; then
      for k in ${added_keys["$(dirname "$rel")"]:-}; do
        sed -i "/^<tr><th>$k<\/th>/d" "$WORK/b"
      done
    fi
    if ! cmp -s "$WORK/a" "$WORK/b"; then
      echo "FAIL $s: ${rel#./} differs"
      diff <(head -c 200000 "$WORK/a") <(head -c 200000 "$WORK/b") | head -6 | sed 's/^/    /' || true
      fail=1
    fi
  done
  [[ $fail == 0 ]] && echo "ok   $s ($nfiles files, $(args_for "$s" | sed 's/^$/full length/'))"
  [[ $before == 1 ]] && fail=1
done
[[ "${KEEP:-0}" == 1 ]] && echo "run directories kept in $WORK"
if [[ $fail == 0 ]]; then echo "check_identical: IDENTICAL"; else echo "check_identical: DIFFERENT"; fi
exit $fail
