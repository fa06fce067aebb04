#!/usr/bin/env bash
# The main job: install, build, and render the paper scenario into out/paper-fig4/:
# summary.json, track.csv, plans.json, figure.png (the whole mission, like the paper's figure 5),
# leg-1.png .. leg-3.png (figures 4(a)-(c)) and mission.mp4 (a frame every 50 steps, HUD on).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
mkdir -p out/paper-fig4
build/uavsim run scenarios/paper-fig4.json --out out/paper-fig4 --force \
  --video out/paper-fig4/mission.mp4 --frame-every 50
