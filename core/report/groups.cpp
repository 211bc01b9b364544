#include <siglab/report/groups.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace siglab::report {

std::vector<std::string> envs(const ReportData& d) {
  std::set<std::string> s;
  for (const auto& r : d.runs) s.insert(r.env);
  return {s.begin(), s.end()};
}

RunsByGroup runs_by_group(const ReportData& d, const std::string& env, bool finished_only) {
  RunsByGroup g;
  for (const auto& r : d.runs)
    if ((env.empty() || r.env == env) && (!finished_only || r.finished())) g[r.group].push_back(&r);
  return g;
}

std::string label(const ReportData& d, const GroupKey& g) { return g.label(d.experiments.size() > 1); }

std::optional<double> final_eval(const ReportData& d, const RunRecord& r, bool success) {
  const auto it = d.evals.find(r.run_id);
  if (it == d.evals.end() || it->second.empty()) return std::nullopt;
  const double v = success ? it->second.back().success_rate : it->second.back().mean_return;
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<double> mean_switch_timestep(const std::vector<const RunRecord*>& runs) {
  double sum = 0;
  int n = 0;
  for (const auto* r : runs)
    if (r->switch_timestep) sum += static_cast<double>(*r->switch_timestep), ++n;
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::optional<double> generator_option(const std::vector<const RunRecord*>& runs, const std::string& key) {
  const auto ptr = nlohmann::json::json_pointer("/generator/config/" + key);
  for (const auto* r : runs) {
    const auto j = nlohmann::json::parse(r->config_json, nullptr, false);
    if (!j.is_discarded() && j.contains(ptr) && j.at(ptr).is_number()) return j.at(ptr).get<double>();
  }
  return std::nullopt;
}

}  // namespace siglab::report
