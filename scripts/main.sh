#!/usr/bin/env bash
# The main job: install, build, and run the paper scenario into out/paper-fig4/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/uavsim run scenarios/paper-fig4.json --out out/paper-fig4
