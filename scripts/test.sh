#!/usr/bin/env bash
# Install, build, and run every test: the ordinary build's ctest suite (unit, sim, cli, render,
# golden, viewer, fuzz replays), then the same suite under AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/test-sanitized.sh), then coverage-guided fuzzing of each
# libFuzzer target, a fixed number of inputs from seed 1 (scripts/fuzz.sh). Any failure,
# sanitizer report or fuzzing finding fails the script. docs/fuzzing.md says more.
#
# Extra arguments go to both ctest runs (e.g. -L unit). UAVSIM_TEST_QUICK=1 runs the ordinary
# suite only: a few minutes instead of about 40 minutes on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [ "${UAVSIM_TEST_QUICK:-0}" = 1 ]; then
  echo "test: UAVSIM_TEST_QUICK=1: the sanitized suite and the fuzzing were not run"
  exit 0
fi
scripts/test-sanitized.sh "$@"
scripts/fuzz.sh
