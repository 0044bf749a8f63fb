#!/usr/bin/env bash
# run.mcap read back by the MCAP project's own reader (npm @mcap/core, installed by
# scripts/setup.sh into tests/mcap/node_modules): a short default run with --mcap, then
# tests/mcap/read_mcap.mjs against its CSV files. Usage: mcap_test.sh VOROSWARM
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ -d "$here/mcap/node_modules/@mcap/core" ] || { echo "mcap_test: @mcap/core is missing; run scripts/setup.sh" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$1" run --out "$tmp/run" --set duration=10 --mcap -q
"$1" run "$here/../examples/formations/crossing.yaml" --out "$tmp/crossing" --set duration=5 --mcap -q  # clusters, obstacles
"$1" run "$here/../examples/perception/moving_vehicle.yaml" --out "$tmp/perceive" --set duration=5 --mcap -q
node "$here/mcap/read_mcap.mjs" "$tmp/run" 0
node "$here/mcap/read_mcap.mjs" "$tmp/crossing" 2  # two clusters
node "$here/mcap/read_mcap.mjs" "$tmp/perceive" 0
