#!/usr/bin/env bash
# The distributed runtime end to end, each drone its own process over DDS on the loopback
# interface (a tag of this test's own, so parallel runs do not meet):
#  - 12 agent processes under `launch`, with 30 % of the beacons lost, write the simulator's
#    metrics.csv and trajectories.csv byte for byte, and leave no process behind; so do 6 on a
#    mission with a hemisphere phase (the neighbours' altitudes travel in the beacons);
#  - an agent killed mid-run: its drone holds still, the others carry on, it rejoins when
#    restarted, and the run completes;
#  - the world killed and resumed from its journal: the agents wait, and the run is the
#    simulator's as if it had never stopped; drones told to land on losing their world do;
#  - SIGINT to launch stops every process, the run's files whole and marked interrupted.
# Usage: runtime_test.sh VOROSWARM
set -euo pipefail
bin=$1
tmp=$(mktemp -d)
tag="runtime-test-$$"
cleanup() { pkill -KILL -f -- "--tag $tag" 2> /dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "runtime_test: $*" >&2; exit 1; }
# Whether processes of the tag are still running 5 s on (a reliable writer lingers up to a second
# for acknowledgements when its reader's process is gone).
left_over() {
  for _ in $(seq 50); do pgrep -f -- "--tag $1" > /dev/null || return 1; sleep 0.1; done
}
# Until the world in run folder $1 has written the sample at t = $2 s of its trajectories
# (streamed while it runs), whatever the pace of the machine and the build.
wait_for_world() {
  for _ in $(seq 600); do
    [ -f "$1/trajectories.csv.partial" ] && grep -q "^$2," "$1/trajectories.csv.partial" && return
    sleep 0.1
  done
  fail "the world in $1 never reached t = $2 s"
}

# 1. The same answer as the simulator.
set12=(--set team.count=12 --set duration=20 --set radio.loss=0.3)
"$bin" run --out "$tmp/inside" "${set12[@]}" -q
"$bin" launch --out "$tmp/outside" "${set12[@]}" --domain 2 --tag "$tag-a" --reply-timeout 60 -q  # equal while every drone answers
for f in metrics.csv trajectories.csv final_positions.csv; do
  cmp -s "$tmp/inside/$f" "$tmp/outside/$f" || fail "$f of 12 agent processes differs from the simulator's"
done
left_over "$tag-a" && fail "launch left processes behind"
hemisphere=("$(dirname "$0")/../examples/hemisphere/uniform.yaml" --set vehicle.model=single_integrator --set duration=45)
"$bin" run "${hemisphere[@]}" --out "$tmp/inside_h" -q
"$bin" launch "${hemisphere[@]}" --out "$tmp/outside_h" --domain 2 --tag "$tag-h" --reply-timeout 60 -q
for f in metrics.csv trajectories.csv; do
  cmp -s "$tmp/inside_h/$f" "$tmp/outside_h/$f" || fail "$f of the hemisphere mission's agent processes differs from the simulator's"
done
left_over "$tag-h" && fail "launch left processes behind"

# 2. An agent killed and restarted.
net=(--loopback --domain 2 --tag "$tag" --max-participants 20)  # a domain of its own: ports apart from the other DDS tests
fault=("${set12[@]}" --set duration=40)
for id in $(seq 0 11); do "$bin" agent --id "$id" "${fault[@]}" "${net[@]}" -q & done
# At twice real time: the restarted agent has 15 s to start and be discovered before the run ends,
# on a loaded machine and under a sanitizer too.
"$bin" world --out "$tmp/fault" "${fault[@]}" "${net[@]}" --pace 2 --reply-timeout 0.5 > /dev/null 2> "$tmp/world.txt" &
world=$!
wait_for_world "$tmp/fault" 4.000
pkill -KILL -f -- "agent --id 3 .*--tag $tag" || fail "no agent 3 to kill"
wait_for_world "$tmp/fault" 9.000
"$bin" agent --id 3 "${fault[@]}" "${net[@]}" -q &
wait $world || fail "the world failed after an agent was killed: $(cat "$tmp/world.txt")"
grep -q '"status": "complete"' "$tmp/fault/summary.json" || fail "the run with a killed agent did not complete"
grep -Eq "unanswered in time .* [1-9][0-9]* rejoins" "$tmp/world.txt" || fail "no miss and rejoin reported: $(cat "$tmp/world.txt")"
# While its process was gone drone 3 held still: a second or more of samples at one point.
held=$(awk -F, '$2 == 3 { key = $3 "," $4; run = (key == last) ? run + 1 : 0; if (run > best) best = run; last = key } END { print best + 0 }' "$tmp/fault/trajectories.csv")
[ "$held" -ge 10 ] || fail "drone 3 never held still while its process was gone (longest run of equal samples: $held)"
moved=$(awk -F, '$2 == 3 && NR > 2 { if (!seen) { x = $3; y = $4; seen = 1 } else if ($3 != x || $4 != y) n++ } END { print n + 0 }' "$tmp/fault/trajectories.csv")
[ "$moved" -gt 0 ] || fail "drone 3 never flew"
final_cvt=$(tail -1 "$tmp/fault/metrics.csv" | cut -d, -f5)
awk -v e="$final_cvt" 'BEGIN { exit !(e < 10) }' || fail "the team did not reconverge after the rejoin: final cvt_error $final_cvt m"
left_over "$tag " && fail "agents outlived their world"

# 3. The world killed mid-run and started again with --resume: the agents hold, the new world
#    replays the journal of their answers and goes on with them, and the run is the simulator's
#    byte for byte, as if it had never stopped.
net4=(--loopback --domain 2 --tag "$tag-r" --max-participants 12)
set4=(--set team.count=4 --set duration=12)
"$bin" run --out "$tmp/inside4" "${set4[@]}" -q
# A world of the options after $1 in run folder $1, killed once it has written t = 6 s.
world_killed_at_6s() {
  local out=$1
  shift
  "$bin" world --out "$out" "$@" --pace 4 -q 2> /dev/null &
  local world=$!
  wait_for_world "$out" 6.000
  kill -KILL $world
  wait $world 2> /dev/null || true
}
for id in 0 1 2 3; do "$bin" agent --id "$id" "${set4[@]}" "${net4[@]}" -q & done
world_killed_at_6s "$tmp/restart" "${set4[@]}" "${net4[@]}"
sleep 1
[ "$(pgrep -fc -- "agent .*--tag $tag-r")" -eq 4 ] || fail "the agents did not wait for their world"
[ -s "$tmp/restart/world.journal" ] || fail "the killed world left no journal"
"$bin" world --out "$tmp/restart" "${set4[@]}" "${net4[@]}" --resume --reply-timeout 60 -q || fail "the resumed world failed"
for f in metrics.csv trajectories.csv final_positions.csv; do
  cmp -s "$tmp/inside4/$f" "$tmp/restart/$f" || fail "the resumed world's $f differs from the simulator's"
done
[ -e "$tmp/restart/world.journal" ] && fail "a complete run kept its journal"
left_over "$tag-r" && fail "agents outlived the resumed world"

# 3b. The same with drones told to land when their world is lost: the resumed world flies them
#     down (10 m at 1 m/s in the 14 s left).
set4=(--set team.count=4 --set duration=20)
for id in 0 1 2 3; do "$bin" agent --id "$id" "${set4[@]}" "${net4[@]/$tag-r/$tag-l}" --on-world-loss land --world-loss-after 1 -q & done
world_killed_at_6s "$tmp/landed" "${set4[@]}" "${net4[@]/$tag-r/$tag-l}"
sleep 2.5
"$bin" world --out "$tmp/landed" "${set4[@]}" "${net4[@]/$tag-r/$tag-l}" --resume --reply-timeout 60 -q 2> "$tmp/landed.txt" ||
  fail "the resumed world of landing drones failed: $(cat "$tmp/landed.txt")"
high=$(awk -F, 'NR > 1 { z[$2] = $5 } END { n = 0; for (id in z) if (z[id] > 0.05) n++; print n }' "$tmp/landed/trajectories.csv")
[ "$high" -eq 0 ] || fail "$high drones still in the air at the end after losing their world"
left_over "$tag-l" && fail "agents outlived the resumed world"

# 4. SIGINT to launch.
"$bin" launch --out "$tmp/stopped" --set duration=600 --pace 1 --domain 2 --tag "$tag-c" -q &
launch=$!
sleep 3
kill -INT $launch
set +e
wait $launch
status=$?
set -e
[ $status -ne 0 ] || fail "an interrupted launch exited 0"
grep -q '"status": "interrupted"' "$tmp/stopped/summary.json" || fail "the interrupted run's summary does not say so"
left_over "$tag-c" && fail "an interrupted launch left processes behind"
echo "runtime test passed"
