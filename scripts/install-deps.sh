#!/usr/bin/env bash
# Installs siglab's build and test dependencies from Debian bookworm packages, only when missing.
# Run as root (or with sudo available). Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libboost-dev libboost-filesystem-dev   # Boost.DLL (header-only) + the filesystem it needs
  libeigen3-dev                          # networks
  libode-dev                             # physics of the tasks
  libsqlite3-dev sqlite3                 # experiment database (+ the CLI, handy for users)
  libcli11-dev                           # the siglab command line
  catch2                                 # tests (v2)
  nlohmann-json3-dev                     # configs
  munge slurmctld slurmd slurm-client    # the Slurm job-array test (a one-node cluster on localhost)
  chromium                               # renders siglab report's HTML in the e2e test (headless)
  clang libclang-rt-14-dev               # the config fuzzer (libFuzzer with ASan/UBSan), tests/fuzz
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
