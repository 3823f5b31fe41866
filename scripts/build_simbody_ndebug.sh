#!/bin/bash
# Optional, for speed only: build Simbody from Debian's own source package with NDEBUG (Debian's binary package is
# built without it, and Whirl must then not define NDEBUG either: the layout of an internal Simbody cache class
# depends on it), install it into PREFIX, and configure a Whirl build against it with NDEBUG.
#
#   bash scripts/build_simbody_ndebug.sh [PREFIX] [WHIRL_BUILD_DIR]
#     PREFIX            install folder of the NDEBUG Simbody (default: ./simbody-ndebug)
#     WHIRL_BUILD_DIR   the Whirl build folder configured against it (default: ./build-ndebug)
#
# Same Simbody version and Debian patches as the installed libsimbody-dev, same -O2 as Debian's build; the only
# difference is -DNDEBUG (Simbody's Release flags). CI and the default build use Debian's binary package;
# README "Performance" gives the measured difference. Needs network access to deb.debian.org (or deb-src lines
# for `apt-get source`) and about 10 minutes on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prefix=$(realpath -m "${1:-$here/simbody-ndebug}")
wbuild=$(realpath -m "${2:-$here/build-ndebug}")
version=$(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null || true)
if [ -z "$version" ]; then
    echo "build_simbody_ndebug.sh: libsimbody-dev is not installed (run scripts/setup.sh first)" >&2
    exit 2
fi
upstream=${version%-*}          # 3.7+dfsg
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! apt-get source --download-only "simbody=$version" >/dev/null 2>&1; then
    base=http://deb.debian.org/debian/pool/main/s/simbody
    curl -sSfLO "$base/simbody_${upstream}.orig.tar.xz"
    curl -sSfLO "$base/simbody_${version}.debian.tar.xz"
fi
tar xf "simbody_${upstream}.orig.tar.xz"
src=$(find . -maxdepth 1 -type d -name 'simbody-*' | head -1)
tar xf "simbody_${version}.debian.tar.xz" -C "$src"
(cd "$src" && while read -r p; do [ -n "$p" ] && patch -p1 -s < "debian/patches/$p"; done < debian/patches/series)
log="$prefix.build.log"   # the Simbody build's output (compiler warnings of Simbody's own sources included)
mkdir -p "$(dirname "$prefix")"
run() { "$@" >>"$log" 2>&1 || { echo "build_simbody_ndebug.sh: '$*' failed; the end of $log:" >&2; tail -20 "$log" >&2; exit 1; }; }
: >"$log"
run cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec" \
    -DBUILD_TESTING=OFF -DBUILD_STATIC_LIBRARIES=OFF
grep -q -- '-DNDEBUG' "$src/build/CMakeCache.txt" || { echo "build_simbody_ndebug.sh: Simbody's Release flags lack -DNDEBUG" >&2; exit 1; }
run cmake --build "$src/build" -j"$(nproc)"
run cmake --install "$src/build"
echo "Simbody $version with NDEBUG installed in $prefix"
cfg=$(find "$prefix" -name SimbodyConfig.cmake | head -1)
cmake -S "$here" -B "$wbuild" -DCMAKE_BUILD_TYPE=Release -DWHIRL_SIMBODY_NDEBUG=ON -DSimbody_DIR="$(dirname "$cfg")" >/dev/null
echo "Whirl configured against it in $wbuild: cmake --build $wbuild -j$(nproc)"
