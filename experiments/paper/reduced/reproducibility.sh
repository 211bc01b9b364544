#!/bin/bash
# Does the same seed give the same numbers with another build, or on another CPU? Runs three short
# cells (SM + SIG on Navigation: SAC, MCAC, SIG's three models; SAC on Lift: the ODE arm; CQL on
# Navigation: batches of 1,024 and chunks of 992 columns, which Eigen blocks by L1d size) with each
# siglab executable given, plainly and with glibc told to hide AVX2/FMA/AVX-512 from its run-time
# dispatch (GLIBC_TUNABLES, standing in for an older CPU: libm picks its exp/log/tanh/pow variant by
# CPU feature), and compares every scalar and episode with the first executable's plain run.
#
#   experiments/paper/reduced/reproducibility.sh WORK_DIR SIGLAB [SIGLAB...]
#
# e.g. a native build (build/) against a SIGLAB_NATIVE=OFF build:
#   SIGLAB_NATIVE=OFF SIGLAB_BUILD_DIR=build-portable bash scripts/build.sh
#   experiments/paper/reduced/reproducibility.sh /tmp/repro build/bin/siglab build-portable/bin/siglab
# A build with -march=native run where the CPU lacks AVX-512 or FMA would not start at all; the
# masked run of such a build shows only what glibc's dispatch adds. Each plain run's rows get a
# fingerprint (sha256) to compare across machines: another CPU model with the same build and
# revision prints the same one exactly where it reproduces the rows bit for bit.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
(( $# >= 2 )) || { sed -n 2,17p "${BASH_SOURCE[0]}" >&2; exit 2; }
work=$1; shift
mkdir -p "$work"
masked="glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX512F,-AVX512DQ,-AVX512VL"
# name|config|settings (space-separated, each given to --set)
cells=("navigation-sm-sig|$root/experiments/quickstart-sig.json|trainer.total_timesteps=4000"
       "lift-sac|$root/experiments/paper/lift-sac.json|trainer.total_timesteps=2000"
       "navigation-cql|$root/experiments/paper/algorithms/navigation-cql.json|trainer.total_timesteps=1500 algorithm.config.pretrain_updates=200")

# Rows of a run that must match: every scalar point and episode (timings and events aside).
rows() {
  sqlite3 "$1" "SELECT m.name, p.timestep, p.env_steps, printf('%.17g', p.value) FROM scalar_points p
                JOIN metric_keys m USING (key_id) UNION ALL
                SELECT kind, timestep, env_steps, printf('%.17g %d %d', return, length, success) FROM episodes
                ORDER BY 1, 2"
}

# "identical", or how many of the second file's rows the first lacks.
compare() {
  local differ
  differ=$(diff "$1" "$2" | grep -c '^>' || true)
  [[ $differ == 0 ]] && echo "identical" || echo "DIFFERS in $differ of $(wc -l < "$2") rows"
}

for cell in "${cells[@]}"; do
  IFS='|' read -r name config settings <<< "$cell"
  sets=()
  for s in $settings; do sets+=(--set "$s"); done
  n=0
  for siglab in "$@"; do
    n=$((n + 1))
    for mode in plain masked; do
      db="$work/$name-$n-$mode.db"
      rm -f "$db" "$db-wal" "$db-shm"
      if [[ $mode == masked ]]; then env GLIBC_TUNABLES="$masked" "$siglab" run "$config" "${sets[@]}" --db "$db" --quiet
      else "$siglab" run "$config" "${sets[@]}" --db "$db" --quiet; fi
      rows "$db" > "$db.rows"
    done
    build=$(sqlite3 "$work/$name-$n-plain.db" "SELECT 'native ' || json_extract(payload, '$.native') || ', arch ' || json_extract(payload, '$.march_native') || ', revision ' || json_extract(payload, '$.git_revision') FROM events WHERE kind = 'platform'")
    echo "$name, executable $n ($siglab: $build), $(wc -l < "$work/$name-$n-plain.db.rows") rows:"
    # A fingerprint of the plain run's rows: the same cell, build and revision on another CPU model
    # reproduces it bit for bit only where this hash matches (docs/results.md records them).
    echo "  rows sha256 $(sha256sum < "$work/$name-$n-plain.db.rows" | cut -c1-16)"
    (( n > 1 )) && echo "  plain vs executable 1 plain: $(compare "$work/$name-1-plain.db.rows" "$work/$name-$n-plain.db.rows")"
    echo "  the same executable, glibc dispatch without AVX2/FMA/AVX-512 vs plain: $(compare "$work/$name-$n-plain.db.rows" "$work/$name-$n-masked.db.rows")"
  done
done
# libm alone: which functions' bits depend on the dispatch (compiled for the plain x86-64 target).
cc -O2 -o "$work/libm_dispatch" "$root/experiments/paper/reduced/libm_dispatch.c" -lm
"$work/libm_dispatch" > "$work/libm.plain"
GLIBC_TUNABLES="$masked" "$work/libm_dispatch" > "$work/libm.masked"
echo "libm, hash of 2M results per function, masked vs plain: $(join <(sort "$work/libm.plain") <(sort "$work/libm.masked") |
  awk '{ printf "%s %s; ", $1, ($2 == $3 ? "same" : "DIFFERS") }')"
# Eigen's blocking: the layer products with other CPU models' cache sizes, portable and native.
for flags in "" "-march=native"; do
  c++ -std=c++20 -O3 -DNDEBUG $flags -DEIGEN_STACK_ALLOCATION_LIMIT=2097152 -isystem /usr/include/eigen3 \
    -o "$work/eigen_blocking" "$root/experiments/paper/reduced/eigen_blocking.cpp"
  echo "Eigen's products with other CPUs' cache sizes (compiled ${flags:-for plain x86-64, as SIGLAB_NATIVE=OFF}):"
  "$work/eigen_blocking" | sed 's/^/  /'
done
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-) (family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | tr -d ' '), model $(grep -m1 '^model' /proc/cpuinfo | cut -d: -f2 | tr -d ' '))"
