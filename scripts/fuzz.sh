#!/usr/bin/env bash
# Builds the libFuzzer harnesses (the fuzz preset: clang, address + undefined) and runs each on
# its committed corpus and regression inputs. A crash, a sanitizer report or a broken property
# fails, with the input that did it. Long runs: fuzz/README.md.
#   scripts/fuzz.sh                     the test suite's run: seed 1, a fixed number of inputs
#                                       per harness (about 10 s each), the same on every machine
#   scripts/fuzz.sh SECONDS [HARNESS ...]   a timed run with a fresh seed
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-}
[ $# -gt 0 ] && shift
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(positions cells sim_tick scenario)
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]}"
for h in "${harnesses[@]}"; do
  work=$(mktemp -d)
  inputs=("fuzz/corpus/$h")
  [ -d "fuzz/regressions/$h" ] && inputs+=("fuzz/regressions/$h")  # git keeps no empty folder
  if [ -n "$seconds" ]; then
    budget=(-max_total_time="$seconds")
  else
    case $h in positions) runs=200000 ;; scenario) runs=20000 ;; cells) runs=7000 ;; *) runs=4000 ;; esac
    budget=(-seed=1 -runs="$runs")
  fi
  echo "== fuzz $h: ${budget[*]}"
  if ! ASAN_OPTIONS=quarantine_size_mb=16 "build/fuzz/fuzz/fuzz_$h" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
      -artifact_prefix="$work/" "$work" "${inputs[@]}" > "$work/log" 2>&1; then
    tail -n 40 "$work/log"
    echo "fuzz $h failed; the input is in $work" >&2
    exit 1
  fi
  grep -E "DONE" "$work/log" | tail -n 1
  rm -rf "$work"
done
