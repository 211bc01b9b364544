#include <siglab/sweep/cost_estimate.hpp>

#include <siglab/run/run_config.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace siglab::sweep {

using nlohmann::json;

namespace {

// Measured 2026-12-18 on the 2-core Intel Xeon VM (AVX-512, GCC 12, -march=native), one thread,
// thread CPU time, obs/act 2/2 (Navigation), load average 4-6: siglab_algorithms_bench (updates;
// GQE's window step from its 100k-buffer row: (n 32 - SAC) / 31), siglab_sig_bench 100 1
// navigation (SIG), docs/performance-envs.md (env steps). docs/performance.md has the commands.
// MBPO: siglab_mbpo_bench lift 20000 10 64 (docs/performance-mbpo.md), 7 members of 4x200: one
// retrain of 10 epochs on 20,000 real rows (95.6 ms per env step x train_every 250), rollouts at
// length 5 (68.8 ms per env step); its 20 policy updates per step are priced as updates.
const char* const kBuiltin = R"json({
  "machine": "Intel Xeon (Sapphire Rapids class, AVX-512) VM, 1 thread, 2026-12-18, obs/act 2/2",
  "dims": "2/2",
  "update_ms": {
    "sac": {"256x256": 5.2, "64x64": 0.60},
    "td3": {"256x256": 3.6, "64x64": 0.43},
    "oefd": {"256x256": 4.2, "64x64": 0.44},
    "gqe": {"256x256": 5.2, "64x64": 0.60},
    "cql": {"32x32": 13.4},
    "random": {"": 0.0}
  },
  "batch": {"sac": 256, "td3": 256, "oefd": 256, "gqe": 256, "cql": 1024, "random": 256},
  "window_step_ms": {"gqe": {"256x256": 0.69, "64x64": 0.087}},
  "env_step_us": {"navigation": 0.1, "extraction": 200, "push": 240, "lift": 300, "door": 400, "pendulum": 1},
  "act_us": {"256x256": 2.9, "64x64": 0.7},
  "generator_ms": {"sig": {"256x256": {"train": 2.9, "imagine": 0.73}},
                   "mbpo": {"200x200x200x200": {"train": 23900, "imagine": 68.8, "train_every": 250}}}
})json";

std::string widths_key(const std::vector<int>& hidden) {
  std::string k;
  for (size_t i = 0; i < hidden.size(); ++i) {
    if (i > 0) k += 'x';
    k += std::to_string(hidden[i]);
  }
  return k;
}

std::vector<int> widths_of(const std::string& key) {
  std::vector<int> w;
  size_t pos = 0;
  while (pos < key.size()) {
    const size_t x = key.find('x', pos);
    w.push_back(std::stoi(key.substr(pos, x - pos)));
    pos = x == std::string::npos ? key.size() : x + 1;
  }
  return w;
}

// Multiply-adds of the hidden part of a network per sample, with a small input and output layer
// (the tasks' dimensions are tens at most): what scales an update between widths.
double macs(const std::vector<int>& hidden) {
  double m = 0;
  for (size_t i = 0; i < hidden.size(); ++i) {
    m += 8.0 * hidden[i];
    if (i + 1 < hidden.size()) m += double(hidden[i]) * hidden[i + 1];
  }
  return std::max(m, 1.0);
}

// The cell's task dimensions (0 when unknown) and the dims the table's plain entries were measured at.
struct Dims {
  uint32_t obs = 0, act = 0;
  std::string table;
};

// "obs/act", e.g. "42/7", of a task; and its obs + act from such a string (0 when malformed).
std::string dims_key(uint32_t obs, uint32_t act) { return std::to_string(obs) + "/" + std::to_string(act); }
uint32_t dims_size(const std::string& dims) {
  uint32_t obs = 0, act = 0;
  return std::sscanf(dims.c_str(), "%u/%u", &obs, &act) == 2 ? obs + act : 0;
}

// The entry of table for hidden and the task's obs/act. Keys are widths ("64x64": measured at the
// table's "dims", 2/2 unless it says) or widths and dims ("64x64@42/7"). At the cell's widths the
// entry nearest in obs + act is taken (a note says when it is not the cell's own); at other widths
// the nearest listed plain width, scaled by the multiply-add ratio (a note says so); 0 and a note
// when the table has nothing.
double lookup(const json& table, const std::vector<int>& hidden, const Dims& dims, const std::string& what,
              CellEstimate& e) {
  if (!table.is_object() || table.empty()) {
    e.notes.push_back("no benchmarked cost for " + what + ": counted as 0");
    return 0.0;
  }
  const std::string key = widths_key(hidden);
  const std::string want_dims = dims.obs + dims.act > 0 ? dims_key(dims.obs, dims.act) : dims.table;
  const uint32_t want_size = dims_size(want_dims);
  std::string nearest, nearest_dims;
  uint32_t nearest_gap = UINT32_MAX;
  for (const auto& [k, v] : table.items()) {
    const size_t at = k.find('@');
    if (k.substr(0, at) != key) continue;
    const std::string k_dims = at == std::string::npos ? dims.table : k.substr(at + 1);
    const uint32_t size = dims_size(k_dims);
    const uint32_t gap = k_dims == want_dims ? 0 : (size > want_size ? size - want_size : want_size - size) + 1;
    if (gap < nearest_gap) nearest = k, nearest_dims = k_dims, nearest_gap = gap;
  }
  if (!nearest.empty()) {
    if (nearest_gap > 0 && !key.empty())  // without networks the dims change nothing
      e.notes.push_back(what + " for obs/act " + want_dims + " taken from the figure at " + nearest_dims);
    return table.at(nearest).get<double>();
  }
  const double want = macs(hidden);
  std::string best;
  double best_gap = INFINITY;
  for (const auto& [k, v] : table.items()) {
    if (k.find('@') != std::string::npos) continue;  // widths only, at the table's dims
    const double gap = k.empty() ? INFINITY : std::abs(std::log(macs(widths_of(k)) / want));
    if (best.empty() || gap < best_gap) best = k, best_gap = gap;
  }
  if (best.empty() || !std::isfinite(best_gap)) return table.begin()->get<double>();
  e.notes.push_back(what + " at hidden " + key + " scaled from " + best + " by multiply-adds");
  return table.at(best).get<double>() * want / macs(widths_of(best));
}

const json& section(const json& costs, const char* name, const std::string& key) {
  static const json empty = json::object();
  if (!costs.contains(name) || !costs.at(name).contains(key)) return empty;
  return costs.at(name).at(key);
}

}  // namespace

const json& builtin_costs() {
  static const json table = json::parse(kBuiltin);
  return table;
}

json load_costs(const std::string& path) {
  json j = run::load_json_file(path);
  if (!j.is_object() || !j.contains("update_ms") || !j.at("update_ms").is_object())
    throw run::ConfigError(path + ": a cost table needs an object \"update_ms\"");
  return j;
}

CellEstimate estimate(const CellWork& w, const json& costs) {
  CellEstimate e;
  // Updates: updates_per_step per timestep once learning starts, plus the pretraining ones.
  e.updates = double(std::max<int64_t>(0, w.total_timesteps - w.learning_starts)) * std::max(1u, w.updates_per_step) +
              w.pretrain_updates;
  const std::string& algo = w.algorithm;
  const Dims dims{w.obs_dim, w.act_dim, costs.value("dims", std::string("2/2"))};
  double per_update = lookup(section(costs, "update_ms", algo), w.hidden, dims, "update of " + algo, e);
  if (w.seq_len > 1) per_update += (w.seq_len - 1) * lookup(section(costs, "window_step_ms", algo), w.hidden, dims,
                                                             "window step of " + algo, e);
  const double ref_batch = costs.contains("batch") && costs.at("batch").contains(algo)
                               ? costs.at("batch").at(algo).get<double>()
                               : 256.0;
  per_update *= double(w.batch_size) / ref_batch;
  e.update_s = e.updates * per_update / 1e3;

  // Env steps: every timestep until the switch, f_less of one after it; evaluation episodes and
  // demonstrations run whole horizons (an upper bound: episodes may end early).
  double training_steps = double(w.total_timesteps);
  if (w.switch_mode == "fixed" && w.switch_at < w.total_timesteps)
    training_steps = double(w.switch_at) + double(w.total_timesteps - w.switch_at) * w.f_less;
  else if (w.switch_mode == "adaptive")
    e.notes.push_back("adaptive switch assumed never to happen (upper bound on env steps)");
  const double evaluations = (w.eval_every > 0 ? double(w.total_timesteps / w.eval_every) : 0.0) + 1.0;
  const double episode_steps = double(w.horizon) * (evaluations * w.eval_episodes + w.demo_episodes);
  e.env_steps = training_steps + episode_steps;
  const json& env_us = costs.contains("env_step_us") ? costs.at("env_step_us") : json::object();
  if (env_us.contains(w.env)) e.env_s = e.env_steps * env_us.at(w.env).get<double>() / 1e6;
  else e.notes.push_back("no benchmarked step cost for env " + w.env + ": counted as 0");
  // One action per training and evaluation step (demonstrations act by script).
  if (!w.hidden.empty() && costs.contains("act_us"))
    e.act_s = (training_steps + double(w.horizon) * evaluations * w.eval_episodes) *
              lookup(costs.at("act_us"), w.hidden, dims, "acting", e) / 1e6;

  if (!w.generator.empty()) {
    const json& g = section(costs, "generator_ms", w.generator);
    json train = json::object(), imagine = json::object();
    uint32_t cadence = 1;
    for (const auto& [k, v] : g.items()) {
      train[k] = v.value("train", 0.0);
      imagine[k] = v.value("imagine", 0.0);
      cadence = v.value("train_every", cadence);
    }
    if (w.generator_train_every > 0) cadence = w.generator_train_every;
    const double t = lookup(train, w.generator_hidden, dims, "update of generator " + w.generator, e);
    const double i = train.empty() ? 0.0 : lookup(imagine, w.generator_hidden, dims, "imagination", e);
    e.generator_s = double(w.total_timesteps) * (t / std::max(1u, cadence) + i) / 1e3;
  }
  return e;
}

std::string format_cpu_time(double s) {
  char b[48];
  if (s >= 3600) std::snprintf(b, sizeof b, "%.2f CPU h", s / 3600);
  else if (s >= 60) std::snprintf(b, sizeof b, "%.1f CPU min", s / 60);
  else std::snprintf(b, sizeof b, "%.0f CPU s", s);
  return b;
}

}  // namespace siglab::sweep
