-- The paper's ablations (5.1-5.2) side by side per task: SAC, SAC + sig, SAC + sig (Fixed
-- Switch), SAC + sig (w/o AVM), SAC (Less Interact). Needs variants.sql first:
--
--   cat experiments/sql/variants.sql experiments/sql/ablation.sql | sqlite3 -header -column runs.db
--
-- Per variant over finished runs: seeds, mean switch time T_sig (no_switch: runs without one),
-- mean final env_steps (kappa), final / best / mean-over-rounds eval success rate (means over
-- seeds; the mean over rounds is the area under the success curve per round), and the env steps
-- at which the success threshold was first reached (mean over the runs that reached it).
WITH
curve AS (
  SELECT v.run_id, AVG(e.success_rate) AS mean_success, MAX(e.success_rate) AS best_success,
         MIN(CASE WHEN e.success_rate >= v.threshold THEN e.env_steps END) AS env_steps_to_threshold,
         MAX(e.timestep) AS last_timestep
  FROM run_variant v JOIN run_eval_round e ON e.run_id = v.run_id GROUP BY v.run_id),
final AS (
  SELECT c.run_id, e.success_rate AS final_success
  FROM curve c JOIN run_eval_round e ON e.run_id = c.run_id AND e.timestep = c.last_timestep)
SELECT v.experiment, v.env, v.variant, COUNT(*) AS seeds,
       round(AVG(v.t_sig)) AS t_sig, SUM(v.t_sig IS NULL) AS no_switch,
       round(AVG(v.env_steps)) AS env_steps,
       round(AVG(f.final_success), 3) AS final_success,
       round(AVG(c.best_success), 3) AS best_success,
       round(AVG(c.mean_success), 3) AS mean_success,
       round(AVG(c.env_steps_to_threshold)) AS env_steps_to_threshold,
       COUNT(c.env_steps_to_threshold) AS reached
FROM run_variant v LEFT JOIN curve c ON c.run_id = v.run_id LEFT JOIN final f ON f.run_id = v.run_id
WHERE v.status = 'finished'
GROUP BY v.experiment, v.env, v.variant
ORDER BY v.experiment, v.env, v.variant;
