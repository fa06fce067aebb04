#!/usr/bin/env bash
# Builds and runs bench_scale (10 to 100,000 radars; a few minutes, by hand, never in CI), then
# regenerates docs/performance.md's scale table and docs/performance.png from its output.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
sudo_cmd=(); [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then  # the figure's only need
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends python3-matplotlib
fi
if [ ! -x /usr/bin/time ]; then  # wall time and peak memory of whole commands
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends time
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target bench_scale scale_scenario uavsim
build/bench_scale --benchmark_out=build/bench_scale.json --benchmark_out_format=json

# Whole commands on scale scenarios: `uavsim plan` (load, roadmap, one plan) and `uavsim run`
# (three targets that move, every replan, figure.png and the three legs), wall time and peak
# memory from /usr/bin/time.
runs=build/scale_runs.json
echo "[" > "$runs"
sep=""
for n in 1000 10000 100000; do
  build/scale_scenario "$n" uniform > "build/scale-$n.json"
  threats=$(( n + n / 4 ))
  for cmd in "plan build/scale-$n.json" "run build/scale-$n.json --out build/scale-run-$n"; do
    rm -rf "build/scale-run-$n"
    /usr/bin/time -f "%e %M" -o build/scale_time.txt build/uavsim $cmd > /dev/null
    read -r wall kb < build/scale_time.txt
    printf '%s{"radars": %d, "threats": %d, "command": "uavsim %s", "wall_s": %s, "peak_kb": %s}\n' \
      "$sep" "$n" "$threats" "${cmd%% *} scale-$n.json" "$wall" "$kb" >> "$runs"
    sep=","
  done
done
echo "]" >> "$runs"

/usr/bin/python3 scripts/scale_report.py build/bench_scale.json --runs "$runs" \
    --update-doc docs/performance.md --figure docs/performance.png
echo "bench-scale: updated docs/performance.md and docs/performance.png"
