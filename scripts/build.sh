#!/usr/bin/env bash
# Installs what is missing, configures (Release) and builds everything into build/. Arguments
# go to the configure step (scripts/test.sh passes -DUAVSIM_WERROR=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j "$(nproc)"
