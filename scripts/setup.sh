#!/usr/bin/env bash
# Installs the Debian packages Reeb_skeleton needs, when they are missing.
# Run as root (or with sudo available).  Safe to run repeatedly.
set -euo pipefail

packages=(cmake make g++ libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev
          libboost-graph-dev libspectra-dev catch2 libtbb-dev ccache
          nlohmann-json3-dev libcli11-dev doxygen)
# `scripts/setup.sh --sanitizers` adds what the ASan/UBSan build and the fuzzers need.
[ "${1:-}" = "--sanitizers" ] && packages+=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then sudo=""
elif command -v sudo >/dev/null 2>&1; then sudo="sudo"
else
  echo "setup: missing Debian packages: ${missing[*]} (run this script as root)" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
