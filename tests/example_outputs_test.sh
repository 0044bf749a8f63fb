#!/usr/bin/env bash
# Every example's outputs are the bytes recorded in golden/example_outputs.sha256 (see
# golden/example_runs.sh for the runs and what is left out). Usage: example_outputs_test.sh VOROSWARM
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$here/golden/example_runs.sh" "$1" "$tmp/out"
cd "$tmp/out"
find . -type f | sort > "$tmp/files"
awk '{print $2}' "$here/golden/example_outputs.sha256" | sort > "$tmp/expected_files"
if ! diff "$tmp/expected_files" "$tmp/files"; then
  echo "FAIL: the runs wrote other files than recorded" >&2
  exit 1
fi
sha256sum --quiet -c "$here/golden/example_outputs.sha256"
echo "example outputs: $(wc -l < "$tmp/files") files, the recorded bytes"
