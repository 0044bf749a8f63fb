#!/usr/bin/env bash
# The Python batch call against the same call from C++, side by side on one pinned core, three
# alternating rounds: voroswarm.cell_moments (python/bench/cell_moments_bench.py) and
# BM_SummarizeTeamCells/100000 (bench/coverage_bench.cpp). Run from the repository root after
# `cmake --build --preset release`.
set -euo pipefail
for round in 1 2 3; do
  PYTHONPATH=build/release/python taskset -c 1 /usr/bin/python3 python/bench/cell_moments_bench.py
  taskset -c 1 build/release/bench/coverage_bench --benchmark_filter='BM_SummarizeTeamCells' --benchmark_repetitions=7 \
    --benchmark_report_aggregates_only=true 2>/dev/null | grep '_min '
done
