-- The label of each run's variant, as the paper names them, for the other queries in this folder:
--   SAC | SAC + sig | SAC + sig (Fixed Switch) | SAC + sig (w/o AVM) | SAC (Less Interact)
-- plus its switch time T_sig (first 'switch' event; NULL = never switched) and success threshold.
-- A TEMP view: it lives in the connection only, so it works on a read-only database and never
-- changes the file. Reads tables only, not the schema's views (which are being reworked).
--
--   cat experiments/sql/variants.sql experiments/sql/table2.sql | sqlite3 -header -column runs.db
CREATE TEMP VIEW IF NOT EXISTS run_variant AS
SELECT r.run_id, x.name AS experiment, r.algorithm, r.env, r.generator, r.switch_mode, r.seed, r.status,
       CASE
         WHEN r.generator = 'none' AND r.switch_mode = 'never' THEN r.algorithm
         WHEN r.generator = 'none' THEN r.algorithm || ' (Less Interact)'
         WHEN json_extract(r.config_json, '$.generator.config.avm') = 0
           THEN r.algorithm || ' + ' || r.generator || ' (w/o AVM)'
         WHEN r.switch_mode = 'fixed' THEN r.algorithm || ' + ' || r.generator || ' (Fixed Switch)'
         ELSE r.algorithm || ' + ' || r.generator
       END AS variant,
       r.generator = 'none' AND r.switch_mode = 'never' AS is_baseline,
       r.total_timesteps AS t_task,
       json_extract(r.config_json, '$.trainer.schedule.f_less') AS f_less,
       sw.t_sig,
       r.env_steps,
       COALESCE(th.success_threshold, s.default_success_threshold) AS threshold
FROM runs r
JOIN experiments x ON x.experiment_id = r.experiment_id
CROSS JOIN settings s
LEFT JOIN task_thresholds th ON th.env = r.env
LEFT JOIN (SELECT run_id, MIN(timestep) AS t_sig FROM events WHERE kind = 'switch' GROUP BY run_id) sw
       ON sw.run_id = r.run_id;

-- One row per eval round of each run.
CREATE TEMP VIEW IF NOT EXISTS run_eval_round AS
SELECT run_id, timestep, MAX(env_steps) AS env_steps, AVG(success) AS success_rate
FROM episodes WHERE kind = 'eval' GROUP BY run_id, timestep;
