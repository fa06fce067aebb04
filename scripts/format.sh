#!/usr/bin/env bash
# Formats every C++ file of src, tests and bench as .clang-format says (the ctest
# Layout.SourcesAreFormatted checks it).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files 'src/*.h' 'src/*.cpp' 'tests/*.h' 'tests/*.cpp' 'bench/*.h' 'bench/*.cpp' |
  xargs clang-format --style=file -i
