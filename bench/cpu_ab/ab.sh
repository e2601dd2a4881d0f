#!/bin/bash
# Build d2_base against the baseline's src/ and libswarmmap_planning.a, d2_new against this tree's
# (g++ -O2 -std=c++20 -Isrc planning_cpu_ab.cpp LIBS -lfmt -lpng -lyaml-cpp -lz), then: ab.sh ROUNDS
# ab.sh ROUNDS: interleaved base/new pinned runs, CPU time per query
for r in $(seq 1 $1); do
for spec in "arena astar 2000" "arena jps 8000" "open astar 20" "open jps 200" "rooms64 astar 1" "rooms64 jps 500" "rooms32 astar 1" "rooms32 jps 200" "random512-10-0 astar 3" "random512-10-0 jps 5" "maze512-1-0 astar 1" "maze512-1-0 jps 1"; do
  set -- $spec
  if (( r % 2 )); then order="base new"; else order="new base"; fi
  for side in $order; do echo "$r $side $(taskset -c 0 ./d2_$side $spec) load $(cut -d' ' -f1 /proc/loadavg)"; done
done; done
