#!/usr/bin/env bash
# bench_team_scale.sh [SWARMMAP_BIN] [ROBOTS] [DURATION_S] [EXTRA --set ...]
#
# Issue 12's scale target through the CLI: ROBOTS (default 20) 3pi+ robots with brains (EKF,
# log-odds grid, frontier explorer, navigator, DSCT map sharing) on thesis map 1 for DURATION_S
# (default 30) simulated seconds, the scenario of bench/team_scale_bench.cpp (starts: the free
# points of a 0.45 m lattice with 0.2 m clearance from walls and boxes, taken evenly), run with
# `swarmmap run --out` (every output written). Prints the load average, the CPU and wall time
# of the run and metrics.json's real_time_factor, explored fraction and radio bytes. Extra
# arguments go to `swarmmap run` (e.g. --set team.map_share_period_s=0.5). Pin it for an A/B:
# taskset -c 0 scripts/bench_team_scale.sh build/swarmmap 20 30.
set -euo pipefail
BIN=$(readlink -f "${1:-build/swarmmap}")
N=${2:-20}
DUR=${3:-30}
shift $(($# < 3 ? $# : 3))
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/bench_team_scale.XXXXXX")
python3 - "$N" "$DUR" "$WORK" "$ROOT/worlds/thesis-map1.yaml" <<'PY'
import math, sys, yaml
n, dur, work, world = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
w = yaml.safe_load(open(world))
half = w["arena"]["size"][0] / 2
rects = [(o["center"], o["yaw"], o["length"] / 2, o["thickness"] / 2) for o in w["walls"]]
rects += [(b["center"], b["yaw"], b["size"] / 2, b["size"] / 2) for b in w["boxes"]]
def clear(x, y, r=0.2):
    if abs(x) > half - 0.05 - r or abs(y) > half - 0.05 - r:
        return False
    for (c, yaw, hx, hy) in rects:
        dx, dy = x - c[0], y - c[1]
        u = abs(dx * math.cos(yaw) + dy * math.sin(yaw)) - hx
        v = abs(-dx * math.sin(yaw) + dy * math.cos(yaw)) - hy
        if math.hypot(max(u, 0), max(v, 0)) < r:
            return False
    return True
free = []
y = -half + 0.3
while y < half - 0.3:
    x = -half + 0.3
    while x < half - 0.3:
        if clear(x, y):
            free.append((x, y))
        x += 0.45
    y += 0.45
assert len(free) >= n, "too few free starts"
with open(f"{work}/team.yaml", "w") as f:
    f.write(f"name: team-scale-{n}\nworld: {world}\nseed: 1\nduration_s: {dur}\nrobots:\n")
    for i in range(n):
        x, y = free[i * len(free) // n]
        f.write(f"  - {{name: r{i}, profile: pololu-3pi-plus, start: [{x:.3f}, {y:.3f}, 1.5708]}}\n")
    f.write(f"""behaviour:
  mission:
    - {{phase: explore, duration_s: {dur}}}
  explorer: {{kind: frontier, robot_radius_m: 0.085, sensor_range_m: 1.2, follow_route: 1, retire_radius_m: 0.3}}
  estimation: {{kind: ekf}}
  mapping: {{kind: occupancy_grid, grid_cell_m: 0.025}}
  navigation: {{controller: lqr, robot_radius_m: 0.07, cruise_wheel_speed_rad_s: 20}}
team:
  protocol: dsct
  dsct: {{heartbeat_period_s: 0.5, missed_heartbeats: 3, join_retry_s: 1}}
""")
PY
echo "load: $(cat /proc/loadavg)"
/usr/bin/time -f "%U s user, %S s sys, %e s wall, %M KB max RSS" \
  "$BIN" run "$WORK/team.yaml" --out "$WORK/run" --quiet "$@" >"$WORK/stdout"
jq -r '"real_time_factor \(.real_time_factor * 100 | round / 100), wall \(.wall_time_s * 100 | round / 100) s for \(.sim_time_s) s simulated, team explored \(.team.map.explored_fraction // "-"), radio bytes sent \(.radio.bytes_sent // "-")"' "$WORK/run/metrics.json"
rm -rf "$WORK"
