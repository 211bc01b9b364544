// What the report reads from an experiment database, through the public tables and views
// (run_status, v_eval, v_env_steps, v_steps_to_threshold, v_reduction_ratio, v_switch_ablation,
// scalars, timings). Columns are selected by name, so views that gain columns still read.
#pragma once

#include <siglab/db/experiment_db.hpp>

#include <cstdint>
#include <map>
#include <set>
#include <optional>
#include <string>
#include <vector>

namespace siglab::report {

// An algorithm group: the runs that differ only by seed (and task).
struct GroupKey {
  std::string experiment, algorithm, generator, switch_mode;
  int avm = -1;  // the AVM flag (kAvmOptions): 1 on, 0 off, -1 not in the config
  // The algorithm's MCAC option (algorithm.config.mcac): SAC and SAC + MCAC ("SM") share the
  // plugin name and are told apart here. 1 on, 0 off, -1 not in the config.
  int mcac = -1;
  std::string rim;  // SIG's reward model (generator.config.rim: levels, l1); "" when not in the config
  // The order of legends and rows: per algorithm (without MCAC first) the baseline first (no
  // generator, then never, fixed, adaptive switch), with AVM before without, RIM levels before l1.
  bool operator<(const GroupKey& o) const;
  bool operator==(const GroupKey&) const = default;
  // "sac + sig (adaptive)", "sac+mcac + sig (adaptive, w/o AVM)", "sac + sig (adaptive, RIM l1)",
  // "random (fixed switch)". RIM is named only when it is not SIG's default (levels).
  std::string label(bool with_experiment) const;
};

// Where a run ran, from its `platform` events (the host writes one at the start and one at every
// resume): the CPU and build of each part. Empty for runs recorded before the event existed.
struct Platform {
  std::string cpu, compiler, build_type, flags, march_native, git_revision;
  bool native = false;
  bool operator==(const Platform&) const = default;
};

struct RunRecord {
  int64_t run_id = 0;
  std::string run_key;          // the sweep cell's key; "" for a run outside a sweep
  GroupKey group;
  std::string env;
  int64_t seed = 0;
  std::string status;          // run_status.status: 'stale' for a dead 'running' run
  std::string stored_status;   // runs.status
  double heartbeat_age_s = 0;
  std::string failure_reason;
  int64_t env_steps = 0, total_timesteps = 0;  // kappa so far, T_task
  std::string config_json;
  std::optional<int64_t> switch_timestep, switch_env_steps;  // first 'switch' event
  double threshold = 0;                        // the env's success threshold
  bool reached = false;                        // v_steps_to_threshold.reached
  std::optional<int64_t> steps_to_threshold;   // env_steps at the first eval round that reached it
  std::vector<Platform> platforms;             // one per start or resume, in order; distinct entries kept

  bool finished() const { return stored_status == "finished"; }
};

struct EvalRound {
  int64_t timestep = 0, env_steps = 0;
  double success_rate = 0, mean_return = 0;  // NaN return when stored as NULL
};

struct Point {
  int64_t timestep = 0;
  double value = 0;  // NaN = stored NULL (a diverged loss)
};

// A row of v_reduction_ratio (paper table 2 and eq. 17).
struct ReductionRow {
  std::string experiment, algorithm, env, generator, switch_mode;
  std::optional<double> k0, k1, delta, steps_to_threshold0, steps_to_threshold1;
  int64_t n0 = 0, n0_success = 0, n1 = 0, n1_success = 0;
  int mcac = -1, avm = -1;  // the views' variant columns (MCAC option, AVM flag): 1 on, 0 off, -1 NULL
};

// One side (fixed or adaptive) of a v_switch_ablation row.
struct AblationSide {
  int64_t n = 0, no_switch = 0;
  std::optional<double> switch_timestep, env_steps, success_rate, env_steps_to_threshold;
};
struct SwitchAblationRow {
  std::string experiment, algorithm, env, generator;
  AblationSide fixed, adaptive;
  int mcac = -1, avm = -1;
};

// The trainer's per-period CPU timing: a row of `timings` that is not a phase (it spans them all).
inline constexpr const char* kCpuTiming = "cpu";

struct ReportData {
  std::string db_path;
  std::optional<std::string> experiment;             // the filter, if any
  std::vector<std::string> experiments;               // names present after filtering
  std::vector<RunRecord> runs;                        // by run_id
  std::map<int64_t, std::vector<EvalRound>> evals;    // run_id -> rounds by timestep
  std::map<int64_t, std::map<std::string, std::vector<Point>>> scalars;  // run_id -> LossKey name -> points
  std::map<int64_t, std::map<std::string, double>> timings;  // run_id -> phase -> total seconds
  // run_id -> seconds up to each logged timestep (cumulative, in order): the process's CPU seconds
  // where the run recorded them (the timing `cpu`, kCpuTiming), else the wall seconds of its phases
  std::map<int64_t, std::vector<Point>> timed_seconds;
  std::set<int64_t> cpu_timed;  // runs whose timed_seconds are CPU seconds
  std::vector<ReductionRow> reduction;
  std::vector<SwitchAblationRow> switch_ablation;
};

// The scalars the report plots (SIG's switch inputs, plugins/generators/sig/README.md), by the spec's name, and the keys
// they may be stored under: the spec's names, or the SIG plugin's ABI-safe keys (plugins/generators/
// sig/README.md). A run's points are read from the first of these keys it logged.
struct LossKey {
  std::string name;                 // L_ssg, mu_t, sigma_t
  std::vector<std::string> stored;  // scalars.key values, in order of preference
};
inline const std::vector<LossKey> kLossKeys = {
    {"L_ssg", {"L_ssg", "sig/l_ssg"}}, {"mu_t", {"mu_t", "sig/mu"}}, {"sigma_t", {"sigma_t", "sig/sigma"}}};
// The AVM flag in config_json: the name, then the SIG plugin's option.
inline const std::vector<std::string> kAvmOptions = {"/generator/config/avm", "/generator/config/use_avm"};

// Reads everything the report needs in one read transaction (a consistent snapshot while runs
// are still writing). Throws db::DbError naming the file.
ReportData load(const db::Database& db, const std::optional<std::string>& experiment);

}  // namespace siglab::report
