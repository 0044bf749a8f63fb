#!/usr/bin/env bash
# End-to-end checks of `voroswarm eval`: the built-in default, a bundled example, and bad input
# (exit status 2 with file, line and key in the message).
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
echo "cli smoke test passed"
