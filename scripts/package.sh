#!/usr/bin/env bash
# Builds the Debian package build-package/uavsim_VERSION_ARCH.deb (CPack, cmake/packaging.cmake):
# a Release build of the program and the Python module in its own folder, build-package/, for
# the prefix /usr, without the tests and benchmarks. Prints the package's path last.
# scripts/test-package.sh installs it into a fresh Debian 12 root and runs it there.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build-package -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DUAVSIM_BUILD_TESTS=OFF -DUAVSIM_BUILD_BENCH=OFF
cmake --build build-package -j "$(nproc)"
# One package in the folder: the one just made (an older version's would be taken for it).
rm -f build-package/uavsim_*.deb
(cd build-package && cpack -G DEB)
debs=(build-package/uavsim_*.deb)
if [ ${#debs[@]} -ne 1 ] || [ ! -f "${debs[0]}" ]; then
  echo "package: expected one build-package/uavsim_*.deb, found: ${debs[*]}" >&2
  exit 1
fi
echo "package: $(realpath "${debs[0]}")"
