#!/usr/bin/env bash
# Shows what adding a planning method takes (docs/planner.md, "Adding a method"): applies
# tests/planner/toy_method.patch to a copy of this checkout, checks that it changes exactly two
# files, builds that copy's uavsim and uses the new method through the command line: listed by
# `uavsim methods`, accepted by --method, by `compare --methods` and by a scenario file, with
# the plan and the refusal it gives. By hand (a second build: a few minutes with a warm ccache),
# not in CI; CI checks that the patch still applies (Layout.ToyMethodPatchApplies).
#   scripts/try-toy-method.sh [DIR]     (default build-toy)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-toy}
patch=tests/planner/toy_method.patch

rm -rf "$dir"
mkdir -p "$dir"
git ls-files -z | xargs -0 cp --parents -t "$dir"
git apply --directory="$dir" "$patch"

changed=$(diff -rq . "$dir" --exclude=.git --exclude='build*' --exclude="$(basename "$dir")" \
  | grep -v "^Only in \.[:/]" || true)
echo "the patch changes:"
echo "$changed" | sed 's/^/  /'
if [ "$(echo "$changed" | wc -l)" -ne 2 ]; then
  echo "try-toy-method: the toy method touches $(echo "$changed" | wc -l) files, not 2" >&2
  exit 1
fi

cmake -S "$dir" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DUAVSIM_BUILD_TESTS=OFF \
  -DUAVSIM_BUILD_BENCH=OFF -DUAVSIM_PYTHON=OFF > /dev/null
cmake --build "$dir/build" -j "$(nproc)" --target uavsim > /dev/null
uavsim="$dir/build/uavsim"

fail() { echo "try-toy-method: $*" >&2; exit 1; }
"$uavsim" methods | grep -q '^straight ' || fail "uavsim methods does not list straight"
"$uavsim" plan scenarios/paper-fig4.json --method straight --target 2 --json > "$dir/T2.json" ||
  fail "no straight plan to T2"
grep -q '"method": "straight"' "$dir/T2.json" || fail "the plan does not name its method"
status=0
"$uavsim" plan scenarios/paper-fig4.json --method straight --target 1 > "$dir/T1.txt" || status=$?
[ "$status" -eq 1 ] && grep -q "crosses a kill zone" "$dir/T1.txt" ||
  fail "the straight line to T1 should be refused (status $status)"
"$uavsim" compare scenarios/paper-fig4.json --methods paper,straight --target 2 \
  --out "$dir/compare" > /dev/null || fail "compare --methods paper,straight failed"
sed 's/"method": "paper"/"method": "straight"/' scenarios/paper-fig4.json > "$dir/s.json"
grep -q '"method": "straight"' "$dir/s.json" || fail "could not make the scenario"
"$uavsim" validate "$dir/s.json" > /dev/null || fail "a scenario with planner.method straight"
echo "try-toy-method: the straight method works through two changed files (see $dir/compare)"
