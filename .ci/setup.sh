#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine: installs the missing apt packages, builds zeroset
# in Release, then either renders the showcase or runs the whole test suite.
#   bash .ci/setup.sh showcase   # -> showcase.png
#   bash .ci/setup.sh test       # ctest, all tests
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-showcase}
case "$mode" in showcase|test|build) ;; *) echo "usage: $0 showcase|test|build" >&2; exit 2 ;; esac

# What each package is for: README.md, "Dependencies".
packages=(
    g++ cmake ninja-build pkg-config
    libopenimageio-dev openimageio-tools libopencv-core-dev
    libpng-dev libopenexr-dev
    libyaml-cpp-dev libcli11-dev
    libgtest-dev libbenchmark-dev
    libmpfr-dev libgmp-dev
    libassimp-dev libcgal-dev
    povray povray-includes povray-examples
    blender libegl1 libegl-mesa0 python3
)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "== installing: ${missing[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=${ZEROSET_BUILD_DIR:-build}
echo "== building in $build (Release)"
mkdir -p "$build"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)"

case "$mode" in
showcase)
    "$build/zeroset" render -o showcase.png
    echo "== wrote showcase.png"
    ;;
test)
    ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 600
    ;;
esac
