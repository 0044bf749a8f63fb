#!/usr/bin/env bash
# The whole test suite: warnings-as-errors release build and the address+undefined sanitizer
# build, each running every GoogleTest suite through ctest, then a smoke run of the CLI and a
# short run of each libFuzzer harness (scripts/fuzz.sh).
# Run scripts/setup.sh once before (it installs the dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

for preset in release sanitize; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" > /dev/null
  cmake --build --preset "$preset" -j "$jobs"
  echo "== $preset: tests"
  ctest --preset "$preset" -j "$jobs"
done

echo "== CLI smoke test"
./tests/cli_smoke_test.sh build/release/apps/voroswarm
./scripts/fuzz.sh
echo "all tests passed"
