#!/usr/bin/env bash
# The learning curves of docs/results.md: the ten algorithms on Navigation, 3 seeds, 100k
# timesteps each, from the committed paper configs with smaller networks so that 30 runs fit a
# 2-core machine in about an hour: hidden 64/64 for all, and CQL/CM at their default 32/32 with
# batch 256 instead of 1024 (the 1024 x 10-sample term costs ~36 ms per update here).
#
#   experiments/paper/curves/navigation-ten.sh OUT_DIR [JOBS]    (JOBS parallel runs, default 2)
#
# Each run writes OUT_DIR/<label>-s<seed>.db; they are merged into OUT_DIR/curves.db, which
# experiments/sql/curves_by_algorithm.sql reads.
set -euo pipefail
out="${1:?usage: navigation-ten.sh OUT_DIR [JOBS]}"
jobs="${2:-2}"
siglab="${SIGLAB:-$(dirname "$0")/../../../build/bin/siglab}"
configs="$(cd "$(dirname "$0")/../algorithms" && pwd)"
mkdir -p "$out"
# Longest first, so the parallel runs finish together.
for label in gqe gm cql cm sac sm td3 tm oefd om; do
  for seed in 1 2 3; do echo "$label $seed"; done
done | xargs -P "$jobs" -L 1 bash -c '
  label=$0 seed=$1
  extra=(--set "algorithm.config.hidden=[64,64]")
  case $label in cql|cm) extra=(--set "algorithm.config.hidden=[32,32]" --set "algorithm.config.batch_size=256") ;; esac
  "'"$siglab"'" run "'"$configs"'/navigation-$label.json" --seed "$seed" --set experiment=navigation-ten \
    "${extra[@]}" --db "'"$out"'/$label-s$seed.db" --quiet
  echo "$label seed $seed done"'
rm -f "$out/curves.db"
"$siglab" merge --quiet "$out/curves.db" "$out"/*-s[0-9].db
