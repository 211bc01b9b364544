-- Paper figure 6: SIG with vs without AVM. Steps to the success threshold (mean +- standard
-- error over seeds), kappa, and how many seeds succeeded.
--   siglab query --db sweep.db "$(cat experiments/avm_ablation.sql)"
SELECT algorithm || CASE mcac WHEN 1 THEN '+MCAC' ELSE '' END AS algorithm, env AS task,
       with_success || '/' || with_n AS with_ok,
       round(with_env_steps_to_threshold) AS with_steps, round(with_env_steps_to_threshold_se) AS with_se,
       round(with_kappa) AS with_kappa,
       without_success || '/' || without_n AS without_ok,
       round(without_env_steps_to_threshold) AS without_steps, round(without_env_steps_to_threshold_se) AS without_se,
       round(without_kappa) AS without_kappa
FROM v_avm_ablation
WHERE experiment = 'avm-ablation' AND generator = 'sig'
ORDER BY algorithm, env;
