-- The ten algorithms' learning curves on one task (experiment 'navigation-ten'): mean eval
-- success rate over the seeds, one row per 10,000 timesteps, one column per algorithm label.
--   sqlite3 -header -column curves.db < experiments/sql/ten_algorithms_curve.sql
WITH c AS (
  SELECT c.timestep, c.algorithm || c.mcac AS a, round(c.mean_success, 2) AS s
  FROM v_curve c JOIN experiments x ON x.experiment_id = c.experiment_id
  WHERE x.name = 'navigation-ten' AND c.generator = 'none' AND c.timestep % 10000 = 0)
SELECT timestep,
       MAX(CASE a WHEN 'sac0' THEN s END) AS SAC, MAX(CASE a WHEN 'td30' THEN s END) AS TD3,
       MAX(CASE a WHEN 'gqe0' THEN s END) AS GQE, MAX(CASE a WHEN 'oefd0' THEN s END) AS OEFD,
       MAX(CASE a WHEN 'cql0' THEN s END) AS CQL, MAX(CASE a WHEN 'sac1' THEN s END) AS SM,
       MAX(CASE a WHEN 'td31' THEN s END) AS TM, MAX(CASE a WHEN 'gqe1' THEN s END) AS GM,
       MAX(CASE a WHEN 'oefd1' THEN s END) AS OM, MAX(CASE a WHEN 'cql1' THEN s END) AS CM
FROM c GROUP BY timestep ORDER BY timestep;
