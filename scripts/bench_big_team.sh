#!/usr/bin/env bash
# bench_big_team.sh [SWARMMAP_BIN] [ROBOTS] [DURATION_S] [EXTRA --set ...]
#
# The output cost of a big team (issue 14 item 31): generates a square arena with a grid of wall
# stubs and ROBOTS (default 1000) thesis-webots robots on a 5 m lattice, runs it for DURATION_S
# (default 10) simulated seconds with every output on, and prints the run's wall-clock split
# (setup, steps, outputs) and the run directory's size. Extra arguments go to `swarmmap run`
# (e.g. --set outputs.robot_files_up_to=1000 to ask for every per-robot file).
set -euo pipefail
BIN=$(readlink -f "${1:-build/swarmmap}")
N=${2:-1000}
DUR=${3:-10}
shift $(($# < 3 ? $# : 3))
WORK=$(mktemp -d "${TMPDIR:-/tmp}/bench_big_team.XXXXXX")
python3 - "$N" "$DUR" "$WORK" <<'PY'
import math, sys
n, dur, work = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
side = math.ceil(math.sqrt(n))
spacing = 5.0
size = side * spacing + 10.0
with open(f"{work}/world.yaml", "w") as f:
    f.write(f"name: big-team\narena: {{center: [0, 0], size: [{size}, {size}], "
            "wall_thickness: 0.1, wall_height: 0.1}\nwalls:\n")
    # A 1 m wall stub 1.5 m east of every lattice point, so every robot sees something.
    for i in range(n):
        x = (i % side - (side - 1) / 2) * spacing
        y = (i // side - (side - 1) / 2) * spacing
        f.write(f"  - {{name: w{i}, center: [{x + 1.5:.3f}, {y:.3f}], yaw: 1.5708, length: 1.0, "
                "thickness: 0.08, height: 0.1}\n")
with open(f"{work}/team.yaml", "w") as f:
    f.write(f"name: big-team-{n}\nworld: world.yaml\nduration_s: {dur}\nrobots:\n")
    for i in range(n):
        x = (i % side - (side - 1) / 2) * spacing
        y = (i // side - (side - 1) / 2) * spacing
        f.write(f"  - {{name: r{i}, profile: thesis-webots, start: [{x:.3f}, {y:.3f}, 0]}}\n")
PY
echo "load: $(cat /proc/loadavg)"
/usr/bin/time -f "%U s user, %S s sys, %e s wall, %M KB max RSS" \
  "$BIN" run "$WORK/team.yaml" --out "$WORK/run" --quiet "$@" >"$WORK/stdout"
head -1 "$WORK/stdout"
du -sh "$WORK/run" | cut -f1 | sed 's/^/run directory: /'
ls "$WORK/run" | wc -l | sed 's/^/files: /'
rm -rf "$WORK"
