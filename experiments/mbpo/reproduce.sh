#!/bin/bash
# Issue 17's head-to-head, regenerated: runs the MBPO sweep (a rerun skips finished cells and
# resumes the others from their checkpoints), merges its cells with issue 16's reduced cells (the
# SAC, SM, SAC + SIG and SM + SIG runs it is compared with: experiments/paper/reduced/reproduce.sh
# makes them), and writes the report's head-to-head section (HTML, its figures as SVG, its table as
# CSV). Prints the CPU time it took.
#
#   experiments/mbpo/reproduce.sh [--no-run] [WORK_DIR] [REDUCED_WORK_DIR]
#
# WORK_DIR (default h2h-work) holds the sweep's cells (MBPO, and SIG on Lift) and the merged h2h.db; REDUCED_WORK_DIR (default
# reduced-work) is issue 16's. Environment: SIGLAB (the executable; default build/bin/siglab),
# SIGLAB_RUN (the frozen build that runs the cells, default SIGLAB), SIGLAB_JOBS (default 2),
# SIGLAB_WRITEUP (default the repository: docs/h2h/, docs/images/h2h/).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$root/experiments/tools/cpu_time.sh"
run_sweep=1
if [[ "${1:-}" == "--no-run" ]]; then run_sweep=0; shift; fi
work=${1:-h2h-work}
reduced=${2:-reduced-work}
siglab=${SIGLAB:-$root/build/bin/siglab}
siglab_run=${SIGLAB_RUN:-$siglab}
jobs=${SIGLAB_JOBS:-2}
out=${SIGLAB_WRITEUP:-$root}
sweep="$root/experiments/mbpo/head-to-head.sweep.json"
for exe in "$siglab" "$siglab_run"; do
  [[ -x "$exe" ]] || { echo "reproduce.sh: $exe: not built (bash scripts/build.sh) or not executable" >&2; exit 2; }
done
mkdir -p "$work/cells"
if (( run_sweep )); then
  rc=0  # as in experiments/paper/reduced/reproduce.sh: failed cells are reported, not retried
  "$siglab_run" sweep run "$sweep" --jobs "$jobs" --db-dir "$work/cells" --skip-failed || rc=$?
  (( rc == 0 || rc == 1 )) || exit "$rc"
fi

# The comparison runs: issue 16's cells on Navigation with no generator or SIG's adaptive switch at
# its default reward model (levels) and with AVM (the full-SIG rows), and on Lift with no generator.
# Lift's SIG runs are the sweep's own: issue 16's ran before Lift bounded every observation entry.
db="$work/h2h.db"
rm -f "$db" "$db-wal" "$db-shm"
shopt -s nullglob
cells=("$work"/cells/cells/*.db)
(( ${#cells[@]} > 0 )) || { echo "reproduce.sh: no head-to-head cell files in $work/cells/cells yet" >&2; exit 1; }
"$siglab" merge "$db" "${cells[@]}"
baseline=()
for f in "$reduced"/cells/cells/*.db; do
  keep=$("$siglab" query --db "$f" --csv "SELECT count(*) FROM runs WHERE algorithm = 'sac'
    AND (env IN ('navigation', 'lift') AND generator = 'none' AND switch_mode = 'never'
         OR env = 'navigation' AND generator = 'sig' AND switch_mode = 'adaptive'
         AND COALESCE(json_extract(config_json, '$.generator.config.rim'), 'levels') = 'levels'
         AND COALESCE(json_extract(config_json, '$.generator.config.avm'), 1) = 1)" | tail -1)
  [[ "$keep" != "0" ]] && baseline+=("$f")
done
(( ${#baseline[@]} > 0 )) && "$siglab" merge "$db" "${baseline[@]}"

mkdir -p "$out/docs/h2h" "$out/docs/images/h2h"
rm -f "$out/docs/h2h/"* "$out/docs/images/h2h/"*.svg
budget=(--budget 30000)  # the MBPO runs' length (head-to-head.rules.json)
"$siglab" report --db "$db" "${budget[@]}" --out "$out/docs/h2h/report.html" --figures "$work/figures"
cp "$work"/figures/h2h-*.svg "$out/docs/images/h2h/" 2>/dev/null || true
"$siglab" report --db "$db" "${budget[@]}" --format csv --out "$work/csv" > /dev/null
cp "$work/csv/generators.csv" "$out/docs/h2h/generators.csv"
"$siglab" report --db "$db" "${budget[@]}" --format md --tables generators_summary generators cells --out "$out/docs/h2h/tables.md"
total=$("$siglab" sweep expand "$sweep" | wc -l)
finished=$("$siglab" query --db "$db" --csv \
  "SELECT count(*) FROM runs r JOIN experiments x USING (experiment_id) WHERE x.name = 'h2h' AND r.status = 'finished'" | tail -1)
echo "reproduce.sh: $finished of $total head-to-head cells finished, ${#baseline[@]} comparison runs -> $out/docs/h2h/"
print_cpu_time reproduce.sh "$work"
