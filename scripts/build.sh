#!/usr/bin/env bash
# Configures and builds rocksph: scripts/build.sh [BUILD_DIR] [extra cmake arguments...]
# Release with -O2 -ffp-contract=off by default; the MPI ensemble driver when OpenMPI is installed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build}
shift || true
mpi=OFF
command -v mpicxx >/dev/null 2>&1 && mpi=ON
mkdir -p "$dir"
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DROCKSPH_MPI=$mpi "$@" >"$dir/configure.log" 2>&1 ||
  { cat "$dir/configure.log"; exit 1; }
cmake --build "$dir" -j"$(nproc)"
