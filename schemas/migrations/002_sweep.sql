-- siglab experiment database, migration 1 -> 2: sweeps.
--
-- Embedded at build time and run in the same transaction as every pending step (see
-- core/db/migrations.cpp); never edit it once released, append 003_*.sql instead.
--
-- What it adds:
--   * runs.run_key: the stable key of the sweep cell the run came from (hash of its resolved
--     config, seed included). A sweep skips a key that has a finished run and retries the others;
--     retries of one cell share the key, so several runs may carry it. NULL for a run started from
--     a config file.
--   * runs.mcac and runs.avm: the two on/off options the paper's grid groups by, read from the
--     stored config (algorithm.config.mcac, generator.config.avm) rather than written by the host,
--     so they can never disagree with config_json. NULL where the plugin has no such option.
--   * the paper views, now grouped by mcac and avm too: SAC and SAC+MCAC ("SM"), SIG with and
--     without AVM, are different rows, not one average; a new view v_avm_ablation; standard errors
--     over seeds next to every mean of kappa.
-- Existing view columns keep their names and order; new columns come last.

ALTER TABLE runs ADD COLUMN run_key TEXT;
-- "Is this cell done?" is asked once per cell by every sweep (re)run.
CREATE INDEX runs_by_key ON runs(run_key, status);

-- CASE, not a bare json_extract: a plugin that spells the option as a string must not make a
-- STRICT read fail; anything but true/false/0/1 reads as NULL.
ALTER TABLE runs ADD COLUMN mcac INTEGER GENERATED ALWAYS AS (
  CASE json_extract(config_json, '$.algorithm.config.mcac') WHEN 1 THEN 1 WHEN 0 THEN 0 END) VIRTUAL;
-- AVM belongs to a generator: a run without one has no AVM to switch on or off.
ALTER TABLE runs ADD COLUMN avm INTEGER GENERATED ALWAYS AS (
  CASE WHEN generator <> 'none' THEN
    CASE json_extract(config_json, '$.generator.config.avm') WHEN 1 THEN 1 WHEN 0 THEN 0 END END) VIRTUAL;

DROP VIEW run_status;
DROP VIEW v_env_steps;
DROP VIEW v_steps_to_threshold;
DROP VIEW v_reduction_ratio;
DROP VIEW v_switch_ablation;
DROP VIEW v_curve;

CREATE VIEW run_status AS
SELECT r.run_id, r.run_uuid, r.experiment_id, x.name AS experiment, r.algorithm, r.env, r.generator,
       r.switch_mode, r.seed,
       CASE WHEN r.status = 'running'
                 AND (julianday('now') - 2440587.5) * 86400.0 - r.heartbeat_at > s.stale_after_s
            THEN 'stale' ELSE r.status END AS status,
       r.status AS stored_status,
       (julianday('now') - 2440587.5) * 86400.0 - r.heartbeat_at AS heartbeat_age_s,
       r.failure_reason, r.started_at, r.finished_at, r.heartbeat_at, r.env_steps, r.total_timesteps,
       r.run_key, r.mcac, r.avm
FROM runs r JOIN experiments x ON x.experiment_id = r.experiment_id CROSS JOIN settings s;

CREATE VIEW v_env_steps AS
SELECT r.run_id, r.experiment_id, r.algorithm, r.env, r.generator, r.switch_mode, r.seed, r.status,
       r.env_steps, r.total_timesteps,
       sw.switch_timestep, sw.switch_env_steps,
       r.mcac, r.avm
FROM runs r
LEFT JOIN (SELECT run_id, MIN(timestep) AS switch_timestep, MIN(env_steps) AS switch_env_steps
           FROM events WHERE kind = 'switch' GROUP BY run_id) sw ON sw.run_id = r.run_id;

CREATE VIEW v_steps_to_threshold AS
SELECT r.run_id, r.experiment_id, r.algorithm, r.env, r.generator, r.switch_mode, r.seed, r.status,
       COALESCE(t.success_threshold, s.default_success_threshold) AS threshold,
       MIN(CASE WHEN e.success_rate >= COALESCE(t.success_threshold, s.default_success_threshold)
                THEN e.timestep END) AS timestep,
       MIN(CASE WHEN e.success_rate >= COALESCE(t.success_threshold, s.default_success_threshold)
                THEN e.env_steps END) AS env_steps,
       COALESCE(MAX(e.success_rate >= COALESCE(t.success_threshold, s.default_success_threshold)), 0)
         AS reached,
       COUNT(e.run_id) AS n_eval_rounds,
       r.mcac, r.avm
FROM runs r CROSS JOIN settings s
LEFT JOIN task_thresholds t ON t.env = r.env
LEFT JOIN v_eval e ON e.run_id = r.run_id
GROUP BY r.run_id;

-- Per finished run: kappa (final env_steps) and whether it reached the threshold. The grid
-- views below aggregate this; kappa counts only for runs that reached it (paper, appendix C).
-- Standard errors are sqrt(sample variance / n), NULL for fewer than two runs.
CREATE VIEW v_reduction_ratio AS
WITH g AS (
  SELECT st.experiment_id, st.algorithm, st.mcac, st.env, st.generator, st.avm, st.switch_mode,
         COUNT(*) AS n, SUM(st.reached) AS n_success,
         AVG(CASE WHEN st.reached THEN r.env_steps END) AS kappa,
         CASE WHEN SUM(st.reached) > 1 THEN sqrt(MAX(0.0,
              (SUM(CASE WHEN st.reached THEN r.env_steps * r.env_steps END)
               - SUM(st.reached) * AVG(CASE WHEN st.reached THEN r.env_steps END)
                                 * AVG(CASE WHEN st.reached THEN r.env_steps END))
              / (SUM(st.reached) - 1)) / SUM(st.reached)) END AS kappa_se,
         AVG(st.env_steps) AS mean_env_steps_to_threshold
  FROM v_steps_to_threshold st JOIN runs r ON r.run_id = st.run_id
  WHERE st.status = 'finished'
  GROUP BY st.experiment_id, st.algorithm, st.mcac, st.env, st.generator, st.avm, st.switch_mode)
SELECT s.experiment_id, x.name AS experiment, s.algorithm, s.env, s.generator, s.switch_mode,
       b.kappa AS k0, s.kappa AS k1,
       CASE WHEN b.n_success > 0 AND s.n_success > 0 AND b.kappa > 0
            THEN (b.kappa - s.kappa) / b.kappa END AS delta,
       b.n AS n0, b.n_success AS n0_success, s.n AS n1, s.n_success AS n1_success,
       b.mean_env_steps_to_threshold AS env_steps_to_threshold0,
       s.mean_env_steps_to_threshold AS env_steps_to_threshold1,
       s.mcac, s.avm, b.kappa_se AS k0_se, s.kappa_se AS k1_se
FROM g s
-- LEFT: a treatment whose experiment has no baseline runs is still listed, with k0 and delta NULL.
LEFT JOIN g b ON b.experiment_id = s.experiment_id AND b.algorithm = s.algorithm
             AND b.mcac IS s.mcac AND b.env = s.env
             AND b.generator = 'none' AND b.switch_mode = 'never'
JOIN experiments x ON x.experiment_id = s.experiment_id
WHERE NOT (s.generator = 'none' AND s.switch_mode = 'never');

CREATE VIEW v_switch_ablation AS
SELECT st.experiment_id, x.name AS experiment, st.algorithm, st.env, st.generator,
       SUM(st.switch_mode = 'fixed') AS fixed_n,
       AVG(CASE WHEN st.switch_mode = 'fixed' THEN es.switch_timestep END) AS fixed_switch_timestep,
       AVG(CASE WHEN st.switch_mode = 'fixed' THEN es.env_steps END) AS fixed_env_steps,
       AVG(CASE WHEN st.switch_mode = 'fixed' THEN st.reached END) AS fixed_success_rate,
       AVG(CASE WHEN st.switch_mode = 'fixed' THEN st.env_steps END) AS fixed_env_steps_to_threshold,
       SUM(st.switch_mode = 'fixed' AND es.switch_timestep IS NULL) AS fixed_no_switch,
       SUM(st.switch_mode = 'adaptive') AS adaptive_n,
       AVG(CASE WHEN st.switch_mode = 'adaptive' THEN es.switch_timestep END) AS adaptive_switch_timestep,
       AVG(CASE WHEN st.switch_mode = 'adaptive' THEN es.env_steps END) AS adaptive_env_steps,
       AVG(CASE WHEN st.switch_mode = 'adaptive' THEN st.reached END) AS adaptive_success_rate,
       AVG(CASE WHEN st.switch_mode = 'adaptive' THEN st.env_steps END) AS adaptive_env_steps_to_threshold,
       SUM(st.switch_mode = 'adaptive' AND es.switch_timestep IS NULL) AS adaptive_no_switch,
       st.mcac, st.avm
FROM v_steps_to_threshold st
JOIN v_env_steps es ON es.run_id = st.run_id
JOIN experiments x ON x.experiment_id = st.experiment_id
WHERE st.status = 'finished' AND st.switch_mode IN ('fixed', 'adaptive')
GROUP BY st.experiment_id, st.algorithm, st.mcac, st.env, st.generator, st.avm;

-- With vs without AVM, per experiment x algorithm x env x generator x switch mode, over finished
-- runs whose generator has the option. kappa and steps-to-threshold as in v_reduction_ratio.
CREATE VIEW v_avm_ablation AS
WITH g AS (
  SELECT st.experiment_id, st.algorithm, st.mcac, st.env, st.generator, st.switch_mode, st.avm,
         COUNT(*) AS n, SUM(st.reached) AS n_success,
         AVG(CASE WHEN st.reached THEN r.env_steps END) AS kappa,
         AVG(st.env_steps) AS env_steps_to_threshold,
         CASE WHEN COUNT(st.env_steps) > 1 THEN sqrt(MAX(0.0,
              (SUM(st.env_steps * st.env_steps) - COUNT(st.env_steps) * AVG(st.env_steps) * AVG(st.env_steps))
              / (COUNT(st.env_steps) - 1)) / COUNT(st.env_steps)) END AS env_steps_to_threshold_se
  FROM v_steps_to_threshold st JOIN runs r ON r.run_id = st.run_id
  WHERE st.status = 'finished' AND st.avm IS NOT NULL
  GROUP BY st.experiment_id, st.algorithm, st.mcac, st.env, st.generator, st.switch_mode, st.avm)
SELECT g.experiment_id, x.name AS experiment, g.algorithm, g.mcac, g.env, g.generator, g.switch_mode,
       SUM(g.n * g.avm) AS with_n, SUM(g.n_success * g.avm) AS with_success,
       MAX(CASE WHEN g.avm = 1 THEN g.kappa END) AS with_kappa,
       MAX(CASE WHEN g.avm = 1 THEN g.env_steps_to_threshold END) AS with_env_steps_to_threshold,
       MAX(CASE WHEN g.avm = 1 THEN g.env_steps_to_threshold_se END) AS with_env_steps_to_threshold_se,
       SUM(g.n * (1 - g.avm)) AS without_n, SUM(g.n_success * (1 - g.avm)) AS without_success,
       MAX(CASE WHEN g.avm = 0 THEN g.kappa END) AS without_kappa,
       MAX(CASE WHEN g.avm = 0 THEN g.env_steps_to_threshold END) AS without_env_steps_to_threshold,
       MAX(CASE WHEN g.avm = 0 THEN g.env_steps_to_threshold_se END) AS without_env_steps_to_threshold_se
FROM g JOIN experiments x ON x.experiment_id = g.experiment_id
GROUP BY g.experiment_id, g.algorithm, g.mcac, g.env, g.generator, g.switch_mode;

CREATE VIEW v_curve AS
SELECT r.experiment_id, r.algorithm, r.env, r.generator, r.switch_mode, e.timestep,
       AVG(e.env_steps) AS env_steps, COUNT(*) AS n_seeds,
       AVG(e.success_rate) AS mean_success,
       CASE WHEN COUNT(*) > 1 THEN sqrt(MAX(0.0, (SUM(e.success_rate * e.success_rate)
            - COUNT(*) * AVG(e.success_rate) * AVG(e.success_rate)) / (COUNT(*) - 1)) / COUNT(*)) END
         AS stderr_success,
       AVG(e.mean_return) AS mean_return,
       CASE WHEN COUNT(*) > 1 THEN sqrt(MAX(0.0, (SUM(e.mean_return * e.mean_return)
            - COUNT(*) * AVG(e.mean_return) * AVG(e.mean_return)) / (COUNT(*) - 1)) / COUNT(*)) END
         AS stderr_return,
       r.mcac, r.avm
FROM v_eval e JOIN runs r ON r.run_id = e.run_id
WHERE r.status = 'finished'
GROUP BY r.experiment_id, r.algorithm, r.mcac, r.env, r.generator, r.avm, r.switch_mode, e.timestep;
