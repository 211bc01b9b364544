// The Slurm launcher: a job-array script whose task I runs manifest cell I into its own database
// file on node-local scratch ($TMPDIR, else /tmp) and moves the file into the shared results
// directory when the run ends, finished, failed or interrupted at the time limit. The database is
// never written over NFS. Tasks are requeueable (--requeue) and get SIGTERM `signal_grace` seconds
// before their time limit: the run checkpoints, its file and checkpoint move to results/, and a
// requeued (or resubmitted) task copies both back and resumes the run instead of starting over.
#pragma once

#include <siglab/sweep/sweep_file.hpp>

#include <string>
#include <vector>

namespace siglab::sweep {

struct SlurmOptions {
  std::string siglab;                 // absolute path of the siglab executable on the nodes
  std::string out_dir;                // absolute: manifest.jsonl, sweep.sbatch, results/, logs/
  std::string job_name = "siglab";
  std::string partition, time;        // "" -> the cluster's defaults
  int cpus = 1;                       // --cpus-per-task
  int max_parallel = 0;               // > 0: --array=...%N
  int signal_grace = 300;             // seconds before the time limit of --signal=B:TERM@N; 0: none
  std::vector<std::string> run_args;  // appended to every `siglab run` (e.g. --plugin-dir D)
};

// results/<key>.db: where task I leaves cell I's file.
std::string slurm_result_path(const std::string& out_dir, const std::string& key);

// "0-3,7,9-11": Slurm's --array syntax for the given (sorted) indices.
std::string array_spec(const std::vector<size_t>& indices);

// The sbatch script for the given cells of the manifest at out_dir/manifest.jsonl; `todo` lists
// the manifest indices to run (the others are finished).
std::string slurm_script(const std::vector<Cell>& cells, const std::vector<size_t>& todo, const SlurmOptions& o);

}  // namespace siglab::sweep
