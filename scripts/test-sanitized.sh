#!/usr/bin/env bash
# Builds the tests with AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/ and runs
# them with ctest: every suite (unit, sim, cli, render, golden, viewer, the fuzz replays). Any
# report aborts its test, so it fails. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# -O1: a third of -O3's compile time under the sanitizers (the build is most of this script's
# time on two cores) and still fast enough to run. The numbers do not depend on it: no FMA
# contraction, no fast-math (CMakeLists.txt), so the golden images are compared as they are.
# No benchmarks: they measure speed, which a sanitized build does not have.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DUAVSIM_SANITIZE=address,undefined -DUAVSIM_BUILD_BENCH=OFF -DUAVSIM_WERROR=ON
cmake --build build-asan -j "$(nproc)"
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" "$@"
