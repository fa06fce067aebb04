#!/usr/bin/env bash
# Install, build, and run every test (unit, sim, render, golden) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
