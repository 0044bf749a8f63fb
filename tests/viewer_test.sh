#!/usr/bin/env bash
# The replay viewer in headless Chromium (viewer/test/replay_test.mjs; its npm packages and
# Debian's chromium are installed by scripts/setup.sh). Usage: viewer_test.sh VOROSWARM [--update]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ -d "$here/../viewer/node_modules/puppeteer-core" ] || { echo "viewer_test: viewer/node_modules is missing; run scripts/setup.sh" >&2; exit 1; }
command -v chromium > /dev/null || [ -n "${CHROMIUM:-}" ] || { echo "viewer_test: chromium is missing; run scripts/setup.sh" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
node "$here/../viewer/test/replay_test.mjs" "$1" "$tmp" "${2:-}"
