-- Per-run summaries of a reduced cell file (or a merged one), used by docs/results.md section 6:
--   sqlite3 -header -column CELL.db < experiments/paper/reduced/per_seed.sql

-- One line per run: what it was, final success, rounds at >= 0.8, first round at >= 0.8, the switch, env steps, critic range.
SELECT r.env, r.algorithm AS algo, json_extract(r.config_json, '$.algorithm.config.mcac') AS mcac, r.switch_mode AS sw, r.avm, json_extract(r.config_json, '$.generator.config.rim') AS rim,
  json_extract(r.config_json, '$.generator.config.schedule_loss') AS sched, r.seed, r.status,
  printf('%.2f', (SELECT success_rate FROM v_eval e WHERE e.run_id = r.run_id ORDER BY timestep DESC LIMIT 1)) AS final,
  printf('%.2f', (SELECT avg(success_rate) FROM (SELECT success_rate FROM v_eval e WHERE e.run_id = r.run_id ORDER BY timestep DESC LIMIT 5))) AS last5,
  (SELECT count(*) FROM v_eval e WHERE e.run_id = r.run_id AND success_rate >= 0.8) || '/' || (SELECT count(*) FROM v_eval e WHERE e.run_id = r.run_id) AS rounds08,
  (SELECT min(timestep) FROM v_eval e WHERE e.run_id = r.run_id AND success_rate >= 0.8) AS first08,
  (SELECT min(timestep) FROM events v WHERE v.run_id = r.run_id AND v.kind = 'switch') AS t_switch,
  r.env_steps,
  printf('%.1f', (SELECT min(value) FROM scalars s WHERE s.run_id = r.run_id AND s.key = 'q/mean')) AS qmin,
  printf('%.1f', (SELECT max(value) FROM scalars s WHERE s.run_id = r.run_id AND s.key = 'q/mean')) AS qmax,
  (SELECT count(*) FROM events v WHERE v.run_id = r.run_id AND v.kind = 'divergence') AS diverg
FROM runs r ORDER BY r.env, algo, mcac, sw, r.avm, rim, sched, r.seed;

-- Eval success over the first 100,000 timesteps (before the fixed switch): rounds at >= 0.8, and the mean over 50k-100k.
SELECT r.env, r.algorithm AS algo, json_extract(r.config_json, '$.algorithm.config.mcac') AS mcac, r.switch_mode AS sw, r.avm, json_extract(r.config_json, '$.generator.config.rim') AS rim,
  json_extract(r.config_json, '$.generator.config.schedule_loss') AS sched, r.seed,
  sum(e.success_rate >= 0.8) || '/' || count(*) AS rounds08_to100k,
  printf('%.2f', avg(CASE WHEN e.timestep > 50000 THEN e.success_rate END)) AS mean_50k_100k
FROM runs r JOIN v_eval e ON e.run_id = r.run_id AND e.timestep <= 100000
GROUP BY r.run_id ORDER BY r.env, algo, mcac, sw, r.avm, rim, sched, r.seed;

-- What SIG did per run, over timesteps 1k-100k (before any fixed switch): means of its schedules and losses, and totals.
SELECT r.env, r.algorithm AS algo, json_extract(r.config_json, '$.algorithm.config.mcac') AS mcac, r.switch_mode AS sw, r.avm, json_extract(r.config_json, '$.generator.config.rim') AS rim,
  json_extract(r.config_json, '$.generator.config.schedule_loss') AS sched, r.seed,
  printf('%.3f', avg(CASE WHEN s.key = 'batch/imagined_fraction' THEN s.value END)) AS imag_frac,
  printf('%.1f', avg(CASE WHEN s.key = 'sig/h_sig' THEN s.value END)) AS h_sig,
  printf('%.3f', avg(CASE WHEN s.key = 'sig/r_sig' THEN s.value END)) AS r_sig,
  printf('%.3f', avg(CASE WHEN s.key = 'sig/l_s' THEN s.value END)) AS l_s,
  printf('%.3f', avg(CASE WHEN s.key = 'sig/l_a' THEN s.value END)) AS l_a,
  printf('%.3f', avg(CASE WHEN s.key = 'sig/l_ssg' THEN s.value END)) AS l_ssg,
  printf('%.0f', max(CASE WHEN s.key = 'sig/imagined_transitions' THEN s.value END)) AS imagined,
  printf('%.0f', max(CASE WHEN s.key = 'sig/clipped_steps' THEN s.value END)) AS clipped
FROM runs r JOIN scalars s ON s.run_id = r.run_id AND s.timestep <= 100000
GROUP BY r.run_id ORDER BY r.env, algo, mcac, sw, r.avm, rim, sched, r.seed;
