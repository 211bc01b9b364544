// Section 4: aggregates across tasks (rliable, Agarwal et al. 2021): the interquartile mean with a
// stratified-bootstrap 95% interval, and performance profiles with bootstrap bands.
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>
#include <siglab/report/stats.hpp>
#include <siglab/report/svg.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace siglab::report {
namespace {

struct Score {
  const char* id;     // table / plot id
  const char* title;
  const char* rule;
};
constexpr Score kSuccess{"success", "final success rate", "success rate of the run's last evaluation round"};
constexpr Score kReturn{"return", "final return (normalised)",
                        "mean return of the last evaluation round, min-max normalised per task over the runs "
                        "in this report (0 = worst, 1 = best run; 0.5 on a task where all runs tie)"};

// Per group, per env (the strata): the final eval value of each finished run.
using Scores = std::map<GroupKey, std::map<std::string, std::vector<double>>>;

Scores final_scores(const ReportData& d, bool success) {
  Scores s;
  for (const auto& r : d.runs) {
    if (!r.finished()) continue;
    if (const auto v = final_eval(d, r, success)) s[r.group][r.env].push_back(*v);
  }
  return s;
}

// Returns need a common scale before they can be pooled across tasks.
void normalise_per_env(Scores& s) {
  std::map<std::string, std::pair<double, double>> range;
  for (const auto& [g, by_env] : s)
    for (const auto& [env, v] : by_env) {
      auto [it, fresh] = range.try_emplace(env, v.front(), v.front());
      auto& [lo, hi] = it->second;
      for (double x : v) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  for (auto& [g, by_env] : s)
    for (auto& [env, v] : by_env) {
      const auto [lo, hi] = range[env];
      for (double& x : v) x = hi > lo ? (x - lo) / (hi - lo) : 0.5;
    }
}

Strata strata_of(const std::map<std::string, std::vector<double>>& by_env) {
  Strata st;
  for (const auto& [env, v] : by_env) st.push_back(v);
  return st;
}

void add_score(const ReportData& d, const Options& o, const Score& score, Scores scores, Report& r,
               std::string& tables_html, std::string& plots_html) {
  Table t{"iqm_" + std::string(score.id), std::string("IQM of the ") + score.title,
          std::string(score.rule) + "; IQM = mean of the middle 50% of runs pooled over tasks (scipy trim_mean "
          "0.25); 95% percentile interval of " + std::to_string(o.resamples) +
          " stratified bootstrap replicates (runs resampled within each task), seed " + std::to_string(o.seed) + ".",
          {"group", "tasks", "runs", "IQM", "CI low", "CI high", "mean"}, {}};
  Plot profile{"profile-" + std::string(score.id), std::string("Performance profile: ") + score.title,
               "tau", "fraction of runs with score >= tau", {{-0.02, 1.02}}, std::nullopt};
  // A profile is a step function: fine steps keep the drawn line close to it.
  std::vector<double> taus;
  for (int i = 0; i <= 100; ++i) taus.push_back(i / 100.0);
  size_t color = 0;
  for (const auto& [g, by_env] : scores) {
    const Strata st = strata_of(by_env);
    const auto all = flatten(st);
    const Interval ci = bootstrap_interval(st, iqm, o.resamples, o.seed);
    t.rows.push_back({Cell::str(label(d, g)), Cell::num(static_cast<double>(st.size())),
                      Cell::num(static_cast<double>(all.size())), Cell::num(ci.point, 3), Cell::num(ci.lo, 3),
                      Cell::num(ci.hi, 3), Cell::num(mean(all), 3)});
    const auto band = performance_profile_band(st, taus, o.resamples, o.seed);
    Line l{.label = label(d, g), .color = palette(color++), .x = taus};
    for (const auto& b : band) l.y.push_back(b.point), l.lo.push_back(b.lo), l.hi.push_back(b.hi);
    profile.lines.push_back(std::move(l));
  }
  tables_html += html_table(t);
  plots_html += figure(r, profile, 600, 340, profile.id);
  r.tables.push_back(std::move(t));
}

}  // namespace

void add_aggregate_section(const ReportData& d, const Options& o, Report& r) {
  Section sec{"aggregate", "Aggregate scores across tasks", {}};
  const Scores success = final_scores(d, true);
  if (success.empty()) {
    sec.body = "<p class=\"empty\">No finished run has an evaluation round.</p>\n";
    r.sections.push_back(std::move(sec));
    return;
  }
  Scores returns = final_scores(d, false);
  normalise_per_env(returns);
  std::string tables, plots;
  add_score(d, o, kSuccess, success, r, tables, plots);
  add_score(d, o, kReturn, returns, r, tables, plots);
  sec.body = "<p>Interquartile mean (IQM) and performance profiles after Agarwal et al. 2021 (rliable), computed "
             "by siglab. Bands in the profiles are 95% stratified-bootstrap intervals. A group is pooled over the "
             "tasks it ran; compare groups over the same task set.</p>\n" +
             tables + "<div class=\"figs\">\n" + plots + "</div>\n";
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
