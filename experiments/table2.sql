-- Paper table 2: environment interaction steps kappa (mean over the seeds that reached the
-- success threshold, +- standard error) and the reduction ratio delta = (k0 - k1) / k0 against
-- the matching baseline (same experiment, algorithm, MCAC option and task; generator none,
-- switch never). delta is NULL (the paper's N/A) unless both sides have a run that succeeded.
--   siglab query --db sweep.db "$(cat experiments/table2.sql)"
SELECT algorithm || CASE mcac WHEN 1 THEN '+MCAC' ELSE '' END AS algorithm,
       env AS task, generator, switch_mode,
       round(k0) AS k0, round(k0_se) AS k0_se, round(k1) AS k1, round(k1_se) AS k1_se,
       CASE WHEN delta IS NULL THEN 'N/A' ELSE printf('%.2f%%', 100 * delta) END AS delta,
       n0_success || '/' || n0 AS baseline_ok, n1_success || '/' || n1 AS sig_ok
FROM v_reduction_ratio
WHERE experiment = 'table2'
ORDER BY mcac, algorithm, env, generator, switch_mode;
