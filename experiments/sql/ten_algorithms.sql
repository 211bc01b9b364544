-- The ten algorithms on one task (experiment 'navigation-ten', experiments/paper/curves/): per
-- algorithm label, how many seeds ever reached an eval success rate >= 0.8 and when, the mean
-- success over seeds at four points of the budget, and over the last 10 eval rounds.
--   sqlite3 -header -column curves.db < experiments/sql/ten_algorithms.sql
WITH labelled AS (
  SELECT r.run_id, r.seed,
         CASE r.algorithm || r.mcac WHEN 'sac0' THEN 'SAC' WHEN 'td30' THEN 'TD3' WHEN 'gqe0' THEN 'GQE'
           WHEN 'oefd0' THEN 'OEFD' WHEN 'cql0' THEN 'CQL' WHEN 'sac1' THEN 'SM' WHEN 'td31' THEN 'TM'
           WHEN 'gqe1' THEN 'GM' WHEN 'oefd1' THEN 'OM' WHEN 'cql1' THEN 'CM' END AS label
  FROM runs r JOIN experiments x ON x.experiment_id = r.experiment_id
  WHERE x.name = 'navigation-ten' AND r.status = 'finished'),
first_reach AS (
  SELECT l.label, l.run_id, MIN(e.timestep) AS t
  FROM labelled l JOIN v_eval e ON e.run_id = l.run_id AND e.success_rate >= 0.8
  GROUP BY l.run_id),
last_rounds AS (
  SELECT l.label, e.success_rate
  FROM labelled l JOIN v_eval e ON e.run_id = l.run_id
  WHERE e.eval_round > (SELECT MAX(eval_round) FROM v_eval v WHERE v.run_id = l.run_id) - 10)
SELECT l.label, COUNT(DISTINCT l.run_id) AS seeds,
       (SELECT COUNT(*) FROM first_reach f WHERE f.label = l.label) AS reached_08,
       (SELECT group_concat(f.t, ' ') FROM first_reach f WHERE f.label = l.label) AS first_t_08,
       round(AVG(CASE WHEN e.timestep = 25000 THEN e.success_rate END), 2) AS s_25k,
       round(AVG(CASE WHEN e.timestep = 50000 THEN e.success_rate END), 2) AS s_50k,
       round(AVG(CASE WHEN e.timestep = 75000 THEN e.success_rate END), 2) AS s_75k,
       round(AVG(CASE WHEN e.timestep = 100000 THEN e.success_rate END), 2) AS s_100k,
       (SELECT round(AVG(success_rate), 2) FROM last_rounds lr WHERE lr.label = l.label) AS last10
FROM labelled l JOIN v_eval e ON e.run_id = l.run_id
GROUP BY l.label
ORDER BY CASE l.label WHEN 'SAC' THEN 1 WHEN 'TD3' THEN 2 WHEN 'GQE' THEN 3 WHEN 'OEFD' THEN 4 WHEN 'CQL' THEN 5
  WHEN 'SM' THEN 6 WHEN 'TM' THEN 7 WHEN 'GM' THEN 8 WHEN 'OM' THEN 9 ELSE 10 END;
