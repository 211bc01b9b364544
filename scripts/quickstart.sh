#!/usr/bin/env bash
# The main job: installs the Debian packages if missing, builds, and runs a short SAC + SIG
# experiment on Navigation into ./siglab.db (a few minutes at most here). It ends by printing
# where SIG switched to reduced interaction, how many env steps that saved, and the SQL to see it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bin="${SIGLAB_BUILD_DIR:-build}/bin/siglab"
"$bin" run experiments/quickstart-sig.json --db siglab.db
sql="SELECT r.run_id, r.total_timesteps AS T, s.timestep AS switch_t, s.env_steps AS env_steps_at_switch,
       r.env_steps AS env_steps, r.total_timesteps - r.env_steps AS env_steps_saved,
       round(1.0 - 1.0 * r.env_steps / r.total_timesteps, 3) AS reduction
FROM runs r LEFT JOIN events s ON s.run_id = r.run_id AND s.kind = 'switch'
WHERE r.run_id = (SELECT max(run_id) FROM runs)"
echo
echo "Where SIG switched and the env steps it saved (against interacting every timestep):"
"$bin" query --db siglab.db "$sql"
echo
echo "The same, yourself:  $bin query --db siglab.db \"$(echo "$sql" | tr '\n' ' ' | tr -s ' ')\""
echo "Evaluation rounds:   $bin query --db siglab.db \"SELECT * FROM v_eval WHERE run_id = (SELECT max(run_id) FROM runs)\""
