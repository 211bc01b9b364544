-- The paper's table 2: real-environment interaction steps of each algorithm with and without SIG,
-- and the reduction ratio delta (eqs. 15-17). Needs variants.sql first:
--
--   cat experiments/sql/variants.sql experiments/sql/table2.sql | sqlite3 -header -column runs.db
--
-- Per run: kappa_1 = T_sig * f_env + (T_task - T_sig) * f_less with f_env = 1 (T_task when it
-- never switched), next to the measured env_steps (equal up to the floor of the step credit).
-- A run succeeds when one of its eval rounds reaches the task's success threshold. Per cell
-- (experiment, env, variant) over finished runs: kappa = mean measured env_steps of the runs that
-- succeeded; delta = (kappa_0 - kappa_1) / kappa_0 against the plain algorithm of the same
-- experiment and env, 'N/A' unless both sides have a successful run (the paper's rule).
WITH
per_run AS (
  SELECT v.*,
         CASE WHEN v.t_sig IS NULL THEN 1.0 * v.t_task ELSE v.t_sig + (v.t_task - v.t_sig) * v.f_less END
           AS kappa1_formula,
         COALESCE(MAX(e.success_rate >= v.threshold), 0) AS succeeded
  FROM run_variant v LEFT JOIN run_eval_round e ON e.run_id = v.run_id
  WHERE v.status = 'finished'
  GROUP BY v.run_id),
cells AS (
  SELECT experiment, algorithm, env, variant, MAX(is_baseline) AS is_baseline,
         COUNT(*) AS n, SUM(succeeded) AS n_ok, AVG(t_task) AS t_task,
         AVG(t_sig) AS t_sig, SUM(t_sig IS NULL) AS no_switch,
         AVG(kappa1_formula) AS kappa_formula, AVG(env_steps) AS env_steps,
         AVG(CASE WHEN succeeded THEN env_steps END) AS kappa
  FROM per_run GROUP BY experiment, algorithm, env, variant)
SELECT c.experiment, c.env, c.variant, c.n_ok || '/' || c.n AS succeeded, CAST(c.t_task AS INTEGER) AS t_task,
       CAST(round(c.t_sig) AS INTEGER) AS t_sig, c.no_switch,
       CAST(round(c.kappa_formula) AS INTEGER) AS kappa_formula,
       CAST(round(c.env_steps) AS INTEGER) AS env_steps, CAST(round(c.kappa) AS INTEGER) AS kappa,
       CASE WHEN c.is_baseline THEN ''
            WHEN b.n_ok > 0 AND c.n_ok > 0 THEN printf('%.2f%%', 100.0 * (b.kappa - c.kappa) / b.kappa)
            ELSE 'N/A' END AS delta
FROM cells c
LEFT JOIN cells b ON b.experiment = c.experiment AND b.algorithm = c.algorithm AND b.env = c.env
                 AND b.is_baseline
ORDER BY c.experiment, c.env, c.algorithm, NOT c.is_baseline, c.variant;
