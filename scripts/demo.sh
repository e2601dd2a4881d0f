#!/usr/bin/env bash
# The main demo (make run): the team mission of issue 12 (scenarios/team-dsct-mission-map1.yaml).
# Three 3pi+ robots (ToF ring, the profile's realistic motion model) explore thesis map 1
# together over the radio with DSCT: the master allocates frontiers, the master is killed
# mid-exploration, the robot with the next smallest id takes over with the fused map, the team
# explores on and every robot drives back to its start (how far it gets today: docs/team.md).
# Prints the end reason, T90, the
# election and the map accuracy, and where the report is. The thesis's checkpoint team run is
# scenarios/team-map1.yaml (`swarmmap run scenarios/team-map1.yaml`).
set -euo pipefail
cli=${1:-build/swarmmap}
out=${2:-runs/demo-team-mission-map1}
"$cli" run scenarios/team-dsct-mission-map1.yaml --out "$out"
echo
m="$out/metrics.json"
ev="$out/events.jsonl"
# The team's end: explored when every robot still alive ended exploring `explored`.
dead=$(jq -r '[.failures.deaths[]? | select(.back_at_s == null) | .robot]' "$m")
jq -r --argjson dead "$dead" '[.robots[] | select(.name as $n | $dead | index($n) | not) | .exploration_end.reason] | if length > 0 and all(. == "explored") then "end reason: explored (every robot alive)" else "end reason: \(unique | join(", "))" end' "$m"
# Each robot's end of exploring (reason), and whether it got back (navigation reached its start).
jq -r '.robots[] | "  \(.name): exploration ended \(.exploration_end.reason) (\(.exploration_end.detail))"' "$m"
for r in $(jq -r '.robots[].name' "$m"); do
  back=$(jq -r --arg r "$r" 'select(.robot == $r and .kind == "navigation_end" and .detail == "reached") | .t_s' "$ev" | head -n1)
  if [ -n "$back" ]; then
    echo "  $r: back at its start at ${back} s"
  else
    dead=$(jq -r --arg r "$r" 'select(.robot == $r and .kind == "failure_master_killed") | .t_s' "$ev" | head -n1)
    echo "  $r: not back at its start${dead:+ (killed at ${dead} s)}"
  fi
done
jq -r '.team.map | "merged map: T90 \(.t90_s // "not reached") s, T50 \(.t50_s // "not reached") s, explored fraction \(.explored_fraction * 1000 | round / 1000), map accuracy \(.map_accuracy * 1000 | round / 1000)"' "$m"
jq -r '.failures.deaths[]? | select(.was_master) | "election: master \(.robot) killed at \(.at_s) s; \(.new_master // "nobody") master at \(.elected_s // "never") s (time to elect \(.time_to_elect_s // "-" | if type == "number" then (. * 100 | round / 100) else . end) s = \(.time_to_elect_timeouts // "-" | if type == "number" then (. * 100 | round / 100) else . end) heartbeat timeouts), fused known cells kept \(.fused_cells_kept) of \(.fused_known_cells) (\(.fused_kept_fraction * 1000 | round / 10) %)"' "$m"
echo "report: $(cd "$out" && pwd)/report.html"
