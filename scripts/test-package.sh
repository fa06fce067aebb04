#!/usr/bin/env bash
# Tests the Debian package on a machine that has never seen the source tree: builds the .deb
# (scripts/package.sh), installs it with apt-get into a fresh Debian 12 (bookworm) root made by
# debootstrap --variant=minbase, and runs there, in a chroot with a clean environment:
#   - uavsim --version                 must print "uavsim VERSION" (VERSION from CMakeLists.txt);
#   - uavsim run /usr/share/uavsim/scenarios/paper-fig4.json --out /tmp/r
#                                      must exit 0 with outcome all_targets_hit in summary.json,
#                                      and its figure.png must be docs/paper-fig4-figure.png's
#                                      bytes (the renderer found its font and draws as here);
#   - python3 -c "import uavsim; print(uavsim.__version__)", no PYTHONPATH: must print VERSION.
# The fresh root is made once and kept as build-package/bookworm-minbase.tar; each run unpacks a
# pristine copy of it (build-package/test-root, removed on exit). The .debs apt downloads are kept
# in build-package/apt-archives so that a second run does not fetch them again.
# Needs root (mount, chroot); as another user it runs those steps with sudo.
#
#   scripts/test-package.sh           packages its own build (build-package/)
#   scripts/test-package.sh build     packages the Release build in build/ instead
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS

fail() {
  echo "test-package: FAILED: $*" >&2
  exit 1
}

as_root=()
if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi

scripts/install-deps.sh package
# The package of an existing Release build when one is named (scripts/test.sh --full: build/),
# else of its own build in build-package/.
pkgdir=${1:-build-package}
mkdir -p build-package
scripts/package.sh "$pkgdir"
debs=("$pkgdir"/uavsim_*.deb)
deb=${debs[0]}
version=$(sed -n 's/^project(uavsim VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
[ -n "$version" ] || fail "no project(uavsim VERSION ...) in CMakeLists.txt"

# The mirror this machine's apt uses (deb.debian.org unless configured otherwise).
sources=/etc/apt/sources.list.d/debian.sources
mirror=$(awk '$1 == "URIs:" { print $2; exit }' "$sources" 2>/dev/null || true)
mirror=${mirror:-http://deb.debian.org/debian}

cache=build-package/bookworm-minbase.tar
root=build-package/test-root
archives=build-package/apt-archives

# Unmounts what a run mounted in $root (also what a killed run left) and removes $root; never
# removes it while anything is still mounted below it (rm would reach into the mounted files).
release_root() {
  local m
  for m in dev/pts proc; do
    if mountpoint -q "$root/$m"; then
      "${as_root[@]}" umount "$root/$m" || "${as_root[@]}" umount -l "$root/$m" || true
    fi
  done
  for m in dev/pts proc; do
    if mountpoint -q "$root/$m"; then
      echo "test-package: $root/$m is still mounted; not removing $root" >&2
      return 1
    fi
  done
  "${as_root[@]}" rm -rf --one-file-system "$root"
}

if [ ! -f "$cache" ]; then
  echo "test-package: making a fresh Debian 12 root with debootstrap from $mirror (once; cached in $cache)"
  fresh=build-package/bookworm-debootstrap
  "${as_root[@]}" rm -rf --one-file-system "$fresh"
  "${as_root[@]}" debootstrap --variant=minbase bookworm "$fresh" "$mirror" \
    > build-package/debootstrap.log 2>&1 ||
    fail "debootstrap failed (build-package/debootstrap.log: $(tail -n 1 build-package/debootstrap.log))"
  # As `apt-get clean` leaves it: the .debs debootstrap installed are not part of the system.
  "${as_root[@]}" find "$fresh/var/cache/apt/archives" -maxdepth 1 -name '*.deb' -delete
  "${as_root[@]}" tar -C "$fresh" -cf "$cache.part" .
  "${as_root[@]}" mv "$cache.part" "$cache"
  "${as_root[@]}" rm -rf --one-file-system "$fresh"
fi

release_root
trap 'release_root' EXIT
"${as_root[@]}" mkdir -p "$root" "$archives"
"${as_root[@]}" tar -C "$root" -xf "$cache"
# The same archive (and suites: updates, security) as this machine, so the package meets the
# library versions it was built against; a resolver to reach it.
if [ -f "$sources" ]; then
  "${as_root[@]}" rm -f "$root/etc/apt/sources.list"
  "${as_root[@]}" cp "$sources" "$root/etc/apt/sources.list.d/debian.sources"
fi
"${as_root[@]}" cp -L /etc/resolv.conf "$root/etc/resolv.conf"
# debootstrap made /dev's nodes (null, zero, urandom, tty, ptmx); mounted: /proc (the program
# finds its share/uavsim through /proc/self/exe) and a private devpts for dpkg's terminal log.
"${as_root[@]}" mount -t proc proc "$root/proc"
"${as_root[@]}" mount -t devpts -o newinstance,ptmxmode=0666 devpts "$root/dev/pts"
# Downloads of earlier runs, hard-linked in (the root itself stays as debootstrap made it).
"${as_root[@]}" find "$archives" -maxdepth 1 -name '*.deb' -exec cp -l -n -t "$root/var/cache/apt/archives" {} +
"${as_root[@]}" cp "$deb" "$root/tmp/"

# Runs a command in the root with a clean environment: nothing of this shell's PATH, PYTHONPATH
# or pyenv leaks in.
in_root() {
  "${as_root[@]}" chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
    LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive "$@"
}

echo "test-package: installing $(basename "$deb") into the fresh root"
in_root apt-get update -q > build-package/test-apt.log 2>&1 ||
  fail "apt-get update in the fresh root (build-package/test-apt.log)"
# Depends only: the checks below need nothing that is only recommended (ffmpeg, matplotlib),
# and leaving them out shows that the Depends alone make a working program.
in_root apt-get install -y -q --no-install-recommends "/tmp/$(basename "$deb")" \
  >> build-package/test-apt.log 2>&1 ||
  fail "apt-get install ./$(basename "$deb") in the fresh root (build-package/test-apt.log: $(tail -n 1 build-package/test-apt.log))"
"${as_root[@]}" find "$root/var/cache/apt/archives" -maxdepth 1 -name '*.deb' \
  -exec cp -l -n -t "$archives" {} +

echo "test-package: uavsim --version"
got=$(in_root uavsim --version) || fail "uavsim --version exited with status $?"
[ "$got" = "uavsim $version" ] || fail "uavsim --version printed '$got', expected 'uavsim $version'"

echo "test-package: uavsim run /usr/share/uavsim/scenarios/paper-fig4.json --out /tmp/r"
in_root uavsim run /usr/share/uavsim/scenarios/paper-fig4.json --out /tmp/r ||
  fail "uavsim run of the installed paper scenario exited with status $?"
outcome=$(in_root python3 -c 'import json; print(json.load(open("/tmp/r/summary.json"))["outcome"])') ||
  fail "no readable /tmp/r/summary.json in the root"
[ "$outcome" = all_targets_hit ] || fail "the paper scenario's outcome is '$outcome', expected all_targets_hit"
cmp -s "$root/tmp/r/figure.png" docs/paper-fig4-figure.png ||
  fail "the installed program's figure.png differs from docs/paper-fig4-figure.png"

echo "test-package: python3 -c 'import uavsim; print(uavsim.__version__)'"
got=$(in_root python3 -c 'import uavsim; print(uavsim.__version__)') ||
  fail "python3 could not import the installed uavsim module"
[ "$got" = "$version" ] || fail "uavsim.__version__ is '$got', expected '$version'"

trap - EXIT
release_root
echo "test-package: OK: $(basename "$deb") installs into a fresh Debian 12 root and runs there ($((SECONDS - start)) s)"
