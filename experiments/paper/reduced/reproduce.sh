#!/bin/bash
# Issue 16's write-up, regenerated from nothing: runs the reduced sweeps (a rerun skips finished
# cells and resumes the others from their checkpoints), merges every cell into one database, and
# writes from it the report (HTML), its figures (SVG), the per-cell table (Markdown) and the
# per-run CSV. Prints the CPU time it took.
#
#   experiments/paper/reduced/reproduce.sh [--no-run] [WORK_DIR]
#
# WORK_DIR (default reduced-work) holds the per-cell files and the merged reduced.db. --no-run
# writes the write-up from the cells finished so far without running any (a partial table says how
# many cells it has). Environment: SIGLAB (the siglab executable; default build/bin/siglab),
# SIGLAB_RUN (the one that runs the cells, default SIGLAB: a sweep spread over sessions keeps one
# frozen build, so that a rebuild changes neither its numbers nor its checkpoints' validity),
# SIGLAB_JOBS (workers, default 2), SIGLAB_WRITEUP (where the write-up goes; default the
# repository: docs/reduced/, docs/images/reduced/, experiments/paper/reduced/runs.csv).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
source "$root/experiments/tools/cpu_time.sh"
run_sweeps=1
if [[ "${1:-}" == "--no-run" ]]; then run_sweeps=0; shift; fi
work=${1:-reduced-work}
siglab=${SIGLAB:-$root/build/bin/siglab}
siglab_run=${SIGLAB_RUN:-$siglab}
jobs=${SIGLAB_JOBS:-2}
out=${SIGLAB_WRITEUP:-$root}
# table2 and ablations are experiment `reduced`; avm-schedule is its own experiment (its runs would
# otherwise pool with table 2's SM + SIG in the views), with its own cell table.
sweeps=("$root/experiments/paper/reduced/table2.sweep.json" "$root/experiments/paper/reduced/ablations.sweep.json"
        "$root/experiments/paper/reduced/avm-schedule.sweep.json")
for exe in "$siglab" "$siglab_run"; do
  [[ -x "$exe" ]] || { echo "reproduce.sh: $exe: not built (bash scripts/build.sh) or not executable" >&2; exit 2; }
done
mkdir -p "$work/cells"
db="$work/reduced.db"

if (( run_sweeps )); then
  for sweep in "${sweeps[@]}"; do
    # --skip-failed: a cell that failed in its own run (a divergence) fails the same way again.
    # Exit 1 (some cell failed) still writes the write-up, which counts finished runs only.
    rc=0
    "$siglab_run" sweep run "$sweep" --jobs "$jobs" --db-dir "$work/cells" --skip-failed || rc=$?
    (( rc == 0 || rc == 1 )) || exit "$rc"
  done
fi
# One database from every cell file there is (finished or not: the report counts finished runs
# only, and says how many runs it holds). Rebuilt each time, so it is exactly the cells' sum.
rm -f "$db" "$db-wal" "$db-shm"
shopt -s nullglob
cells=("$work"/cells/cells/*.db)
(( ${#cells[@]} > 0 )) || { echo "reproduce.sh: no cell files in $work/cells/cells yet" >&2; exit 1; }
"$siglab" merge "$db" "${cells[@]}"

mkdir -p "$out/docs/reduced" "$out/docs/images/reduced" "$out/experiments/paper/reduced"
rm -f "$out/docs/reduced/report.html" "$out/docs/reduced/cells.md" "$out/docs/reduced/avm-schedule.md" \
  "$out/docs/images/reduced/"*.svg
paper=(--experiment reduced --paper "$root/experiments/paper/table2.paper.json")
"$siglab" report --db "$db" "${paper[@]}" --out "$out/docs/reduced/report.html" --figures "$out/docs/images/reduced"
"$siglab" report --db "$db" "${paper[@]}" --format md --tables cells --out "$out/docs/reduced/cells.md"
"$siglab" report --db "$db" "${paper[@]}" --format csv --out "$work/csv" > /dev/null
cp "$work/csv/run_results.csv" "$out/experiments/paper/reduced/runs.csv"
avm_runs=$("$siglab" query --db "$db" --csv \
  "SELECT count(*) FROM runs r JOIN experiments x USING (experiment_id) WHERE x.name = 'reduced-avm-schedule'" | tail -1)
if (( avm_runs > 0 )); then  # report refuses an experiment without runs (--no-run before its cells)
  avm=(--experiment reduced-avm-schedule --paper "$root/experiments/paper/table2.paper.json")
  "$siglab" report --db "$db" "${avm[@]}" --format md --tables cells --out "$out/docs/reduced/avm-schedule.md"
  "$siglab" report --db "$db" "${avm[@]}" --format csv --out "$work/csv-avm" > /dev/null
  tail -n +2 "$work/csv-avm/run_results.csv" >> "$out/experiments/paper/reduced/runs.csv"
fi
total=$(for s in "${sweeps[@]}"; do "$siglab" sweep expand "$s"; done | wc -l)
finished=$("$siglab" query --db "$db" --csv \
  "SELECT count(*) FROM runs r JOIN experiments x USING (experiment_id) WHERE x.name IN ('reduced', 'reduced-avm-schedule') AND r.status = 'finished'" | tail -1)
echo "reproduce.sh: $finished of $total cells finished -> $out/docs/reduced/, $out/experiments/paper/reduced/runs.csv"
# User and system CPU of every child process this script waited for (experiments/tools/cpu_time.sh).
print_cpu_time reproduce.sh "$work"
# The cells' own time, also from earlier invocations (each run is one thread: its wall time is its
# CPU time when the machine was not oversubscribed).
hours=$("$siglab" query --db "$db" --csv \
  "SELECT printf('%.2f', COALESCE(sum(seconds), 0) / 3600) FROM timings t JOIN runs r USING (run_id) WHERE r.status = 'finished'" | tail -1)
echo "reproduce.sh: the finished runs took $hours h in their timed phases (env, generator, update, eval), in this and earlier invocations"
