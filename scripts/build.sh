#!/usr/bin/env bash
# Configures and builds rocksph: scripts/build.sh [BUILD_DIR] [extra cmake arguments...]
# Release with -O2 -ffp-contract=off by default; the MPI ensemble driver when OpenMPI is installed.
# ROCKSPH_TARGETS="t1 t2" builds only those targets (default: all); CXX picks the compiler as usual
# (a new build directory only), e.g. CXX=clang++-14 scripts/build.sh build-clang -DROCKSPH_MPI=OFF.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build}
shift || true
mpi=OFF
command -v mpicxx >/dev/null 2>&1 && mpi=ON
mkdir -p "$dir"
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DROCKSPH_MPI=$mpi "$@" >"$dir/configure.log" 2>&1 ||
  { cat "$dir/configure.log"; exit 1; }
targets=()
for t in ${ROCKSPH_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
