#!/usr/bin/env bash
# Builds the Debian package build-package/uavsim_VERSION_ARCH.deb (CPack, cmake/packaging.cmake):
# a Release build of the program and the Python module in its own folder, build-package/, for
# the prefix /usr, without the tests and benchmarks. Prints the package's path last.
# scripts/test-package.sh installs it into a fresh Debian 12 root and runs it there.
#
#   scripts/package.sh              as above
#   scripts/package.sh build        packages the Release build already in build/ (what
#                                   scripts/test.sh --full does, so that CI builds once): the
#                                   package's files are the install rules' files, which the
#                                   tests and benchmarks of that build do not add to, and CPack
#                                   installs them under /usr whatever the build's own prefix
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
dir=${1:-build-package}
if [ "$dir" = build-package ]; then
  cmake -S . -B build-package -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
    -DUAVSIM_BUILD_TESTS=OFF -DUAVSIM_BUILD_BENCH=OFF
fi
[ -f "$dir/CPackConfig.cmake" ] || { echo "package: $dir is not a configured build" >&2; exit 1; }
cmake --build "$dir" -j "$(nproc)"
# One package in the folder: the one just made (an older version's would be taken for it).
rm -f "$dir"/uavsim_*.deb
(cd "$dir" && cpack -G DEB -D CPACK_PACKAGING_INSTALL_PREFIX=/usr)
debs=("$dir"/uavsim_*.deb)
if [ ${#debs[@]} -ne 1 ] || [ ! -f "${debs[0]}" ]; then
  echo "package: expected one $dir/uavsim_*.deb, found: ${debs[*]}" >&2
  exit 1
fi
echo "package: $(realpath "${debs[0]}")"
