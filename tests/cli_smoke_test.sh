#!/usr/bin/env bash
# End-to-end checks of the command line: `eval`, `run` and `sweep` on the built-in default and
# the bundled examples, byte-identical reruns, and bad input (exit status 2, file/line/key named,
# nothing written).
set -euo pipefail
bin=${1:?usage: cli_smoke_test.sh path/to/voroswarm}
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "cli_smoke_test: $*" >&2; exit 1; }

"$bin" eval > "$tmp/default.json" || fail "default eval failed"
grep -q '"cvt_error"' "$tmp/default.json" || fail "default output lacks cvt_error"
grep -q '"E": ' "$tmp/default.json" || fail "default output lacks E"

"$bin" eval --scenario "$root/examples/gaussian_mixture.yaml" --positions "$root/examples/gaussian_mixture_positions.csv" \
  > "$tmp/mix.json" || fail "example eval failed"
grep -q '"E": null' "$tmp/mix.json" && fail "limited-range example printed E null"

printf 'domain:\n  polygon: [[0, 0], [1, 0], [0, 1]]\nsensing:\n  range: abc\n' > "$tmp/bad.yaml"
set +e
"$bin" eval --scenario "$tmp/bad.yaml" --positions "$root/examples/gaussian_mixture_positions.csv" 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -eq 2 ] || fail "bad scenario exited $status, expected 2"
grep -q "bad.yaml:4: sensing.range: expected a number" "$tmp/err.txt" || fail "unexpected message: $(cat "$tmp/err.txt")"

set +e
"$bin" eval --indent 1100 > "$tmp/wide.json" 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -ne 0 ] || fail "eval --indent 1100 was accepted"
grep -q -- "--indent" "$tmp/err.txt" || fail "unexpected message for --indent 1100: $(cat "$tmp/err.txt")"
"$bin" eval --indent 16 > "$tmp/wide.json" || fail "eval --indent 16 failed"

set +e
"$bin" frob 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -eq 2 ] || fail "an unknown command exited $status, expected 2"
grep -q "unknown command 'frob' (expected one of: eval, run, sweep, keys, hemisphere, view, world, agent, launch, px4-bridge)" "$tmp/err.txt" || fail "unexpected message: $(cat "$tmp/err.txt")"

# --- run -------------------------------------------------------------------------------------
"$bin" run --out "$tmp/run" --set duration=5 -q || fail "default run failed"
for f in scenario.yaml metrics.csv trajectories.csv summary.json metrics.svg cells.svg initial_positions.csv final_positions.csv; do
  [ -s "$tmp/run/$f" ] || fail "run did not write $f"
done
grep -q '"real_time_factor"' "$tmp/run/summary.json" || fail "summary lacks the real-time factor"
[ "$(wc -l < "$tmp/run/trajectories.csv")" -eq $((1 + 7 * 51)) ] || fail "expected 7 agents x 51 samples in trajectories.csv"
[ "$(wc -l < "$tmp/run/metrics.csv")" -eq 52 ] || fail "expected 51 metric samples"
"$bin" run "$tmp/run/scenario.yaml" --out "$tmp/rerun" -q || fail "the resolved scenario does not run"
cmp -s "$tmp/run/trajectories.csv" "$tmp/rerun/trajectories.csv" || fail "rerun from the resolved scenario differs"
cmp -s "$tmp/run/metrics.csv" "$tmp/rerun/metrics.csv" || fail "rerun metrics differ"
"$bin" eval --scenario "$tmp/run/scenario.yaml" --positions "$tmp/run/final_positions.csv" > "$tmp/final.json" \
  || fail "eval cannot read what run wrote"
for example in "$root"/examples/*/*.yaml "$root"/examples/*.yaml; do
  grep -q '^grid:' "$example" && continue
  grep -q '^team:' "$example" || continue
  duration=30
  case $example in
    *large_team*) duration=1 ;;  # 10 000 drones: a second shows it runs
    *hemisphere*) duration=60 ;;  # into the hemisphere phase, from 30 s
  esac
  "$bin" run "$example" --out "$tmp/example" --set duration=$duration --no-trajectories --overwrite -q || fail "example $example failed"
done

# A run with perception writes the drones' estimates and their figure.
"$bin" run "$root/examples/perception/moving_vehicle.yaml" --out "$tmp/perceive" --set duration=5 -q || fail "perception run failed"
for f in perception.csv perception.svg; do [ -s "$tmp/perceive/$f" ] || fail "a perception run did not write $f"; done
head -1 "$tmp/perceive/perception.csv" | grep -q '^t,id,status,views,inliers,x,y,z,spread,residual,target_x,target_y,error$' \
  || fail "perception.csv header: $(head -1 "$tmp/perceive/perception.csv")"
grep -q '"perception"' "$tmp/perceive/summary.json" || fail "summary.json has no perception section"

# A quadrotor run carries attitude and rotor thrusts, takes off and lands.
"$bin" run "$root/examples/quadrotor/field_test.yaml" --out "$tmp/quad" --set duration=40 -q || fail "quadrotor run failed"
head -1 "$tmp/quad/trajectories.csv" | grep -q "qw,qx,qy,qz,f1,f2,f3,f4" || fail "quadrotor trajectories lack attitude and thrusts"
awk -F, 'NR > 1 && $1 == "0.000" && $5 != "0.0000" { bad = 1 } END { exit bad }' "$tmp/quad/trajectories.csv" \
  || fail "quadrotors should start on the ground"

set +e
"$bin" run --out "$tmp/never" --set controller.gain=fast 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -eq 2 ] || fail "bad --set exited $status, expected 2"
grep -q -- "--set controller.gain=fast: controller.gain: expected a number" "$tmp/err.txt" || fail "unexpected message: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/never" ] || fail "a failed run left an output directory"

# A run folder belongs to one run: a rerun replaces it whole, another scenario is refused.
"$bin" run --out "$tmp/run" --set duration=5 --no-trajectories -q || fail "rerun into its own folder failed"
[ ! -e "$tmp/run/trajectories.csv" ] || fail "a rerun left the earlier run's trajectories.csv"
set +e
"$bin" run --out "$tmp/run" --set duration=6 -q 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -eq 2 ] || fail "a run into another scenario's folder exited $status, expected 2"
grep -q "holds a run of another scenario" "$tmp/err.txt" || fail "unexpected message: $(cat "$tmp/err.txt")"
grep -q '"status": "complete"' "$tmp/run/summary.json" || fail "the refused run touched the earlier one"

# SIGINT: the run stops promptly, its files whole, its summary marked, exit status 130.
"$bin" run --out "$tmp/stopped" --set duration=100000 -q &
pid=$!
sleep 1
kill -INT "$pid"
set +e
wait "$pid"
status=$?
set -e
[ "$status" -eq 130 ] || fail "an interrupted run exited $status, expected 130"
grep -q '"status": "interrupted"' "$tmp/stopped/summary.json" || fail "the interrupted run's summary is not marked"
ls "$tmp/stopped" | grep -q partial && fail "an interrupted run left a partial file"

# A diverging vehicle crashes where it diverges; with every one gone the run stops, exit status 3,
# and no NaN reaches a file.
set +e
"$bin" run "$root/examples/quadrotor/field_test.yaml" --set vehicle.mass=1e-9 --out "$tmp/diverged" -q 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -eq 3 ] || fail "a run whose drones all diverged exited $status, expected 3"
grep -q "warning: drone 0 crashed at t = 0.002 s" "$tmp/err.txt" || fail "no crash warning: $(cat "$tmp/err.txt")"
grep -q '"status": "failed"' "$tmp/diverged/summary.json" || fail "the failed run's summary is not marked"
grep -qi nan "$tmp/diverged"/*.csv "$tmp/diverged"/*.json && fail "a diverged run wrote NaN"

# --- sweep -------------------------------------------------------------------------------------
cat > "$tmp/sweep.yaml" <<EOF
scenario: $root/examples/field_test/field_test.yaml
seeds: 2
set: {duration: 3}
grid:
  sensing.range: [10, 50]
  team.count: [3, 5]
EOF
[ "$("$bin" sweep "$tmp/sweep.yaml" --list | head -1)" = "8 runs (4 grid points x 2 seeds)" ] || fail "sweep --list"
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s1" --jobs 1 -q || fail "sweep with 1 job failed"
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s2" --jobs 2 -q || fail "sweep with 2 jobs failed"
for k in 7 6 5 4 3 2 1 0; do "$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s3" --index "$k" || fail "sweep --index $k"; done
set +e
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s3" --index -1 2> "$tmp/err.txt"
status=$?
set -e
[ "$status" -eq 2 ] || fail "sweep --index -1 exited $status, expected 2"
grep -q "expected a run index, 0 or more, got -1" "$tmp/err.txt" || fail "unexpected message: $(cat "$tmp/err.txt")"
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s3" --collect -q || fail "sweep --collect"
for f in runs.csv points.csv H.svg; do
  cmp -s "$tmp/s1/$f" "$tmp/s2/$f" || fail "$f differs between 1 and 2 jobs"
  cmp -s "$tmp/s1/$f" "$tmp/s3/$f" || fail "$f differs when run by index"
done
[ "$(wc -l < "$tmp/s1/runs.csv")" -eq 9 ] || fail "runs.csv should have 8 rows"

# The hemisphere study: its table, CSV (2 methods × 1 size × 2 seeds × 6 samples, and a header)
# and figure; an impossible value is bad input naming the option.
"$bin" hemisphere --out "$tmp/hemi" --drones 6 --seeds 2 --iterations 5 > "$tmp/hemi.txt" || fail "hemisphere failed"
[ "$(wc -l < "$tmp/hemi/hemisphere.csv")" -eq 25 ] || fail "hemisphere.csv should have 24 rows"
grep -q '^intrinsic  *6 ' "$tmp/hemi.txt" || fail "hemisphere table"
[ -s "$tmp/hemi/hemisphere.svg" ] || fail "hemisphere.svg missing"
set +e
"$bin" hemisphere --out "$tmp/hemi" --reference-lat 95 2> "$tmp/err.txt"
status=$?
set -e
[ $status -eq 2 ] || fail "hemisphere with a bad reference latitude exited $status"
grep -q "reference_lat" "$tmp/err.txt" || fail "hemisphere's error does not name the value"

# The replay page: `view` of a run folder is the page `run --html` wrote; a folder it cannot read
# and --html without trajectories are bad input, named, with nothing written.
"$bin" run --out "$tmp/html" --set duration=5 --html -q || fail "run --html failed"
"$bin" view "$tmp/html" --out "$tmp/view.html" -q || fail "view failed"
cmp -s "$tmp/html/run.html" "$tmp/view.html" || fail "view's page differs from run --html's"
grep -q '"format":"voroswarm-replay"' "$tmp/view.html" || fail "the page lacks its replay data"
mkdir -p "$tmp/broken" && cp "$tmp/html/scenario.yaml" "$tmp/html/metrics.csv" "$tmp/broken/"
printf 't,id,x,y,z,vx,vy,vz\n0.000,0,1,2,10,0,0,0\n0.100,x,1,2,10,0,0,0\n' > "$tmp/broken/trajectories.csv"
set +e
"$bin" view "$tmp/broken" 2> "$tmp/err.txt"
status=$?
set -e
[ $status -eq 2 ] || fail "view of a broken trajectories.csv exited $status"
grep -q "trajectories.csv:3: expected t,id,x,y,z" "$tmp/err.txt" || fail "view's error: $(cat "$tmp/err.txt")"
[ -e "$tmp/broken/run.html" ] && fail "view wrote a page of a broken run"
set +e
"$bin" run --out "$tmp/nohtml" --html --no-trajectories 2> "$tmp/err.txt"
status=$?
set -e
[ $status -eq 2 ] || fail "run --html --no-trajectories exited $status"
grep -q -- "--no-trajectories" "$tmp/err.txt" || fail "run --html's error: $(cat "$tmp/err.txt")"
[ -e "$tmp/nohtml" ] && fail "run --html --no-trajectories wrote a folder"

echo "cli smoke test passed"
