// Section 2: SIG's switch inputs over time (paper figure 10): L_ssg with its running mean mu_t
// against eps, and sigma_t against tau (the switch needs mu_t < eps and sigma_t < tau, eq. 14).
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>
#include <siglab/report/svg.hpp>

namespace siglab::report {
namespace {

// The runs' series of one scalar key; runs without it contribute nothing.
std::vector<std::vector<Point>> scalar_series(const ReportData& d, const std::vector<const RunRecord*>& runs,
                                              const std::string& key) {
  std::vector<std::vector<Point>> out;
  for (const auto* r : runs) {
    const auto it = d.scalars.find(r->run_id);
    if (it == d.scalars.end()) continue;
    if (const auto k = it->second.find(key); k != it->second.end()) out.push_back(k->second);
  }
  return out;
}

bool has_losses(const ReportData& d, const std::vector<const RunRecord*>& runs) {
  for (const auto* r : runs)
    if (const auto it = d.scalars.find(r->run_id); it != d.scalars.end())
      if (it->second.count("L_ssg") || it->second.count("sigma_t")) return true;
  return false;
}

}  // namespace

void add_losses_section(const ReportData& d, const Options& o, Report& r) {
  Section sec{"losses", "SIG: L_ssg and sigma_t", {}};
  Table csv = curve_table("losses", "L_ssg, mu_t and sigma_t");
  int plot = 0;
  for (const auto& env : envs(d)) {
    for (const auto& [key, runs] : runs_by_group(d, env, false)) {
      if (!has_losses(d, runs)) continue;
      const std::string id = std::to_string(plot++);
      const std::string name = label(d, key);
      Plot loss{"lssg-" + id, env + " / " + name + ": L_ssg", "timestep", "loss", std::nullopt, 0.0};
      Plot sigma{"sigma-" + id, env + " / " + name + ": sigma_t", "timestep", "std of L_ssg", std::nullopt, 0.0};
      const auto l = aggregate(scalar_series(d, runs, "L_ssg"), o.smooth);
      const auto mu = aggregate(scalar_series(d, runs, "mu_t"), 0.0);
      const auto sd = aggregate(scalar_series(d, runs, "sigma_t"), 0.0);
      loss.lines.push_back({.label = "L_ssg (n=" + std::to_string(runs.size()) + ")", .color = palette(0),
                            .x = l.t, .y = l.mean, .lo = l.lo, .hi = l.hi});
      if (!mu.t.empty())
        loss.lines.push_back(
            {.label = "mu_t (running mean)", .color = palette(4), .x = mu.t, .y = mu.mean, .dashed = true});
      sigma.lines.push_back(
          {.label = "sigma_t", .color = palette(2), .x = sd.t, .y = sd.mean, .lo = sd.lo, .hi = sd.hi});
      if (const auto eps = generator_option(runs, "eps"))
        loss.hlines.push_back({*eps, "#c00", "eps = " + fixed(*eps, 3)});
      if (const auto tau = generator_option(runs, "tau"))
        sigma.hlines.push_back({*tau, "#c00", "tau = " + fixed(*tau, 3)});
      if (const auto sw = mean_switch_timestep(runs))
        for (Plot* p : {&loss, &sigma}) p->vlines.push_back({*sw, "#555", "switch"});
      append_curve_rows(csv, env, name, "L_ssg", l);
      append_curve_rows(csv, env, name, "mu_t", mu);
      append_curve_rows(csv, env, name, "sigma_t", sd);
      sec.body += "<h3>" + escape(env) + " / " + escape(name) + "</h3>\n<div class=\"figs\">\n" + figure(r, loss, 600, 340, "lssg-" + env + "-" + name) +
                  figure(r, sigma, 600, 340, "sigma-" + env + "-" + name) + "</div>\n";
    }
  }
  if (plot == 0) {
    sec.body = "<p class=\"empty\">No run in this report logged L_ssg or sigma_t (the SIG generator logs them).</p>\n";
  } else {
    sec.body = "<p>Mean &plusmn; standard error over the group's runs (all statuses) of the log-period means. "
               "Smoothing of L_ssg: " + smoothing_text(o) + "; mu_t and sigma_t are shown as logged. The red lines "
               "are the switch thresholds from the runs' generator config (<code>generator.config.eps</code>, "
               "<code>.tau</code>), drawn when present.</p>\n" + sec.body;
  }
  r.tables.push_back(std::move(csv));
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
