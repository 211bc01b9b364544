-- siglab experiment database, schema version 1.
--
-- This file is migration 0 -> 1: siglab embeds it at build time and runs it, in one transaction,
-- on a file whose PRAGMA user_version is 0. Later versions append migrations (core/db/migrations.cpp);
-- never edit this file in a way that changes what version 1 means.
--
-- Public contract (users script against these names): experiments, runs, scalars, events,
-- episodes, timings, run_status, v_eval, v_env_steps, v_steps_to_threshold, v_reduction_ratio,
-- v_switch_ablation, v_curve, task_thresholds, settings. The table scalar_points and metric_keys
-- are storage; read points through the view scalars.
--
-- Conventions:
--   * times (created_at, started_at, ...) are REAL Unix seconds, UTC; datetime(x, 'unixepoch') shows them;
--   * timestep is the trainer's t (1..T_task); env_steps is real-environment interaction so far (kappa);
--   * a NaN value is stored as NULL (SQLite turns a bound NaN into NULL);
--   * no wall-clock column in scalars, events or episodes, so the same seed gives identical rows;
--     wall-clock figures go to timings and the runs row.

PRAGMA foreign_keys = ON;

-- One-row knobs the views read. UPDATE settings SET stale_after_s = 300; changes the dead-run rule.
CREATE TABLE settings(
  id INTEGER PRIMARY KEY CHECK (id = 1),
  stale_after_s REAL NOT NULL DEFAULT 60.0 CHECK (stale_after_s >= 0),  -- heartbeat older => 'stale'
  default_success_threshold REAL NOT NULL DEFAULT 0.8                   -- when task_thresholds has no row
    CHECK (default_success_threshold BETWEEN 0 AND 1)
) STRICT;
INSERT INTO settings(id) VALUES (1);

CREATE TABLE experiments(
  experiment_id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  description TEXT,
  created_at REAL NOT NULL DEFAULT ((julianday('now') - 2440587.5) * 86400.0)
) STRICT;

CREATE TABLE runs(
  run_id INTEGER PRIMARY KEY,
  run_uuid TEXT NOT NULL UNIQUE,                -- random; the merge key across database files
  experiment_id INTEGER NOT NULL REFERENCES experiments(experiment_id),
  algorithm TEXT NOT NULL,
  env TEXT NOT NULL,
  generator TEXT NOT NULL DEFAULT 'none',       -- 'none' or a generator component name
  seed INTEGER NOT NULL,
  config_json TEXT NOT NULL CHECK (json_valid(config_json)),  -- full resolved config
  plugins TEXT NOT NULL CHECK (json_valid(plugins)),          -- [{kind,name,version,library,file,sha256}]
  host TEXT,
  git_revision TEXT,
  host_version TEXT,
  command_line TEXT,
  switch_mode TEXT NOT NULL DEFAULT 'never' CHECK (switch_mode IN ('never', 'fixed', 'adaptive')),
  status TEXT NOT NULL DEFAULT 'running'
    CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
  failure_reason TEXT,
  started_at REAL NOT NULL,
  finished_at REAL,
  heartbeat_at REAL NOT NULL,                   -- updated by every flush; stale => the process died
  env_steps INTEGER NOT NULL DEFAULT 0,         -- real interaction steps so far (kappa at the end)
  total_timesteps INTEGER NOT NULL DEFAULT 0    -- T_task, the budget
) STRICT;
-- The grid every paper query groups by.
CREATE INDEX runs_grid ON runs(experiment_id, algorithm, env, generator, switch_mode, seed);

-- Metric names get small integer ids so that each point costs ~30 bytes, not ~100.
CREATE TABLE metric_keys(
  key_id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
) STRICT;

-- One point per (run, key, timestep); logging a (key, timestep) twice keeps the last value.
-- The primary key is the only index needed: every read is "these keys of this run, by time".
CREATE TABLE scalar_points(
  run_id INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  key_id INTEGER NOT NULL REFERENCES metric_keys(key_id),
  timestep INTEGER NOT NULL,
  env_steps INTEGER NOT NULL,
  value REAL,                                   -- NULL = NaN
  PRIMARY KEY (run_id, key_id, timestep)
) STRICT, WITHOUT ROWID;

-- Switch time (kind 'switch'), l0, NaN abort, resume, checkpoint ...; payload is a JSON object.
CREATE TABLE events(
  event_id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  timestep INTEGER NOT NULL,
  env_steps INTEGER NOT NULL,
  kind TEXT NOT NULL,
  payload TEXT CHECK (payload IS NULL OR json_valid(payload))
) STRICT;
CREATE INDEX events_by_run ON events(run_id, kind, timestep);

-- `return` is not an SQLite keyword (3.40 accepts it unquoted); users need not quote it.
CREATE TABLE episodes(
  episode_id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  timestep INTEGER NOT NULL,                    -- eval episodes sharing a timestep form one eval round
  env_steps INTEGER NOT NULL,
  kind TEXT NOT NULL CHECK (kind IN ('train', 'eval', 'demo')),
  return REAL,                                  -- NULL = NaN
  length INTEGER NOT NULL,
  success INTEGER NOT NULL CHECK (success IN (0, 1))
) STRICT;
CREATE INDEX episodes_by_run ON episodes(run_id, kind, timestep);

-- Wall-clock seconds per phase (env, generator, imagination, policy); kept out of scalars.
CREATE TABLE timings(
  run_id INTEGER NOT NULL REFERENCES runs(run_id) ON DELETE CASCADE,
  timestep INTEGER NOT NULL,
  phase TEXT NOT NULL,
  seconds REAL
) STRICT;
CREATE INDEX timings_by_run ON timings(run_id, phase, timestep);

-- Per-env success threshold for steps-to-threshold; envs without a row use settings.
CREATE TABLE task_thresholds(
  env TEXT PRIMARY KEY,
  success_threshold REAL NOT NULL DEFAULT 0.8 CHECK (success_threshold BETWEEN 0 AND 1)
) STRICT;

------------------------------------------------------------------------------------------------
-- Views. Written as JOIN + GROUP BY: a correlated subquery over an aggregate view was 650x slower
-- over 500 runs (measured, shared/reference/experiment-tracking.md).
------------------------------------------------------------------------------------------------

-- Points with their names.
CREATE VIEW scalars AS
SELECT p.run_id, p.timestep, p.env_steps, k.name AS key, p.value
FROM scalar_points p JOIN metric_keys k ON k.key_id = p.key_id;

-- Runs with the dead-run rule applied: a 'running' run whose heartbeat is older than
-- settings.stale_after_s reports 'stale' (SIGKILL, OOM, power loss: nothing could mark it).
CREATE VIEW run_status AS
SELECT r.run_id, r.run_uuid, r.experiment_id, x.name AS experiment, r.algorithm, r.env, r.generator,
       r.switch_mode, r.seed,
       CASE WHEN r.status = 'running'
                 AND (julianday('now') - 2440587.5) * 86400.0 - r.heartbeat_at > s.stale_after_s
            THEN 'stale' ELSE r.status END AS status,
       r.status AS stored_status,
       (julianday('now') - 2440587.5) * 86400.0 - r.heartbeat_at AS heartbeat_age_s,
       r.failure_reason, r.started_at, r.finished_at, r.heartbeat_at, r.env_steps, r.total_timesteps
FROM runs r JOIN experiments x ON x.experiment_id = r.experiment_id CROSS JOIN settings s;

-- One row per eval round (eval episodes sharing a timestep). std is the population standard
-- deviation of the returns (numpy's default, ddof=0).
CREATE VIEW v_eval AS
SELECT run_id,
       ROW_NUMBER() OVER (PARTITION BY run_id ORDER BY timestep) AS eval_round,
       timestep,
       MAX(env_steps) AS env_steps,
       AVG(return) AS mean_return,
       sqrt(MAX(0.0, AVG(return * return) - AVG(return) * AVG(return))) AS std_return,
       AVG(success) AS success_rate,
       COUNT(*) AS n_episodes
FROM episodes WHERE kind = 'eval'
GROUP BY run_id, timestep;

-- kappa: real-environment interaction steps per run, with the switch (first 'switch' event).
CREATE VIEW v_env_steps AS
SELECT r.run_id, r.experiment_id, r.algorithm, r.env, r.generator, r.switch_mode, r.seed, r.status,
       r.env_steps, r.total_timesteps,
       sw.switch_timestep, sw.switch_env_steps
FROM runs r
LEFT JOIN (SELECT run_id, MIN(timestep) AS switch_timestep, MIN(env_steps) AS switch_env_steps
           FROM events WHERE kind = 'switch' GROUP BY run_id) sw ON sw.run_id = r.run_id;

-- First eval round whose success rate reaches the env's threshold; reached = 0 (and NULL
-- timestep) when none did.
CREATE VIEW v_steps_to_threshold AS
SELECT r.run_id, r.experiment_id, r.algorithm, r.env, r.generator, r.switch_mode, r.seed, r.status,
       COALESCE(t.success_threshold, s.default_success_threshold) AS threshold,
       MIN(CASE WHEN e.success_rate >= COALESCE(t.success_threshold, s.default_success_threshold)
                THEN e.timestep END) AS timestep,
       MIN(CASE WHEN e.success_rate >= COALESCE(t.success_threshold, s.default_success_threshold)
                THEN e.env_steps END) AS env_steps,
       COALESCE(MAX(e.success_rate >= COALESCE(t.success_threshold, s.default_success_threshold)), 0)
         AS reached,
       COUNT(e.run_id) AS n_eval_rounds
FROM runs r CROSS JOIN settings s
LEFT JOIN task_thresholds t ON t.env = r.env
LEFT JOIN v_eval e ON e.run_id = r.run_id
GROUP BY r.run_id;

-- delta = (k0 - k1) / k0 (paper eq. 17) per experiment x algorithm x env x treatment, against the
-- matching baseline: same experiment, algorithm and env, generator 'none', switch_mode 'never'.
-- Only finished runs count. kappa of a group is the mean final env_steps of its runs that reached
-- the success threshold; delta is NULL (the paper's N/A) unless both sides have such a run.
CREATE VIEW v_reduction_ratio AS
WITH g AS (
  SELECT st.experiment_id, st.algorithm, st.env, st.generator, st.switch_mode,
         COUNT(*) AS n, SUM(st.reached) AS n_success,
         AVG(CASE WHEN st.reached THEN r.env_steps END) AS kappa,
         AVG(st.env_steps) AS mean_env_steps_to_threshold
  FROM v_steps_to_threshold st JOIN runs r ON r.run_id = st.run_id
  WHERE st.status = 'finished'
  GROUP BY st.experiment_id, st.algorithm, st.env, st.generator, st.switch_mode)
SELECT s.experiment_id, x.name AS experiment, s.algorithm, s.env, s.generator, s.switch_mode,
       b.kappa AS k0, s.kappa AS k1,
       CASE WHEN b.n_success > 0 AND s.n_success > 0 AND b.kappa > 0
            THEN (b.kappa - s.kappa) / b.kappa END AS delta,
       b.n AS n0, b.n_success AS n0_success, s.n AS n1, s.n_success AS n1_success,
       b.mean_env_steps_to_threshold AS env_steps_to_threshold0,
       s.mean_env_steps_to_threshold AS env_steps_to_threshold1
FROM g s
JOIN g b ON b.experiment_id = s.experiment_id AND b.algorithm = s.algorithm AND b.env = s.env
        AND b.generator = 'none' AND b.switch_mode = 'never'
JOIN experiments x ON x.experiment_id = s.experiment_id
WHERE NOT (s.generator = 'none' AND s.switch_mode = 'never');

-- Fixed vs adaptive switch side by side, per experiment x algorithm x env x generator, over
-- finished runs. Switch time = first 'switch' event; runs without one count in *_no_switch.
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
       SUM(st.switch_mode = 'adaptive' AND es.switch_timestep IS NULL) AS adaptive_no_switch
FROM v_steps_to_threshold st
JOIN v_env_steps es ON es.run_id = st.run_id
JOIN experiments x ON x.experiment_id = st.experiment_id
WHERE st.status = 'finished' AND st.switch_mode IN ('fixed', 'adaptive')
GROUP BY st.experiment_id, st.algorithm, st.env, st.generator;

-- Learning curve: mean and standard error over seeds of each eval timestep, per grid cell.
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
         AS stderr_return
FROM v_eval e JOIN runs r ON r.run_id = e.run_id
WHERE r.status = 'finished'
GROUP BY r.experiment_id, r.algorithm, r.env, r.generator, r.switch_mode, e.timestep;

PRAGMA user_version = 1;
