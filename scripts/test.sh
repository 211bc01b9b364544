#!/usr/bin/env bash
# The test command: installs the Debian packages if missing, builds, runs every test (unit,
# plugin, e2e and the slow learning checks) through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir "${SIGLAB_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" "$@"
