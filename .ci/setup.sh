#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine: installs the missing apt packages, builds zeroset
# in Release, then either renders the showcase or runs the whole test suite.
#   bash .ci/setup.sh showcase   # -> showcase.png
#   bash .ci/setup.sh test       # ctest, all tests; then the same suite built with clang-16 under
#                                # ASan + UBSan + LSan (build-asan): every fuzz target's fixed,
#                                # seeded run and the mutation tests of compare
#   bash .ci/setup.sh sanitize   # only the sanitizer build, its suite and the fuzz targets
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-showcase}
case "$mode" in showcase|test|build|sanitize) ;; *) echo "usage: $0 showcase|test|build|sanitize" >&2; exit 2 ;; esac

# What each package is for: README.md, "Dependencies".
packages=(
    g++ cmake ninja-build pkg-config
    libopenimageio-dev openimageio-tools libopencv-core-dev
    libpng-dev libopenexr-dev
    libyaml-cpp-dev libcli11-dev
    libgtest-dev libbenchmark-dev
    libmpfr-dev libgmp-dev
    libassimp-dev libcgal-dev
    povray povray-includes povray-examples fonts-dejavu-core
    blender libegl1 libegl-mesa0 python3
    clang-16 libclang-rt-16-dev libfuzzer-16-dev llvm-16 clang-format-16
    slurmctld slurmd slurm-client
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
    # The Slurm (and munge) package scripts try to start their daemons; the tests start their own
    # (tests/slurm/cluster.py). A policy-rc.d that exits 101 forbids it; it is removed afterwards,
    # on failure too, unless it was there before.
    policy=/usr/sbin/policy-rc.d made_policy=0
    if [ ! -e "$policy" ]; then
        made_policy=1
        trap '$sudo rm -f "$policy"' EXIT
        trap 'exit 130' INT TERM
        printf '#!/bin/sh\nexit 101\n' | $sudo tee "$policy" > /dev/null
        $sudo chmod 755 "$policy"
    fi
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
    if ((made_policy)); then
        $sudo rm -f "$policy"
        trap - EXIT INT TERM
    fi
fi

# The sanitizer build: clang-16, AddressSanitizer + UndefinedBehaviorSanitizer on everything,
# assertions on, LeakSanitizer on, and the fuzz targets of tests/fuzz. Its ctest runs the whole
# suite (the command-line tests call this build's zeroset), every fuzz target the deterministic
# way (tests/fuzz/run.sh: the same inputs on every run; their hash is printed and compared), and,
# with the mutants compiled in (core/mutation.h; off unless ZEROSET_MUTANT is set), the mutation
# tests of compare (tests/mutation).
sanitize() {
    local asan=${ZEROSET_ASAN_BUILD_DIR:-build-asan}
    echo "== building in $asan (clang-16, ASan + UBSan + LSan, fuzz targets)"
    mkdir -p "$asan"
    cmake -S . -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-16 \
        -DZEROSET_FUZZ=ON -DZEROSET_MUTATIONS=ON -DZEROSET_BUILD_BENCH=OFF \
        > "$asan/configure.log" 2>&1 ||
        { cat "$asan/configure.log"; exit 1; }
    cmake --build "$asan" -j "$(nproc)"
    # Left out here (the Release suite runs them): the tests whose time is spent in the host
    # programs they drive, Blender's Cycles renders and Slurm's daemons, which are not built with
    # the sanitizers; the zeroset code they reach is the rest of this suite's and the fuzzers'.
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        ctest --test-dir "$asan" --output-on-failure -j "$(nproc)" --timeout 900 \
        -E '^(blender_addon|slurm_cluster_selftest|slurm_zeroset_cluster)$'
    echo "== fuzz inputs run by the suite (the same on every run and machine):"
    for f in "$asan"/fuzz-hashes/*.txt; do
        case "$f" in *.dry.txt) ;; *) echo "   $(basename "$f" .txt): $(cat "$f")" ;; esac
    done
}

if [ "$mode" = sanitize ]; then
    sanitize
    exit 0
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
    sanitize
    ;;
esac
