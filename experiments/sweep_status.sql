-- Where a merged sweep stands: runs per experiment and status (stale = its process died), and
-- every run that did not finish, with why. A cell that failed and then finished on a retry shows
-- both attempts under one run_key.
--   siglab query --db sweep.db "$(cat experiments/sweep_status.sql)"
SELECT experiment, status, count(*) AS runs, count(DISTINCT run_key) AS cells,
       group_concat(CASE WHEN status <> 'finished' THEN algorithm || '/' || env || '/seed ' || seed || ': ' ||
                         COALESCE(failure_reason, 'no reason recorded') END, char(10)) AS why
FROM run_status
GROUP BY experiment, status
ORDER BY experiment, status;
