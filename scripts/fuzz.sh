#!/usr/bin/env bash
# Coverage-guided fuzzing with libFuzzer (Debian's clang 14, with AddressSanitizer and
# UndefinedBehaviorSanitizer): builds the targets of tests/fuzz into build-fuzz/ and runs each
# for a bounded time, from its seed corpus and its regressions (docs/fuzzing.md).
#
#   scripts/fuzz.sh                              CI's run: libFuzzer seed 1 and a fixed number of
#                                                inputs per target (about a minute each here), from
#                                                the repository's corpus alone, in a build whose
#                                                targets run on one thread, so every machine
#                                                fuzzes the same inputs (docs/fuzzing.md)
#   scripts/fuzz.sh SECONDS [TARGET...]          SECONDS per target, seed UAVSIM_FUZZ_SEED (0:
#                                                a new one each run, the default)
#
# A finding (a crash, a sanitizer report, a failed invariant, an input slower than 60 s or one
# that takes more than 2.5 GB) stops that target, is saved under build-fuzz/findings/TARGET/,
# and makes the script fail once every target has run. New inputs go to build-fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A ci_runs=([loader]=100000 [planner]=400 [world]=150)
ci=0
if [ $# -eq 0 ]; then
  ci=1
  seconds=180  # a cap only: the runs above end each target first
else
  seconds="$1"
  shift
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(loader planner world)

scripts/install-deps.sh fuzz
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" -DUAVSIM_SANITIZE=address,undefined -DUAVSIM_FUZZ=ON \
  -DUAVSIM_BUILD_BENCH=OFF -DUAVSIM_WERROR=ON
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

declare -A max_len=([loader]=8192 [planner]=512 [world]=1024)
failed=()
for t in "${targets[@]}"; do
  work="build-fuzz/corpus/$t" findings="build-fuzz/findings/$t"
  # CI's run starts from the repository's inputs alone: a corpus grown by earlier runs on this
  # machine would make seed 1 fuzz other inputs than on a fresh one.
  [ "$ci" = 1 ] && work="build-fuzz/corpus-ci/$t" && rm -rf "$work"
  mkdir -p "$work" "$findings"
  dict=()
  [ -f "tests/fuzz/$t.dict" ] && dict=(-dict="tests/fuzz/$t.dict")
  echo "fuzz: $t ($([ "$ci" = 1 ] && echo "${ci_runs[$t]} inputs, seed 1" || echo "$seconds s"))"
  budget=(-seed="${UAVSIM_FUZZ_SEED:-0}")
  [ "$ci" = 1 ] && budget=(-seed=1 -runs="${ci_runs[$t]}")
  if ! "build-fuzz/fuzz_$t" "${budget[@]}" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2560 \
      -max_len="${max_len[$t]:-4096}" -print_final_stats=1 -artifact_prefix="$findings/" \
      "${dict[@]}" "$work" "tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t" \
      > "build-fuzz/fuzz-$t.log" 2>&1; then
    failed+=("$t")
    tail -n 60 "build-fuzz/fuzz-$t.log"
    echo "fuzz: $t FOUND a problem; the input is in $findings/:"
    ls -l "$findings"
    echo "  reproduce: build-fuzz/fuzz_$t $findings/<file>"
    echo "  once fixed, add the input to tests/fuzz/regressions/$t/ (docs/fuzzing.md)"
  else
    grep -E "^stat::(number_of_executed_units|peak_rss_mb)|Done [0-9]+ runs" \
      "build-fuzz/fuzz-$t.log" | sed "s/^/fuzz: $t: /"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}"
  exit 1
fi
echo "fuzz: ${targets[*]}: no findings"
