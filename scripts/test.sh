#!/usr/bin/env bash
# Install what is missing, build, and run the tests.
#
#   scripts/test.sh            the ordinary build's ctest suite (unit, sim, cli, render, golden,
#                              viewer, python, fuzz replays): a few minutes after the build
#   scripts/test.sh --full     the same, then the Debian package of that build installed into a
#                              fresh Debian 12 root and run there (scripts/test-package.sh),
#                              then the suite again under AddressSanitizer and
#                              UndefinedBehaviorSanitizer (scripts/test-sanitized.sh), then
#                              coverage-guided fuzzing of each libFuzzer target, a fixed number of
#                              inputs from seed 1 (scripts/fuzz.sh); what .ci/run runs
#
# Any failure, sanitizer report or fuzzing finding fails the script (docs/fuzzing.md). Other
# arguments go to every ctest run (e.g. -L unit, -R World).
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
ctest_args=()
for arg in "$@"; do
  if [ "$arg" = --full ]; then full=1; else ctest_args+=("$arg"); fi
done
scripts/build.sh -DUAVSIM_WERROR=ON  # a warning fails the tests, as in CI
ctest --test-dir build --output-on-failure -j "$(nproc)" "${ctest_args[@]}"
if [ "$full" = 0 ]; then
  echo "test: the ordinary suite passed; scripts/test.sh --full adds the package, the sanitized suite and the fuzzing"
  exit 0
fi
scripts/test-package.sh build
scripts/test-sanitized.sh "${ctest_args[@]}"
scripts/fuzz.sh
