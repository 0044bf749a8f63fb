#!/usr/bin/env bash
# Fresh machine to first result: install dependencies, build, and evaluate the built-in default
# scenario (thesis 3.2.2: 7 drones, 50 x 50 m, r = 50 m).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)" --target voroswarm
./build/release/apps/voroswarm eval "$@"
