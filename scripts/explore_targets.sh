#!/usr/bin/env bash
# Issue 10's exploration targets, run and tabulated: the lidar and ToF-ring frontier scenarios of
# thesis map 1 (from section 1 and 6, motion model on and off) and the sonar return to start on
# the occupancy grid, over seeds. Prints one Markdown row per run; the figures in
# docs/exploration.md come from this script.
#   scripts/explore_targets.sh [BINARY] [OUT]   (defaults: build/swarmmap, /tmp/explore-targets)
# SEEDS (default "1 2 3"), TOF_SEEDS (default "1 2 3 4 5"), SONAR_SEEDS (default 1..10) and
# JOBS (default 2) override the sets; a set given as "none" is left out. LIDAR_EXTRA and TOF_EXTRA
# add options to every lidar or ToF run (e.g. TOF_EXTRA="--set behaviour.navigation.x=1"), for
# trying a setting over the same runs.
set -euo pipefail
bin=${1:-build/swarmmap}
out=${2:-/tmp/explore-targets}
seeds=${SEEDS:-1 2 3}
tof_seeds=${TOF_SEEDS:-1 2 3 4 5}
sonar_seeds=${SONAR_SEEDS:-1 2 3 4 5 6 7 8 9 10}
lidar_extra=${LIDAR_EXTRA:-}
tof_extra=${TOF_EXTRA:-}
[ "$seeds" = none ] && seeds=
[ "$tof_seeds" = none ] && tof_seeds=
[ "$sonar_seeds" = none ] && sonar_seeds=
jobs=${JOBS:-2}
mkdir -p "$out"

# case name | scenario | extra options
cases=()
for s in $seeds; do
  cases+=("lidar-s1-$s|scenarios/explore-frontier-lidar-map1.yaml|--seed $s $lidar_extra")
  cases+=("lidar-s6-$s|scenarios/explore-frontier-lidar-map1.yaml|--seed $s --set robots.0.start=section6 $lidar_extra")
  cases+=("lidar-off-$s|scenarios/explore-frontier-lidar-map1.yaml|--seed $s --set robots.0.motion_model.enabled=false $lidar_extra")
done
for s in $tof_seeds; do
  cases+=("tof-s1-$s|scenarios/explore-frontier-tof-map1.yaml|--seed $s $tof_extra")
done
for s in $sonar_seeds; do
  cases+=("sonar-return-$s|scenarios/return-to-start-s1-sonar-grid.yaml|--seed $s")
done

run_case() {
  IFS='|' read -r name scenario extra <<<"$1"
  # shellcheck disable=SC2086
  "$bin" run "$scenario" $extra --out "$out/$name" --quiet >"$out/$name.log" 2>&1 ||
    echo "run failed: $name (see $out/$name.log)" >&2
}
export -f run_case
export bin out
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {}

python3 - "$out" "${cases[@]}" <<'EOF'
import csv, json, sys
out = sys.argv[1]
print("| run | explored 300 s | explored 600 s | t90 s | end | collisions (exploring) | collisions | map accuracy | ATE m | goal reached |")
print("|---|---|---|---|---|---|---|---|---|---|")
for case in sys.argv[2:]:
    name = case.split("|")[0]
    try:
        m = json.load(open(f"{out}/{name}/metrics.json"))
    except OSError:
        print(f"| {name} | run failed | | | | | | | | |")
        continue
    r = m["robots"][0]
    at = {}
    try:
        for row in csv.DictReader(open(f"{out}/{name}/coverage.csv")):
            at[round(float(row["t_s"]))] = float(row["explored_fraction"])
    except OSError:
        pass
    def explored(t):
        keys = [k for k in at if k <= t]
        return f"{at[max(keys)]:.3f}" if keys else "-"
    end = r.get("exploration_end") or {}
    reason = end.get("reason", "-") if isinstance(end, dict) else str(end)
    mp = r.get("map") or {}
    t90 = mp.get("t90_s")
    coll = r.get("collisions", 0)
    coll_follow = r.get("collisions_following", 0)
    acc = mp.get("map_accuracy")
    print(f"| {name} | {explored(300)} | {explored(600)} | {t90 if t90 is not None else '-'} | "
          f"{reason} | {coll - coll_follow} | {coll} | "
          f"{f'{acc:.3f}' if acc is not None else '-'} | {r.get('ate_rmse_m', 0):.3f} | "
          f"{'yes' if r.get('goal_reached') else 'no'} |")
EOF
