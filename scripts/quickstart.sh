#!/usr/bin/env bash
# The main job: installs the Debian packages if missing, builds, and runs SM (SAC + MCAC) on
# Navigation twice with the same seed, side by side on two cores: alone, and with SIG deciding when
# to cut interaction. Both go into ./siglab.db (experiment quickstart-main). It ends by printing, for
# both, the eval success, where SIG switched (T_sig), the env steps used, and the reduction ratio
# delta, which the database gives only where both runs reached the success threshold (eq. 17).
# A few minutes on 2 cores once built; the settings that differ from the paper are in README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bin="${SIGLAB_BUILD_DIR:-build}/bin/siglab"
db="${SIGLAB_QUICKSTART_DB:-siglab.db}"
seed="${SIGLAB_QUICKSTART_SEED:-1}"

# Two processes, one database: each run has its own connection and SQLite serialises the writes.
"$bin" run experiments/quickstart-sm.json --db "$db" --seed "$seed" --quiet &
alone=$!
"$bin" run experiments/quickstart-sig.json --db "$db" --seed "$seed" --quiet &
with_sig=$!
status=0
wait "$alone" || status=$?
wait "$with_sig" || status=$?
[ "$status" -eq 0 ] || { echo "quickstart: a run failed (exit $status); see: $bin query --db $db \"SELECT run_id, status, failure_reason FROM runs\"" >&2; exit "$status"; }

runs="(SELECT MAX(run_id) FROM runs r2 JOIN experiments x2 ON x2.experiment_id = r2.experiment_id
        WHERE x2.name = 'quickstart-main' AND r2.generator = r.generator)"
per_run="SELECT r.run_id, CASE r.generator WHEN 'none' THEN 'SM' ELSE 'SM + SIG' END AS run, r.seed,
       (SELECT success_rate FROM v_eval e WHERE e.run_id = r.run_id ORDER BY timestep DESC LIMIT 1) AS final_success,
       COALESCE((SELECT CAST(MIN(timestep) AS TEXT) FROM v_eval e WHERE e.run_id = r.run_id AND success_rate >= 0.8),
                'never') AS first_t_success_0_8,
       COALESCE(CAST(es.switch_timestep AS TEXT), 'no switch') AS t_sig,
       r.env_steps, r.total_timesteps AS t_task
FROM runs r JOIN v_env_steps es ON es.run_id = r.run_id
WHERE r.run_id = $runs ORDER BY r.run_id"
delta="SELECT k0, k1, CASE WHEN delta IS NULL THEN 'N/A (a side never reached the threshold)' ELSE printf('%.3f', delta) END AS delta,
       n0_success || '/' || n0 AS sm_reached, n1_success || '/' || n1 AS sig_reached
FROM v_reduction_ratio WHERE experiment = 'quickstart-main' AND algorithm = 'sac' AND generator = 'sig'"

echo
echo "SM alone and SM + SIG, seed $seed (final_success: the last eval round's success rate):"
"$bin" query --db "$db" "$per_run"
echo
echo "Env steps with and without SIG over the runs that reached eval success >= 0.8, and delta = (k0 - k1) / k0:"
"$bin" query --db "$db" "$delta"
echo
echo "Curves:  $bin query --db $db \"SELECT run_id, timestep, env_steps, success_rate FROM v_eval ORDER BY run_id, timestep\""
echo "Imagined data by reward level:  $bin query --db $db \"SELECT * FROM v_sig_levels ORDER BY run_id, timestep, level\""
