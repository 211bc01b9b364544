// Section 1: evaluation success and return per task and group, and the real-interaction steps.
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>
#include <siglab/report/svg.hpp>

#include <cmath>
#include <limits>

namespace siglab::report {
namespace {

using Getter = double (*)(const EvalRound&);

// Three plots side by side in the page's 1240 px.
constexpr int kWidth = 398, kHeight = 300;

std::vector<std::vector<Point>> eval_series(const ReportData& d, const std::vector<const RunRecord*>& runs,
                                            Getter get) {
  std::vector<std::vector<Point>> out;
  for (const auto* r : runs) {
    auto& s = out.emplace_back();
    if (auto it = d.evals.find(r->run_id); it != d.evals.end())
      for (const auto& e : it->second) s.push_back({e.timestep, get(e)});
  }
  return out;
}

Line to_line(const std::string& label, const char* color, const SeriesStats& s, std::optional<double> dotted_from) {
  Line l{.label = label, .color = color, .x = s.t, .y = s.mean, .lo = s.lo, .hi = s.hi};
  if (dotted_from) l.dotted_from = *dotted_from;
  return l;
}

}  // namespace

// A plot whose data held NaN or +-Inf says how many points it left out, instead of drawing a
// line that silently stops (or, before they were skipped, no line at all).
static void note_not_finite(Plot& p, int64_t count) {
  if (count == 0) return;
  static const std::string kTail = " points not finite (NaN or +-Inf): not drawn";
  int64_t before = 0;
  if (!p.note.empty()) before = std::stoll(p.note);
  p.note = std::to_string(before + count) + kTail;
}

std::string smoothing_text(const Options& o) {
  if (o.smooth <= 0) return "none";
  return "debiased exponential moving average, weight " + fixed(o.smooth, 3) + ", applied to each run before averaging";
}

Table curve_table(std::string id, std::string title) {
  return {std::move(id), std::move(title), "long format; mean and standard error over runs at each timestep",
          {"env", "group", "metric", "timestep", "n", "mean", "stderr"}, {}};
}

void append_curve_rows(Table& t, const std::string& env, const std::string& group, const std::string& metric,
                       const SeriesStats& s) {
  for (size_t i = 0; i < s.t.size(); ++i)
    t.rows.push_back({Cell::str(env), Cell::str(group), Cell::str(metric), Cell::num(s.t[i]), Cell::num(s.n[i]),
                      Cell::num(s.mean[i], 4), Cell::num(s.se[i], 4)});
}

void add_curves_section(const ReportData& d, const Options& o, Report& r) {
  Section sec{"curves", "Evaluation curves", {}};
  Table csv = curve_table("curves", "Evaluation curves");
  sec.body += "<p>Mean &plusmn; standard error over seeds (shaded) at each evaluation timestep, finished runs "
              "only (the rule of <code>v_curve</code>). Smoothing: " + smoothing_text(o) +
              ". A dashed vertical line marks a group's switch (mean first <code>switch</code> event); after it "
              "the curve is dotted, because the agent then steps the real environment only a fraction "
              "f_less of the timesteps. The third plot shows those real-interaction steps (kappa).</p>\n";
  int plot = 0;
  for (const auto& env : envs(d)) {
    const auto groups = runs_by_group(d, env, true);
    if (groups.empty()) continue;
    const std::string id = std::to_string(plot++);
    Plot success{"success-" + id, env + ": evaluation success rate", "timestep", "success rate", {{-0.02, 1.02}}, 0.0};
    Plot ret{"return-" + id, env + ": evaluation return", "timestep", "mean return", std::nullopt, 0.0};
    Plot steps{"steps-" + id, env + ": real-environment interaction", "timestep", "env steps (kappa)",
               std::nullopt, 0.0};
    size_t color = 0;
    for (const auto& [key, runs] : groups) {
      const char* c = palette(color++);
      const std::string name = label(d, key);
      const std::string legend = name + " (n=" + std::to_string(runs.size()) + ")";
      const auto sw = mean_switch_timestep(runs);
      const auto s = aggregate(eval_series(d, runs, [](const EvalRound& e) { return e.success_rate; }), o.smooth);
      const auto m = aggregate(eval_series(d, runs, [](const EvalRound& e) { return e.mean_return; }), o.smooth);
      const auto k = aggregate(
          eval_series(d, runs, [](const EvalRound& e) { return static_cast<double>(e.env_steps); }), 0.0);
      note_not_finite(success, s.not_finite);
      note_not_finite(ret, m.not_finite);
      success.lines.push_back(to_line(legend, c, s, sw));
      ret.lines.push_back(to_line(legend, c, m, sw));
      steps.lines.push_back(to_line(legend, c, k, std::nullopt));
      if (sw)
        for (Plot* p : {&success, &ret, &steps}) p->vlines.push_back({*sw, c, "switch"});
      append_curve_rows(csv, env, name, "success_rate", s);
      append_curve_rows(csv, env, name, "mean_return", m);
      append_curve_rows(csv, env, name, "env_steps", k);
    }
    sec.body += "<h3>" + escape(env) + "</h3>\n<div class=\"figs\">\n" + figure(r, success, kWidth, kHeight, "success-" + env) +
                figure(r, ret, kWidth, kHeight, "return-" + env) + figure(r, steps, kWidth, kHeight, "steps-" + env) +
                "</div>\n";
  }
  if (plot == 0) sec.body += "<p class=\"empty\">No finished run has evaluation episodes.</p>\n";
  r.tables.push_back(std::move(csv));
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
