#!/usr/bin/env bash
# The main job: installs the Debian packages if missing, builds, and runs the quickstart
# experiment into ./siglab.db, then shows where the results are and one query to look at them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bin="${SIGLAB_BUILD_DIR:-build}/bin/siglab"
"$bin" run experiments/quickstart.json --db siglab.db
echo
echo "Evaluation rounds of the newest run:"
"$bin" query --db siglab.db "SELECT run_id, env_steps, round(mean_return, 1) AS mean_return, success_rate, n_episodes FROM v_eval WHERE run_id = (SELECT max(run_id) FROM runs) ORDER BY env_steps"
