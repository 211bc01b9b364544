-- siglab experiment database, migration 2 -> 3: what a user needs to judge imagined data, and a
-- fair AVM ablation.
--
-- Embedded at build time (core/db/migrations.cpp); never edit it once released, append 004_*.sql.
--
-- What it adds:
--   * v_sig_levels: per run, log point and reward level, the share of imagined steps labelled with
--     that level, and RIM's recall and precision for it on the held-out real transitions SSG never
--     trains on. It reads the generator's per-timestep counts sig/level<i>/{imagined, heldout,
--     predicted, correct} (period means; ratios of means are ratios of the period's counts) and the
--     level values from the payload of the run's l0 event.
--   * v_sig_imagination: per run and log point, imagined trajectories and transitions, the share of
--     trajectories that ended at a terminal level, and the rounds rejected by reason.
--   * v_avm_ablation gains the mean switch timestep (T_sig) and the count of runs that never
--     switched on each side: without AVM, L_A leaves L_ssg while eps and tau stay, so that variant
--     switches earlier for mechanical reasons; the ablation is only read with T_sig beside it.
-- Existing view columns keep their names and order; new columns come last.

CREATE VIEW v_sig_levels AS
WITH lv AS (
  SELECT s.run_id, s.timestep, s.env_steps,
         CAST(substr(s.key, 10, instr(substr(s.key, 10), '/') - 1) AS INTEGER) AS level,
         substr(s.key, 10 + instr(substr(s.key, 10), '/')) AS what, s.value
  FROM scalars s WHERE s.key LIKE 'sig/level%/%'),
p AS (
  SELECT run_id, timestep, MAX(env_steps) AS env_steps, level,
         MAX(CASE WHEN what = 'imagined' THEN value END) AS imagined,
         MAX(CASE WHEN what = 'heldout' THEN value END) AS heldout,
         MAX(CASE WHEN what = 'predicted' THEN value END) AS predicted,
         MAX(CASE WHEN what = 'correct' THEN value END) AS correct
  FROM lv GROUP BY run_id, timestep, level),
tot AS (SELECT run_id, timestep, SUM(imagined) AS imagined FROM p GROUP BY run_id, timestep)
SELECT p.run_id, p.timestep, p.env_steps, p.level,
       json_extract(l0.payload, '$.levels[' || p.level || ']') AS reward,
       CASE WHEN tot.imagined > 0 THEN p.imagined / tot.imagined END AS imagined_share,
       CASE WHEN p.heldout > 0 THEN p.correct / p.heldout END AS recall,
       CASE WHEN p.predicted > 0 THEN p.correct / p.predicted END AS precision,
       p.imagined AS imagined_per_step, p.heldout AS heldout_per_step,
       p.predicted AS predicted_per_step, p.correct AS correct_per_step
FROM p JOIN tot ON tot.run_id = p.run_id AND tot.timestep = p.timestep
LEFT JOIN events l0 ON l0.run_id = p.run_id AND l0.kind = 'l0';

CREATE VIEW v_sig_imagination AS
WITH k AS (
  SELECT run_id, timestep, MAX(env_steps) AS env_steps,
         MAX(CASE WHEN key = 'sig/imagined_trajectories' THEN value END) AS trajectories,
         MAX(CASE WHEN key = 'sig/imagined_transitions' THEN value END) AS transitions,
         MAX(CASE WHEN key = 'sig/terminal' THEN value END) AS terminal,
         MAX(CASE WHEN key = 'sig/rejected_uncertain' THEN value END) AS rejected_uncertain,
         MAX(CASE WHEN key = 'sig/rejected_nonfinite' THEN value END) AS rejected_nonfinite,
         MAX(CASE WHEN key = 'sig/rejected_out_of_bounds' THEN value END) AS rejected_out_of_bounds,
         MAX(CASE WHEN key = 'sig/truncated_uncertain' THEN value END) AS truncated_uncertain,
         MAX(CASE WHEN key = 'sig/clipped_steps' THEN value END) AS clipped_steps
  FROM scalars WHERE key LIKE 'sig/%' GROUP BY run_id, timestep)
SELECT run_id, timestep, env_steps, trajectories AS trajectories_per_step,
       transitions AS transitions_per_step,
       CASE WHEN trajectories > 0 THEN terminal / trajectories END AS terminal_share,
       CASE WHEN trajectories + rejected_uncertain + rejected_nonfinite + COALESCE(rejected_out_of_bounds, 0) > 0
            THEN (rejected_uncertain + rejected_nonfinite + COALESCE(rejected_out_of_bounds, 0))
                 / (trajectories + rejected_uncertain + rejected_nonfinite + COALESCE(rejected_out_of_bounds, 0))
       END AS rejected_share,
       rejected_uncertain AS rejected_uncertain_per_step, rejected_nonfinite AS rejected_nonfinite_per_step,
       rejected_out_of_bounds AS rejected_out_of_bounds_per_step,
       truncated_uncertain AS truncated_uncertain_per_step, clipped_steps AS clipped_steps_per_step
FROM k WHERE trajectories IS NOT NULL;

DROP VIEW v_avm_ablation;
CREATE VIEW v_avm_ablation AS
WITH g AS (
  SELECT st.experiment_id, st.algorithm, st.mcac, st.env, st.generator, st.switch_mode, st.avm,
         COUNT(*) AS n, SUM(st.reached) AS n_success,
         AVG(CASE WHEN st.reached THEN r.env_steps END) AS kappa,
         AVG(st.env_steps) AS env_steps_to_threshold,
         CASE WHEN COUNT(st.env_steps) > 1 THEN sqrt(MAX(0.0,
              (SUM(st.env_steps * st.env_steps) - COUNT(st.env_steps) * AVG(st.env_steps) * AVG(st.env_steps))
              / (COUNT(st.env_steps) - 1)) / COUNT(st.env_steps)) END AS env_steps_to_threshold_se,
         AVG(es.switch_timestep) AS switch_timestep,
         SUM(es.switch_timestep IS NULL) AS no_switch
  FROM v_steps_to_threshold st JOIN runs r ON r.run_id = st.run_id
  JOIN v_env_steps es ON es.run_id = st.run_id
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
       MAX(CASE WHEN g.avm = 0 THEN g.env_steps_to_threshold_se END) AS without_env_steps_to_threshold_se,
       MAX(CASE WHEN g.avm = 1 THEN g.switch_timestep END) AS with_switch_timestep,
       SUM(g.no_switch * g.avm) AS with_no_switch,
       MAX(CASE WHEN g.avm = 0 THEN g.switch_timestep END) AS without_switch_timestep,
       SUM(g.no_switch * (1 - g.avm)) AS without_no_switch
FROM g JOIN experiments x ON x.experiment_id = g.experiment_id
GROUP BY g.experiment_id, g.algorithm, g.mcac, g.env, g.generator, g.switch_mode;
