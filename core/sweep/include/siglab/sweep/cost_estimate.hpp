// A sweep cell's CPU time, estimated before it runs from benchmarked costs: per update of its
// algorithm (siglab_algorithms_bench), per env step of its task (siglab_bench_envs), per timestep of
// its generator (siglab_sig_bench) and per action. The cost table is JSON (builtin_costs() holds the
// figures measured for docs/performance.md; a file of the same form replaces it):
//   {"machine": "...",
//    "dims":        "obs/act" the plain entries were measured at (default "2/2"),
//    "update_ms":   {"<algorithm>": {"<hidden widths, e.g. 256x256>": ms at "batch",
//                                    "<widths>@<obs>/<act>, e.g. 64x64@42/7": ms at those dims}},
//    "batch":       {"<algorithm>": the batch size those figures were measured at},
//    "window_step_ms": {"<algorithm>": {"<hidden>": ms per window step beyond the first}},
//    "env_step_us": {"<env>": us per step},
//    "act_us":      {"<hidden>": us per action on one observation},
//    "generator_ms": {"<generator>": {"<hidden>": {"train": ms per training call, "imagine": ms per timestep,
//                                                  "train_every": the plugin's own cadence (default 1)}}}}
// A generator's "train_every" in the table is the timesteps between its training calls when the cell's
// config does not set it (SIG trains every timestep, MBPO every 250).
// Every table keyed by widths (update_ms, window_step_ms, act_us, generator_ms) may hold entries
// at other dims ("@42/7"); a cell takes, at its widths, the entry nearest its task's obs + act. A
// width not in the table scales from the nearest listed one by the ratio of multiply-adds, a
// batch by its ratio to the table's. What it cannot know it assumes and says: an adaptive switch
// is taken never to happen (an upper bound on env steps).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace siglab::sweep {

// What a cell's cost depends on: its resolved config and what its plugins declare.
struct CellWork {
  std::string algorithm;
  std::vector<int> hidden;            // algorithm.config.hidden (empty: the algorithm has none)
  uint32_t batch_size = 256, seq_len = 1, pretrain_updates = 0;
  std::string env;
  uint32_t horizon = 0;               // env steps per episode at most
  uint32_t obs_dim = 0, act_dim = 0;  // the task's; 0: unknown (the table's dims are taken)
  std::string generator;              // "" when none
  std::vector<int> generator_hidden;  // generator.config.hidden
  uint32_t generator_train_every = 0;  // generator.config.train_every; 0: not set (the table's cadence)
  uint32_t updates_per_step = 1;       // policy updates per timestep (a generator's advice may raise it)
  int64_t total_timesteps = 0, learning_starts = 0, eval_every = 0, eval_episodes = 0, demo_episodes = 0;
  std::string switch_mode = "never";  // never | fixed | adaptive
  int64_t switch_at = 0;
  double f_less = 0.0;
};

struct CellEstimate {
  double updates = 0, env_steps = 0;  // counts
  double update_s = 0, env_s = 0, act_s = 0, generator_s = 0;
  std::vector<std::string> notes;     // assumptions made and table entries scaled or missing
  double total_s() const { return update_s + env_s + act_s + generator_s; }
};

const nlohmann::json& builtin_costs();
// A cost table from a file; ConfigError("FILE: ...") if unreadable or malformed.
nlohmann::json load_costs(const std::string& path);

CellEstimate estimate(const CellWork& work, const nlohmann::json& costs);

// "2.41 CPU h" / "37.5 CPU min" / "12 CPU s".
std::string format_cpu_time(double seconds);

}  // namespace siglab::sweep
