#!/usr/bin/env bash
# Set-up step of sdpd-ve: install the Debian packages in tools/debian-packages.txt that are
# missing, and make Debian trixie's LAMMPS source package reachable for tools/fetch-lammps.sh.
# Idempotent: a second run does nothing but check.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$here/debian-packages.txt")
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo_=""
[[ $(id -u) -eq 0 ]] || sudo_="sudo"
srclist=/etc/apt/sources.list.d/sdpd-ve-trixie-src.sources
need_update=0
if [[ ! -f $srclist ]]; then
  # Only a deb-src entry: a trixie 'deb' line would offer to upgrade a Debian 12 system.
  $sudo_ tee "$srclist" >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  need_update=1
fi
if (( ${#missing[@]} )) || (( need_update )); then
  echo "sdpd-ve setup: installing ${missing[*]:-nothing} (apt-get update first)"
  $sudo_ apt-get update -qq
  if (( ${#missing[@]} )); then
    DEBIAN_FRONTEND=noninteractive $sudo_ apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
fi
echo "sdpd-ve setup: Debian packages present"
