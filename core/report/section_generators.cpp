// Section 7: generators head to head. For every task whose finished runs used more than one
// generator (counting none), evaluation success against real env steps and against the seconds
// the runs spent in their timed phases (timings: env, generator training, imagination, policy
// updates, evaluation). A generator that does more work per env step (MBPO: a retrained ensemble,
// 100k rollouts, 20 updates) can win on the first axis and lose on the second.
#include <siglab/report/curves.hpp>
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>
#include <siglab/report/stats.hpp>
#include <siglab/report/svg.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <utility>

namespace siglab::report {
namespace {

constexpr int kWidth = 600, kHeight = 340;

// Seconds a run had spent in its timed phases by timestep t: the cumulative total of the last
// log period that ended at or before t (NaN when none had).
double seconds_at(const std::vector<Point>& cumulative, int64_t t) {
  double s = std::numeric_limits<double>::quiet_NaN();
  for (const Point& p : cumulative) {
    if (p.timestep > t) break;
    s = p.value;
  }
  return s;
}

// The aggregated mean at timestep t (NaN where no run had a finite value there).
double mean_at(const SeriesStats& s, double t) {
  for (size_t j = 0; j < s.t.size(); ++j)
    if (s.t[j] == t) return s.mean[j];
  return std::numeric_limits<double>::quiet_NaN();
}

constexpr size_t kLastRounds = 5;  // the summary's "last rounds" mean

// One run within the budget: its last evaluation, the mean of its last rounds, and where its
// success first reached the task's threshold.
struct BudgetRun {
  double final_success = 0, last_mean = 0, env_steps = 0, seconds = 0;
  std::optional<double> reach_steps, reach_seconds;
};

BudgetRun within_budget(const std::vector<EvalRound>& evals, const std::vector<Point>* timed, double threshold,
                        std::optional<int64_t> budget) {
  BudgetRun b;
  std::vector<double> kept;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const EvalRound& e : evals) {
    if (budget && e.env_steps > *budget) break;
    kept.push_back(e.success_rate);
    b.env_steps = double(e.env_steps);
    b.seconds = timed ? seconds_at(*timed, e.timestep) : nan;
    if (!b.reach_steps && e.success_rate >= threshold) {
      b.reach_steps = double(e.env_steps);
      b.reach_seconds = b.seconds;
    }
  }
  if (kept.empty()) return {nan, nan, nan, nan, {}, {}};
  b.final_success = kept.back();
  const size_t from = kept.size() > kLastRounds ? kept.size() - kLastRounds : 0;
  double sum = 0;
  for (size_t i = from; i < kept.size(); ++i) sum += kept[i];
  b.last_mean = sum / double(kept.size() - from);
  return b;
}

}  // namespace

void add_generators_section(const ReportData& d, const Options& o, Report& r) {
  Section sec{"generators", "Generators head to head", {}};
  Table csv{"generators", "Generators head to head",
            "per evaluation timestep: mean over the group's finished runs of env steps, timed seconds and success",
            {"env", "group", "timestep", "n", "env_steps", "seconds", "success_mean", "success_stderr"},
            {}};
  Table summary{"generators_summary", "Generators head to head: each group at the end of its budget",
                "Per group, means over its finished runs: the success of the last evaluation round (with its standard "
                "error over runs) and the mean of the last " + std::to_string(kLastRounds) +
                    " rounds, within --budget where given; the env steps and seconds at that round (CPU seconds where "
                    "recorded, as in the figures); reached = runs whose eval success reached the task's threshold, "
                    "and the mean env steps and seconds at which they first did (N/A when none did).",
                {"env", "group", "n", "final success", "stderr", "last rounds", "env steps", "seconds", "reached",
                 "env steps to threshold", "seconds to threshold"},
                {}};
  sec.body += "<p>Tasks whose finished runs used more than one generator (or none beside one). Left: evaluation "
              "success against real env steps; right: against seconds from the <code>timings</code> table: the "
              "run process's CPU seconds where it recorded them (timing <code>cpu</code>), else the wall seconds "
              "of its timed phases (one thread per run: CPU seconds only on a machine that was not "
              "oversubscribed; the legend says which). Each point is at the mean over seeds of both coordinates "
              "at one evaluation timestep. "
              "Smoothing: " + smoothing_text(o) + "." +
              (o.budget ? " Evaluations up to " + std::to_string(*o.budget) + " env steps (<code>--budget</code>)." : "") +
              "</p>\n";
  int plot = 0;
  for (const auto& env : envs(d)) {
    const auto groups = runs_by_group(d, env, true);
    std::set<std::string> generators;
    for (const auto& [key, runs] : groups) generators.insert(key.generator);
    if (generators.size() < 2) continue;
    const std::string id = std::to_string(plot++);
    Plot by_steps{"h2h-steps-" + id, env + ": success against env steps", "env steps", "success rate", {{-0.02, 1.02}}, 0.0};
    Plot by_seconds{"h2h-seconds-" + id, env + ": success against seconds", "seconds (CPU, or timed wall)",
                    "success rate", {{-0.02, 1.02}}, 0.0};
    size_t color = 0;
    for (const auto& [key, runs] : groups) {
      const char* c = palette(color++);
      const std::string name = label(d, key);
      std::vector<std::vector<Point>> success, steps, seconds;
      for (const auto* run : runs) {
        auto& su = success.emplace_back();
        auto& st = steps.emplace_back();
        auto& se = seconds.emplace_back();
        const auto ev = d.evals.find(run->run_id);
        if (ev == d.evals.end()) continue;
        const auto ts = d.timed_seconds.find(run->run_id);
        for (const EvalRound& e : ev->second) {
          if (o.budget && e.env_steps > *o.budget) break;
          su.push_back({e.timestep, e.success_rate});
          st.push_back({e.timestep, double(e.env_steps)});
          se.push_back({e.timestep, ts == d.timed_seconds.end() ? std::numeric_limits<double>::quiet_NaN()
                                                                 : seconds_at(ts->second, e.timestep)});
        }
      }
      const SeriesStats s = aggregate(success, o.smooth), k = aggregate(steps, 0.0), sec_s = aggregate(seconds, 0.0);
      {
        std::vector<double> final_success, last, env_steps, secs, reach_steps, reach_secs;
        for (const auto* run : runs) {
          const auto ev = d.evals.find(run->run_id);
          if (ev == d.evals.end()) continue;
          const auto ts = d.timed_seconds.find(run->run_id);
          const BudgetRun b =
              within_budget(ev->second, ts == d.timed_seconds.end() ? nullptr : &ts->second, run->threshold, o.budget);
          if (!std::isfinite(b.final_success)) continue;  // no evaluation within the budget
          final_success.push_back(b.final_success);
          last.push_back(b.last_mean);
          env_steps.push_back(b.env_steps);
          secs.push_back(b.seconds);
          if (b.reach_steps) reach_steps.push_back(*b.reach_steps), reach_secs.push_back(*b.reach_seconds);
        }
        const auto opt = [](double x, int digits) { return std::isfinite(x) ? Cell::num(x, digits) : Cell::missing(); };
        const auto mean_of = [&](const std::vector<double>& v, int digits) { return opt(mean(v), digits); };
        summary.rows.push_back({Cell::str(env), Cell::str(name), Cell::num(double(runs.size())),
                                mean_of(final_success, 2), opt(stderr_of_mean(final_success), 2), mean_of(last, 2),
                                mean_of(env_steps, 0), mean_of(secs, 1),
                                Cell::num(double(reach_steps.size())), mean_of(reach_steps, 0), mean_of(reach_secs, 1)});
      }
      size_t with_cpu = 0;
      for (const auto* run : runs) with_cpu += d.cpu_timed.count(run->run_id);
      const char* clock = with_cpu == runs.size() ? "CPU" : with_cpu == 0 ? "wall" : "CPU and wall";
      const std::string legend = name + " (n=" + std::to_string(runs.size()) + ", " + clock + ")";
      // Points whose x is unknown (seconds before the first log period ended) are left out.
      Line ls{.label = legend, .color = c}, lt{.label = legend, .color = c};
      for (size_t i = 0; i < s.t.size(); ++i) {
        const double x_steps = mean_at(k, s.t[i]), x_seconds = mean_at(sec_s, s.t[i]);
        csv.rows.push_back({Cell::str(env), Cell::str(name), Cell::num(s.t[i]), Cell::num(s.n[i]), Cell::num(x_steps, 1),
                            Cell::num(x_seconds, 2), Cell::num(s.mean[i], 4), Cell::num(s.se[i], 4)});
        for (auto [line, x] : {std::pair{&ls, x_steps}, std::pair{&lt, x_seconds}}) {
          if (!std::isfinite(x)) continue;
          line->x.push_back(x);
          line->y.push_back(s.mean[i]);
          line->lo.push_back(s.lo[i]);
          line->hi.push_back(s.hi[i]);
        }
      }
      by_steps.lines.push_back(std::move(ls));
      by_seconds.lines.push_back(std::move(lt));
    }
    sec.body += "<h3>" + escape(env) + "</h3>\n<div class=\"figs\">\n" +
                figure(r, by_steps, kWidth, kHeight, "h2h-steps-" + env) +
                figure(r, by_seconds, kWidth, kHeight, "h2h-seconds-" + env) + "</div>\n";
  }
  if (plot == 0) sec.body += "<p class=\"empty\">No task has finished runs with more than one generator.</p>\n";
  else sec.body += html_table(summary);
  r.tables.push_back(std::move(summary));
  r.tables.push_back(std::move(csv));
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
