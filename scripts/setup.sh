#!/usr/bin/env bash
# Installs the Debian 12 packages rocksph needs; skips apt entirely when all are present.
# Runs as root on a fresh machine (or with sudo otherwise). Idempotent.
set -euo pipefail
packages=(
  g++ cmake make git pkg-config
  clang-14 libomp-14-dev libclang-rt-14-dev
  libeigen3-dev libgsl-dev nlohmann-json3-dev libcli11-dev libssl-dev
  libgtest-dev librapidcheck-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  gnuplot-nox jq libxml2-utils strace
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" = 0 ] || sudo=sudo
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
