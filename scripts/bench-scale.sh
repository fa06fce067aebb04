#!/usr/bin/env bash
# Builds and runs bench_scale (10 to 100,000 radars; a few minutes, by hand, never in CI), then
# regenerates docs/performance.md's scale table and docs/performance.png from its output.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then  # the figure's only need
  sudo_cmd=(); [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends python3-matplotlib
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target bench_scale
build/bench_scale --benchmark_out=build/bench_scale.json --benchmark_out_format=json
/usr/bin/python3 scripts/scale_report.py build/bench_scale.json \
    --update-doc docs/performance.md --figure docs/performance.png
echo "bench-scale: updated docs/performance.md and docs/performance.png"
