#!/usr/bin/env bash
# Configures and builds siglab into ${SIGLAB_BUILD_DIR:-build} (Release, -march=native unless
# SIGLAB_NATIVE=OFF). Extra arguments go to CMake, e.g. -DSIGLAB_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${SIGLAB_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSIGLAB_NATIVE="${SIGLAB_NATIVE:-ON}" "$@"
cmake --build "$build_dir" --parallel "$(nproc)"
