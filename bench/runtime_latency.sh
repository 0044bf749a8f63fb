#!/usr/bin/env bash
# Beacon latency, set-point round trips and CPU per agent process of the distributed runtime at
# real time (10 Hz control), for 8, 32 and 64 agents (docs/runtime.md). Usage:
#   bench/runtime_latency.sh [build/release/apps/voroswarm] [TEAM SIZES...]
set -euo pipefail
bin=${1:-build/release/apps/voroswarm}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(8 32 64)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for n in "${sizes[@]}"; do
  echo "== $n agents"
  /usr/bin/time -f "world and launch: %e s wall, %M kB peak" "$bin" launch --out "$tmp/run$n" --set team.count="$n" --set duration=10 --pace 1 2>&1 |
    grep -E "^world: [0-9]|^launch: each|peak"
done
