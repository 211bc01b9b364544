-- Eval success rate by timestep per variant (mean, min and max over seeds) with the mean env
-- steps at that timestep: the learning curves of docs/results.md. Needs variants.sql first:
--
--   cat experiments/sql/variants.sql experiments/sql/success_curve.sql | sqlite3 -header -column runs.db
SELECT v.experiment, v.env, v.variant, e.timestep, COUNT(*) AS seeds, round(AVG(e.env_steps)) AS env_steps,
       round(AVG(e.success_rate), 3) AS success, round(MIN(e.success_rate), 2) AS min_success,
       round(MAX(e.success_rate), 2) AS max_success
FROM run_eval_round e JOIN run_variant v ON v.run_id = e.run_id
WHERE v.status = 'finished'
GROUP BY v.experiment, v.env, v.variant, e.timestep
ORDER BY v.experiment, v.env, v.variant, e.timestep;
