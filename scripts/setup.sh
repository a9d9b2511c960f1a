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
find_missing() {
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
}
find_missing
# The README's two commands started side by side on a fresh machine would race for dpkg's lock and
# the second would fail; it waits for the first instead, then installs only what is still missing.
if ((${#missing[@]} > 0)); then
  exec 9>"${TMPDIR:-/tmp}/rocksph-setup.lock"
  flock -n 9 || { echo "setup: another set-up is installing; waiting for it"; flock 9; find_missing; }
fi
if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" = 0 ] || sudo=sudo
# Any other apt user (unattended upgrades) is waited for too, up to 10 minutes.
apt=($sudo apt-get -o DPkg::Lock::Timeout=600)
"${apt[@]}" update -qq
DEBIAN_FRONTEND=noninteractive "${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}"
