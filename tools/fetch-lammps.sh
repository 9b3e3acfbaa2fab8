#!/usr/bin/env bash
# Fetch the pinned LAMMPS source (4Feb2025) from Debian's source package into a cache directory
# outside any build tree, verify its checksum and unpack it. Prints the source directory.
#   usage: tools/fetch-lammps.sh CACHE_DIR
# A later Debian revision ships the same orig tarball, so the tarball's checksum is the pin.
set -euo pipefail
cache=${1:?usage: fetch-lammps.sh CACHE_DIR}
version=20250204+dfsg.1
tarball=lammps_${version}.orig.tar.xz
sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
srcdir=$cache/lammps-4Feb2025
mkdir -p "$cache"
cd "$cache"
if [[ -f $srcdir/src/lammps.h && -f $srcdir/.sdpd-ve-verified ]]; then
  echo "$srcdir"; exit 0
fi
if [[ ! -f $tarball ]] || ! echo "$sha256  $tarball" | sha256sum -c --status; then
  rm -f "$tarball"
  echo "fetch-lammps: downloading Debian source package lammps ($version)" >&2
  apt-get source --download-only --tar-only "lammps=${version}-2" >&2 \
    || apt-get source --download-only --tar-only -t trixie lammps >&2
fi
echo "$sha256  $tarball" | sha256sum -c --status \
  || { echo "fetch-lammps: checksum mismatch for $cache/$tarball" >&2; exit 1; }
rm -rf "$srcdir"
tar -xJf "$tarball"
[[ -f $srcdir/src/lammps.h ]] || { echo "fetch-lammps: $tarball did not unpack to $srcdir" >&2; exit 1; }
touch "$srcdir/.sdpd-ve-verified"
echo "$srcdir"
