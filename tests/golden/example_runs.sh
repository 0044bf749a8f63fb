#!/usr/bin/env bash
# example_runs.sh VOROSWARM OUT: runs every example (a few shortened or varied) into OUT, for the
# byte comparison of tests/example_outputs_test.sh against golden/example_outputs.sha256. A
# change of behaviour that is meant replaces the hashes it changes, and only those. Left out:
# what changes by nature (summary.json's wall time and real-time factor), what the scenario and
# run-folder tests check on their own (each scenario.yaml, summary.json's status) and the
# sweeps' per-run cells.svg, which a sweep draws only with --cells-svg.
set -euo pipefail
bin=$(realpath "$1")
out=$2
ex=$(cd "$(dirname "$0")/../../examples" && pwd)
rm -rf "$out"
mkdir -p "$out"
$bin run --out "$out/default" -q
$bin run "$ex/field_test/field_test.yaml" --out "$out/field" -q
$bin run "$ex/field_test/field_test.yaml" --out "$out/field_r10_noisy" -q --set sensing.range=10 \
  --set radio.range=20 --set radio.loss=0.2 --set radio.latency=0.1
$bin run "$ex/quadrotor/field_test.yaml" --out "$out/quad" -q
$bin run "$ex/quadrotor/field_test.yaml" --out "$out/quad_face" -q --set duration=40 --set vehicle.heading.mode=face_centroid \
  --set wind.velocity=[1,0,0] --set wind.gust_std=0.5 --set wind.gust_time_constant=2
$bin run "$ex/ablation/base.yaml" --out "$out/ablation" -q
# Relative paths: eval prints the scenario's path, which must not depend on where the clone is.
(cd "$ex" && $bin eval --scenario gaussian_mixture.yaml --positions gaussian_mixture_positions.csv) > "$out/eval.json"
$bin eval > "$out/eval_default.json"
$bin sweep "$ex/field_test/speed_cap_sweep.yaml" --out "$out/speed_cap" -q
for i in 0 17 100 359; do $bin sweep "$ex/ablation/sweep.yaml" --out "$out/ablation_sweep" --index $i; done
for i in 4 13; do $bin sweep "$ex/quadrotor/oscillation_sweep.yaml" --out "$out/oscillation_sweep" --index $i; done
$bin run "$ex/formations/single_cluster.yaml" --out "$out/single_cluster" -q --set duration=40
rm "$out/single_cluster/metrics.csv"  # H of its Gaussian differs in the last digit between -O2 and -O3 builds
$bin run "$ex/formations/crossing.yaml" --out "$out/crossing" -q --set duration=60
$bin run "$ex/perception/moving_vehicle.yaml" --out "$out/moving_vehicle" -q --set duration=80
rm "$out/moving_vehicle/metrics.csv" "$out/moving_vehicle/summary.json"  # last digits of H and of the speed variation, likewise
find "$out" -name summary.json -exec sed -i '/wall_time\|real_time_factor\|"status"/d' {} +
find "$out" -name scenario.yaml -delete
