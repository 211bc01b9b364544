-- Learning curves, mean +- standard error of the evaluation success rate over seeds, one row per
-- grid cell and eval timestep: Algo, Algo (Less Interact) and Algo + SIG on one task. Change the
-- experiment and task below; export with --csv for gnuplot or pandas.
--   siglab query --db sweep.db --csv "$(cat experiments/curves.sql)" > curves.csv
SELECT c.algorithm || CASE c.mcac WHEN 1 THEN '+MCAC' ELSE '' END AS algorithm,
       CASE WHEN c.generator = 'none' AND c.switch_mode = 'never' THEN 'Algo'
            WHEN c.generator = 'none' THEN 'Algo (Less Interact)'
            ELSE 'Algo + ' || upper(c.generator) ||
                 CASE c.switch_mode WHEN 'fixed' THEN ' (Fixed Switch)' ELSE '' END ||
                 CASE c.avm WHEN 0 THEN ' (w/o AVM)' ELSE '' END END AS variant,
       c.timestep, round(c.env_steps) AS env_steps, c.n_seeds,
       round(c.mean_success, 4) AS mean_success, round(c.stderr_success, 4) AS stderr_success,
       round(c.mean_return, 3) AS mean_return, round(c.stderr_return, 3) AS stderr_return
FROM v_curve c JOIN experiments x ON x.experiment_id = c.experiment_id
WHERE x.name = 'less-interact' AND c.env = 'lift'
ORDER BY algorithm, variant, c.timestep;
