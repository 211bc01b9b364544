#include "sweep_estimate.hpp"

#include <siglab/run/run_config.hpp>
#include <siglab/run/session.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace siglab::cli {

using nlohmann::json;

namespace {
std::vector<int> widths(const json& config) {
  return config.contains("hidden") && config.at("hidden").is_array() ? config.at("hidden").get<std::vector<int>>()
                                                                     : std::vector<int>{};
}
}  // namespace

sweep::CellWork cell_work(const json& cell_config, const plugin::Registry& registry) {
  run::Session session(run::resolve_run_config(cell_config), registry);
  const run::RunConfig& c = session.config();
  const run::RunParts parts = session.parts();
  sweep::CellWork w;
  w.algorithm = c.algorithm.name;
  w.hidden = widths(c.algorithm.config);
  const siglab_algorithm_info& info = parts.algorithm.info();
  w.batch_size = info.batch_size;
  w.seq_len = info.seq_len;
  w.pretrain_updates = info.pretrain_updates;
  w.env = c.env.name;
  w.horizon = parts.env.spec().horizon;
  w.obs_dim = parts.env.spec().obs_dim;
  w.act_dim = parts.env.spec().act_dim;
  if (c.generator) {
    w.generator = c.generator->name;
    w.generator_hidden = widths(c.generator->config);
    w.generator_train_every = c.generator->config.value("train_every", 0u);
  }
  const run::TrainerConfig& t = c.trainer;
  // What the generator asks of the host at the first timestep: MBPO's 20 policy updates per step.
  if (parts.generator != nullptr)
    w.updates_per_step = std::max(1u, parts.generator->advise(t.learning_starts).updates_per_step);
  w.total_timesteps = t.total_timesteps;
  w.learning_starts = t.learning_starts;
  w.eval_every = t.eval_every;
  w.eval_episodes = t.eval_episodes;
  w.demo_episodes = info.wants_demos ? t.demo_episodes : 0;
  w.switch_mode = t.schedule.mode;
  w.switch_at = t.schedule.switch_at;
  w.f_less = t.schedule.f_less;
  return w;
}

double print_estimate(const std::vector<sweep::Cell>& cells, const plugin::Registry& registry, const json& costs,
                      std::ostream& out) {
  double total = 0, updates = 0, env = 0, act = 0, generator = 0;
  std::set<std::string> notes;
  for (const sweep::Cell& cell : cells) {
    const sweep::CellEstimate e = sweep::estimate(cell_work(cell.config, registry), costs);
    char line[96];
    std::snprintf(line, sizeof line, "%-14s", sweep::format_cpu_time(e.total_s()).c_str());
    out << "cell " << cell.index << ": " << line << " " << sweep::describe(cell) << "\n";
    total += e.total_s();
    updates += e.update_s;
    env += e.env_s;
    act += e.act_s;
    generator += e.generator_s;
    notes.insert(e.notes.begin(), e.notes.end());
  }
  out << "estimated: " << sweep::format_cpu_time(total) << " for " << cells.size() << " cells (updates "
      << sweep::format_cpu_time(updates) << ", env steps " << sweep::format_cpu_time(env) << ", acting "
      << sweep::format_cpu_time(act) << ", generator " << sweep::format_cpu_time(generator) << ")\n";
  out << "costs: " << costs.value("machine", std::string("(a cost table without \"machine\")"))
      << "; rates differ between machines, measure yours with the bench programs (docs/performance.md)\n";
  for (const auto& n : notes) out << "note: " << n << "\n";
  return total;
}

}  // namespace siglab::cli
