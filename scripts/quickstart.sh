#!/usr/bin/env bash
# Fresh machine to first result: install dependencies, build, and simulate the built-in default
# scenario (thesis 3.2.2: 7 drones, 50 x 50 m, r = 50 m, 2 m/s cap, 1 m GPS noise, 120 s).
# Results go to ./voroswarm-run/ (metrics, trajectories, summary, plots); extra arguments are
# passed to `voroswarm run`, e.g. --set sensing.range=10. The Python package is built too:
# PYTHONPATH=build/release/python /usr/bin/python3 -c "import voroswarm" (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)" --target voroswarm _voroswarm
./build/release/apps/voroswarm run "$@"
