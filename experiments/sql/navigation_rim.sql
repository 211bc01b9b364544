-- SM vs SM + SIG with RIM l1 and levels (experiments/paper/reduced/navigation-rim.sweep.json), on
-- the merged database: per run, then per variant, then the imagined data by reward level.
.print 'Per run: first eval round with success >= 0.8, mean success of the last 10 rounds, T_sig, kappa'
SELECT r.run_id,
       CASE WHEN r.generator = 'none' THEN 'SM' ELSE 'SM + SIG ' || json_extract(r.config_json, '$.generator.config.rim') END AS variant,
       r.seed, st.timestep AS first_t_0_8,
       (SELECT round(AVG(success_rate), 2) FROM (SELECT success_rate FROM v_eval e WHERE e.run_id = r.run_id
                                                 ORDER BY timestep DESC LIMIT 10)) AS last10_success,
       COALESCE(CAST(es.switch_timestep AS TEXT), '-') AS t_sig, r.env_steps AS kappa
FROM runs r JOIN v_steps_to_threshold st ON st.run_id = r.run_id JOIN v_env_steps es ON es.run_id = r.run_id
WHERE r.status = 'finished' ORDER BY variant, r.seed;

.print ''
.print 'Per variant, by the rules of v_reduction_ratio (which does not split by RIM): kappa over the runs'
.print 'that reached 0.8, delta N/A unless both sides have such a run'
WITH v AS (
  SELECT CASE WHEN r.generator = 'none' THEN 'SM' ELSE 'SM + SIG ' || json_extract(r.config_json, '$.generator.config.rim') END AS variant,
         COUNT(*) AS n, SUM(st.reached) AS n_success, AVG(CASE WHEN st.reached THEN r.env_steps END) AS kappa
  FROM runs r JOIN v_steps_to_threshold st ON st.run_id = r.run_id
  WHERE r.status = 'finished' GROUP BY variant)
SELECT t.variant, b.kappa AS k0, t.kappa AS k1,
       CASE WHEN b.n_success > 0 AND t.n_success > 0 THEN printf('%.3f', (b.kappa - t.kappa) / b.kappa) ELSE 'N/A' END AS delta,
       b.n_success || '/' || b.n AS sm_reached, t.n_success || '/' || t.n AS sig_reached
FROM v t JOIN v b ON b.variant = 'SM' WHERE t.variant <> 'SM';

.print ''
.print 'Imagined steps by reward level and RIM recall / precision on held-out real transitions (mean over seeds)'
SELECT json_extract(r.config_json, '$.generator.config.rim') AS rim, l.timestep, l.reward,
       round(AVG(l.imagined_share), 4) AS imagined_share, round(AVG(l.recall), 3) AS recall,
       round(AVG(l.precision), 3) AS precision
FROM v_sig_levels l JOIN runs r ON r.run_id = l.run_id
WHERE l.timestep IN (5000, 10000, 25000, 50000, 75000, 100000)
GROUP BY rim, l.timestep, l.level ORDER BY rim, l.timestep, l.level;

.print ''
.print 'Share of imagined trajectories that ended at a terminal level (mean over seeds)'
SELECT json_extract(r.config_json, '$.generator.config.rim') AS rim, i.timestep,
       round(AVG(i.terminal_share), 4) AS terminal_share, round(AVG(i.rejected_share), 3) AS rejected_share
FROM v_sig_imagination i JOIN runs r ON r.run_id = i.run_id
WHERE i.timestep IN (5000, 10000, 25000, 50000, 75000, 100000)
GROUP BY rim, i.timestep ORDER BY rim, i.timestep;
