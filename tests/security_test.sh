#!/usr/bin/env bash
# DDS Security of the runtime: a swarm keystore made by `voroswarm keys create` (checked with
# openssl), a secure run equal to the simulator, three intruders refused (a process without a
# certificate, one with a certificate but no permission for another drone's topics, and one whose
# signed permissions were rewritten to grant them), and messages tampered with in flight rejected.
# Each intruder flies drone 0 with a different gain, so that its answers, if taken, would change
# the run. Usage: security_test.sh VOROSWARM TAMPER_SHIM (tests/tamper_shim.c, built)
set -euo pipefail
bin=$1
shim=$2
tmp=$(mktemp -d)
tag="security-test-$$"
cleanup() { pkill -KILL -f -- "--tag $tag" 2> /dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "security_test: $*" >&2; exit 1; }

keys="$tmp/keystore"
"$bin" keys create "$keys" --drones 4 -q || fail "keys create failed"
for f in public/ca.cert.pem private/ca.key.pem enclaves/governance.xml enclaves/governance.p7s; do
  [ -s "$keys/$f" ] || fail "the keystore lacks $f"
done
for e in uav0 uav3 world; do
  d="$keys/enclaves/voroswarm/$e"
  for f in cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem governance.p7s permissions.xml permissions.p7s; do
    [ -s "$d/$f" ] || fail "enclave $e lacks $f"
  done
  openssl verify -CAfile "$keys/public/ca.cert.pem" "$d/cert.pem" > /dev/null || fail "$e's certificate is not the CA's"
  openssl x509 -in "$d/cert.pem" -noout -subject | grep -q "CN *= *$e" || fail "$e's certificate names someone else"
  openssl smime -verify -in "$d/permissions.p7s" -CAfile "$keys/public/ca.cert.pem" -out /dev/null 2> /dev/null || fail "$e's permissions are not signed by the CA"
done
grep -q "<topic>rt/uav3/beacon</topic>" "$keys/enclaves/voroswarm/uav3/permissions.xml" || fail "uav3 may not publish its beacon"
grep -q "rt/uav0/" "$keys/enclaves/voroswarm/uav3/permissions.xml" && fail "uav3 may touch drone 0's topics"

# A secure run, with the two intruders running beside it.
set4=(--set team.count=4 --set duration=8)
net=(--loopback --domain 1 --tag "$tag" --max-participants 12)  # a domain of its own: ports apart from the other DDS tests
"$bin" run --out "$tmp/inside" "${set4[@]}" -q
"$bin" agent --id 0 "${set4[@]}" --set controller.gain=3 "${net[@]}" -q --idle-timeout 5 > /dev/null 2>&1 &
"$bin" agent --id 0 "${set4[@]}" --set controller.gain=3 "${net[@]}" --keystore "$keys" --enclave uav1 -q --idle-timeout 5 \
  > /dev/null 2> "$tmp/intruder.txt" &
intruder=$!
for id in 0 1 2 3; do "$bin" agent --id "$id" "${set4[@]}" "${net[@]}" --keystore "$keys" -q & done
"$bin" world --out "$tmp/secure" "${set4[@]}" "${net[@]}" --keystore "$keys" --startup-timeout 30 --reply-timeout 60 -q || fail "the secure world failed"
for f in metrics.csv trajectories.csv; do
  cmp -s "$tmp/inside/$f" "$tmp/secure/$f" || fail "an intruder changed the secure run's $f"
done
set +e
wait $intruder
status=$?
set -e
[ $status -ne 0 ] || fail "the intruder with uav1's certificate ran as drone 0"
grep -qi "security" "$tmp/intruder.txt" || fail "the intruder's refusal does not say why: $(cat "$tmp/intruder.txt")"

# A drone that rewrites its own signed permissions to take drone 0's topics is refused: the
# signature no longer matches.
forged="$tmp/forged"
cp -r "$keys" "$forged"
sed -i 's|rt/uav1/|rt/uav0/|g' "$forged/enclaves/voroswarm/uav1/permissions.p7s"
set +e
"$bin" agent --id 0 "${set4[@]}" "${net[@]}" --keystore "$forged" --enclave uav1 -q --idle-timeout 2 > /dev/null 2> "$tmp/forged.txt"
status=$?
set -e
[ $status -ne 0 ] || fail "a drone with rewritten permissions ran as drone 0"
grep -qi "participant\|permission" "$tmp/forged.txt" || fail "the rewritten permissions' refusal does not say why: $(cat "$tmp/forged.txt")"

# Control: without security the same intruder does change the run (so the check above can fail).
for id in 0 1 2 3; do "$bin" agent --id "$id" "${set4[@]}" "${net[@]}" -q & done
"$bin" agent --id 0 "${set4[@]}" --set controller.gain=3 "${net[@]}" -q --idle-timeout 5 > /dev/null 2>&1 &
"$bin" world --out "$tmp/open" "${set4[@]}" "${net[@]}" -q || fail "the open world failed"
cmp -s "$tmp/inside/trajectories.csv" "$tmp/open/trajectories.csv" && fail "an open run's intruder changed nothing: the test cannot tell"
# Messages tampered with in flight: a man in the middle preloaded into the world flips the second
# half of every 5th datagram it sends to a drone's data port (Cyclone: 7411 + 250 × domain, every
# other port from there), and the original never leaves. Secure: each is rejected (the crypto
# plugin authenticates every RTPS message), reliability sends it again, and the run is the
# simulator's. Open: the drones take or lose corrupted input and the run changes.
tamper=(env LD_PRELOAD="$shim" ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0" VOROSWARM_TAMPER_EVERY=5
        VOROSWARM_TAMPER_FROM_PORT=$((7411 + 250 * 1)))
for id in 0 1 2 3; do "$bin" agent --id "$id" "${set4[@]}" "${net[@]}" --keystore "$keys" -q > /dev/null 2>&1 & done
"${tamper[@]}" VOROSWARM_TAMPER_LOG="$tmp/secure_flips.txt" "$bin" world --out "$tmp/tampered" "${set4[@]}" "${net[@]}" --keystore "$keys" \
  --startup-timeout 30 --reply-timeout 60 -q 2> "$tmp/tampered.txt" || fail "the secure world under tampering failed: $(cat "$tmp/tampered.txt")"
[ "$(wc -l < "$tmp/secure_flips.txt")" -ge 20 ] || fail "the man in the middle tampered with too few messages to tell"
for f in metrics.csv trajectories.csv; do
  cmp -s "$tmp/inside/$f" "$tmp/tampered/$f" || fail "messages tampered with in flight changed the secure run's $f"
done
for id in 0 1 2 3; do "$bin" agent --id "$id" "${set4[@]}" "${net[@]}" -q --idle-timeout 10 > /dev/null 2>&1 & done
# (A drone that lost a request to the tampering does not answer: waited for briefly.)
"${tamper[@]}" VOROSWARM_TAMPER_LOG="$tmp/open_flips.txt" "$bin" world --out "$tmp/open_tampered" "${set4[@]}" "${net[@]}" --reply-timeout 0.3 -q \
  > /dev/null 2>&1 || fail "the open world under tampering failed"
[ -s "$tmp/open_flips.txt" ] || fail "the man in the middle tampered with nothing in the open run"
cmp -s "$tmp/inside/trajectories.csv" "$tmp/open_tampered/trajectories.csv" && fail "tampering changed nothing in an open run: the test cannot tell"
echo "security test passed"
