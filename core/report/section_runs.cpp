// Section 5: every run with its status (stale = a 'running' run whose heartbeat stopped), the
// config keys whose values differ between groups, and where each group's wall-clock time went.
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace siglab::report {
namespace {

Table run_list(const ReportData& d) {
  Table t{"runs", "Runs",
          "run_status: stale = still 'running' with a heartbeat older than settings.stale_after_s (the process "
          "died); reached = an eval round at or above the success threshold.",
          {"run_id", "experiment", "algorithm", "env", "generator", "switch_mode", "AVM", "seed", "status",
           "env_steps", "total_timesteps", "switch timestep", "reached", "heartbeat age (s)", "failure_reason"},
          {}};
  for (const auto& r : d.runs) {
    const bool live = r.stored_status == "running";
    t.rows.push_back({Cell::num(static_cast<double>(r.run_id)), Cell::str(r.group.experiment),
                      Cell::str(r.group.algorithm), Cell::str(r.env), Cell::str(r.group.generator),
                      Cell::str(r.group.switch_mode),
                      Cell::str(r.group.avm == 1 ? "with" : r.group.avm == 0 ? "without" : ""),
                      Cell::num(static_cast<double>(r.seed)), Cell::str(r.status),
                      Cell::num(static_cast<double>(r.env_steps)), Cell::num(static_cast<double>(r.total_timesteps)),
                      r.switch_timestep ? Cell::num(static_cast<double>(*r.switch_timestep)) : Cell::missing(),
                      Cell::str(r.reached ? "yes" : "no"), live ? Cell::num(r.heartbeat_age_s, 0) : Cell::str(""),
                      Cell::str(r.failure_reason)});
  }
  return t;
}

// "/algorithm/config/lr" -> "algorithm.config.lr"; every leaf of the config, values as JSON text.
std::map<std::string, std::string> flat_config(const std::string& config_json) {
  std::map<std::string, std::string> out;
  const auto j = nlohmann::json::parse(config_json, nullptr, false);
  if (j.is_discarded()) return out;
  const auto flat = j.flatten();  // items() only views it: it must outlive the loop
  for (const auto& [pointer, value] : flat.items()) {
    std::string key = pointer.substr(pointer.empty() ? 0 : 1);
    std::replace(key.begin(), key.end(), '/', '.');
    out[key] = value.is_string() ? value.get<std::string>() : value.dump();
  }
  return out;
}

Table config_differences(const ReportData& d) {
  const auto groups = runs_by_group(d, "", false);
  Table t{"config_diff", "Config differences between groups",
          "flattened runs.config_json; only keys whose values differ between groups; a cell lists the values "
          "its runs used (absent = the key is not in those configs).",
          {"key"}, {}};
  // key -> group -> values used by the group's runs
  std::map<std::string, std::map<GroupKey, std::set<std::string>>> values;
  for (const auto& [g, runs] : groups) {
    t.columns.push_back(label(d, g));
    for (const auto* r : runs)
      for (const auto& [k, v] : flat_config(r->config_json)) values[k][g].insert(v);
  }
  for (const auto& [key, by_group] : values) {
    std::vector<Cell> row{Cell::str(key)};
    std::set<std::string> distinct;
    for (const auto& [g, runs] : groups) {
      std::string cell = "absent";
      if (const auto it = by_group.find(g); it != by_group.end()) {
        cell.clear();
        for (const auto& v : it->second) cell += (cell.empty() ? "" : ", ") + v;
      }
      distinct.insert(cell);
      row.push_back(Cell::str(cell));
    }
    if (distinct.size() > 1) t.rows.push_back(std::move(row));
  }
  return t;
}

// The trainer's phases (core/run/trainer.cpp) first, then any others a future trainer adds. The
// cpu timing is not a phase (it spans them): it gets its own column after the shares.
std::vector<std::string> phases(const ReportData& d) {
  std::vector<std::string> out = {"env", "generator_train", "imagine", "update", "eval"};
  for (const auto& [run, by_phase] : d.timings)
    for (const auto& [phase, s] : by_phase)
      if (phase != kCpuTiming && std::find(out.begin(), out.end(), phase) == out.end()) out.push_back(phase);
  return out;
}

Table compute_split(const ReportData& d) {
  const auto names = phases(d);
  Table t{"timings", "Compute split",
          "timings table: wall-clock seconds per run (mean over the group's runs that recorded timings), each "
          "phase's share of the total, and the run process's CPU seconds (mean over the runs that recorded the "
          "cpu timing; empty for runs made before it existed).",
          {"group", "runs"}, {}};
  for (const auto& p : names) t.columns.push_back(p + " (s)");
  t.columns.push_back("total (s)");
  for (const auto& p : names) t.columns.push_back(p + " %");
  t.columns.push_back("cpu (s)");
  for (const auto& [g, runs] : runs_by_group(d, "", false)) {
    std::vector<double> sum(names.size(), 0.0);
    int n = 0, n_cpu = 0;
    double cpu = 0.0;
    for (const auto* r : runs) {
      const auto it = d.timings.find(r->run_id);
      if (it == d.timings.end()) continue;
      ++n;
      if (const auto c = it->second.find(kCpuTiming); c != it->second.end()) cpu += c->second, ++n_cpu;
      for (size_t i = 0; i < names.size(); ++i)
        if (const auto p = it->second.find(names[i]); p != it->second.end()) sum[i] += p->second;
    }
    if (n == 0) continue;
    double total = 0;
    for (double& s : sum) total += (s /= n);
    std::vector<Cell> row{Cell::str(label(d, g)), Cell::num(n)};
    for (double s : sum) row.push_back(Cell::num(s, 3));
    row.push_back(Cell::num(total, 3));
    for (double s : sum) row.push_back(total > 0 ? Cell::pct(s / total, 1) : Cell::missing());
    row.push_back(n_cpu > 0 ? Cell::num(cpu / n_cpu, 3) : Cell::missing());
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

void add_runs_section(const ReportData& d, const Options&, Report& r) {
  Section sec{"runs", "Runs, configs and compute", {}};
  for (Table t : {run_list(d), config_differences(d), compute_split(d)}) {
    sec.body += html_table(t);
    r.tables.push_back(std::move(t));
  }
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
