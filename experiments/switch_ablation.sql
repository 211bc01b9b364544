-- Fixed (T_task/2) vs adaptive switch of SIG, side by side, per algorithm and task; then the
-- reduction ratio of each against the common baseline.
--   siglab query --db sweep.db "$(cat experiments/switch_ablation.sql)"
SELECT s.algorithm || CASE s.mcac WHEN 1 THEN '+MCAC' ELSE '' END AS algorithm, s.env AS task,
       s.fixed_n, round(s.fixed_switch_timestep) AS fixed_t_switch, round(s.fixed_env_steps) AS fixed_kappa,
       round(s.fixed_success_rate, 2) AS fixed_success,
       s.adaptive_n, round(s.adaptive_switch_timestep) AS adaptive_t_sig, round(s.adaptive_env_steps) AS adaptive_kappa,
       round(s.adaptive_success_rate, 2) AS adaptive_success, s.adaptive_no_switch,
       -- delta is N/A unless both sides reached the threshold (eq. 17): printf would turn NULL into 0.00%.
       CASE WHEN f.delta IS NULL THEN 'N/A' ELSE printf('%.2f%%', 100 * f.delta) END AS fixed_delta,
       CASE WHEN a.delta IS NULL THEN 'N/A' ELSE printf('%.2f%%', 100 * a.delta) END AS adaptive_delta
FROM v_switch_ablation s
LEFT JOIN v_reduction_ratio f ON f.experiment_id = s.experiment_id AND f.algorithm = s.algorithm
     AND f.mcac IS s.mcac AND f.env = s.env AND f.generator = s.generator AND f.avm IS s.avm
     AND f.switch_mode = 'fixed'
LEFT JOIN v_reduction_ratio a ON a.experiment_id = s.experiment_id AND a.algorithm = s.algorithm
     AND a.mcac IS s.mcac AND a.env = s.env AND a.generator = s.generator AND a.avm IS s.avm
     AND a.switch_mode = 'adaptive'
WHERE s.experiment = 'switch-ablation'
ORDER BY s.algorithm, s.env;
