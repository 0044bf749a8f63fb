#!/usr/bin/env bash
# Installs every build and test dependency of voroswarm from Debian's apt. Idempotent: packages
# already present are left alone. This is the only place dependencies come from.
#
# Python: the bindings, their tests and the plots use Debian's interpreter, /usr/bin/python3, with
# Debian's python3-* packages below; a `python3` earlier on the PATH is a separate interpreter
# that does not see them.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev libcgal-dev libgmp-dev libmpfr-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libceres-dev libgeographiclib-dev
  cyclonedds-dev cyclonedds-tools openssl libssl-dev
  pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest python3-scipy
  clang libclang-rt-14-dev
  chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
else
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm, pinned by each folder's package-lock.json: the replay viewer's packages (three.js, uPlot;
# esbuild bundles them into the library at build time; puppeteer-core and pngjs drive Debian's
# chromium in its test), and the MCAP project's own reader for the test that reads run.mcap back.
root="$(cd "$(dirname "$0")/.." && pwd)"
npm_install() {  # folder, a package that shows it is installed
  if [ -d "$1/node_modules/$2" ]; then
    echo "setup: ${1#"$root"/}'s npm packages already installed"
    return
  fi
  command -v npm > /dev/null || { echo "setup: npm is needed for ${1#"$root"/} (Node.js 18 or later)" >&2; exit 1; }
  echo "setup: npm ci in ${1#"$root"/}"
  (cd "$1" && npm ci --no-audit --no-fund --silent)
}
npm_install "$root/viewer" puppeteer-core
npm_install "$root/tests/mcap" @mcap/core
