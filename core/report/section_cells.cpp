// Section 6: one row per treatment and task, as the paper's table 2 reads, with what the paper's
// question needs beside kappa: the final success it cost (IQM over seeds with a bootstrap 95%
// interval), T_sig and how many seeds switched, delta against the matching baseline, and with
// --paper the paper's kappa and delta and a verdict; and one row per run (run_results) with the
// CPU and build it ran on, for anyone rerunning a cell.
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>
#include <siglab/report/stats.hpp>

#include <cmath>

namespace siglab::report {
namespace {

struct CellStats {
  size_t runs = 0, reached = 0, switched = 0;
  std::vector<double> final_success;  // per run with an eval round
  std::optional<double> kappa;        // mean env_steps of the runs that reached the threshold
  std::optional<double> t_sig;        // mean first switch timestep of the runs that switched
};

CellStats stats_of(const ReportData& d, const std::vector<const RunRecord*>& runs) {
  CellStats c;
  c.runs = runs.size();
  double kappa_sum = 0;
  for (const auto* r : runs) {
    if (const auto s = final_eval(d, *r, true)) c.final_success.push_back(*s);
    if (r->reached) ++c.reached, kappa_sum += static_cast<double>(r->env_steps);
    c.switched += r->switch_timestep.has_value();
  }
  if (c.reached > 0) c.kappa = kappa_sum / static_cast<double>(c.reached);
  c.t_sig = mean_switch_timestep(runs);
  return c;
}

// The baseline a treatment is measured against: same experiment, algorithm, MCAC option and task,
// no generator, no switch (as v_reduction_ratio pairs them).
GroupKey baseline_of(const GroupKey& g) {
  GroupKey b = g;
  b.generator = "none";
  b.switch_mode = "never";
  b.avm = -1;
  b.rim.clear();
  return b;
}

bool is_baseline(const GroupKey& g) { return g.generator == "none" && g.switch_mode == "never"; }

// The paper's table 2 rows are the full SIG: adaptive switch with AVM (any RIM: the paper's is l1,
// siglab's default levels; both are compared with it).
bool paper_comparable(const GroupKey& g) {
  return g.generator == "sig" && g.switch_mode == "adaptive" && g.avm != 0;
}

std::string pct_text(double ratio) { return fixed(100.0 * ratio, 2) + "%"; }

// The verdict on the paper's claim for this row: SIG cuts interaction (delta > 0) without costing
// success. The rules, in order, are in the table's caption.
std::string verdict(const CellStats& base, const CellStats& sig, const std::optional<Interval>& base_ci,
                    const std::optional<Interval>& sig_ci, const std::optional<double>& delta,
                    const PaperRow* paper, const std::string& env) {
  std::optional<std::optional<double>> paper_delta;
  if (paper)
    if (const auto it = paper->delta.find(env); it != paper->delta.end()) paper_delta = it->second;
  const std::string paper_text =
      !paper_delta ? "the paper gives no delta here" : *paper_delta ? "paper " + pct_text(**paper_delta) : "paper N/A";
  if (base.runs == 0) return "N/A: no finished baseline run";
  if (sig.runs == 0) return "N/A: no finished run";
  if (base.reached == 0)
    return std::string(paper_delta && !*paper_delta ? "agrees: " : "N/A: ") +
           "the baseline never reached the threshold (" + paper_text + ")";
  if (sig.reached == 0) return "disagrees: with SIG no seed reached the threshold (" + paper_text + ")";
  if (base_ci && sig_ci && sig_ci->hi < base_ci->point)
    return "disagrees: SIG costs final success (IQM " + fixed(sig_ci->point, 2) + " [" + fixed(sig_ci->lo, 2) + ", " +
           fixed(sig_ci->hi, 2) + "] vs " + fixed(base_ci->point, 2) + ")";
  if (sig.switched == 0) {
    const bool paper_zero = paper_delta && (!*paper_delta || std::abs(**paper_delta) < 1e-9);
    return std::string(paper_zero ? "agrees" : "disagrees") + ": SIG never switched, no reduction (" + paper_text + ")";
  }
  if (!delta) return "N/A: no delta";
  if (!paper_delta) return "no paper value: delta " + pct_text(*delta);
  if (!*paper_delta) return "N/A in the paper (its baseline failed); here delta " + pct_text(*delta);
  if (*delta > 0 && **paper_delta > 0) return "agrees: both reduce (" + pct_text(*delta) + " vs " + paper_text + ")";
  if (*delta <= 0 && **paper_delta <= 0) return "agrees: neither reduces (" + paper_text + ")";
  return "disagrees: delta " + pct_text(*delta) + " vs " + paper_text;
}

Table cells_table(const ReportData& d, const Options& o) {
  Table t{"cells", "Every treatment and task: success, kappa, T_sig and delta" + std::string(o.paper ? " beside the paper" : ""),
          "Finished runs. final success = success rate of a run's last evaluation round; IQM over seeds (scipy "
          "trim_mean 0.25; with 3 seeds the mean) with a bootstrap 95% interval (" +
              std::to_string(o.resamples) + " resamples, seed " + std::to_string(o.seed) +
              "). reached = seeds whose eval success reached the task's threshold. kappa = mean final env steps of "
              "those seeds (paper eq. 15-16). T_sig = mean first switch timestep of the seeds that switched. delta = "
              "(kappa0 - kappa1) / kappa0 against the baseline row (same algorithm, MCAC option and task, no generator, "
              "no switch), N/A unless both have a seed that reached the threshold (paper eq. 17)." +
              (o.paper ? " Paper: " + o.paper->source +
                             ". Verdict on the paper's claim (SIG cuts interaction without costing success), for the "
                             "full SIG rows (adaptive, with AVM; either RIM), in this order: N/A when the baseline "
                             "never reached the threshold (agrees when the paper's delta is N/A too); disagrees when "
                             "SIG's seeds never reached it, or when SIG's success interval lies wholly below the "
                             "baseline's IQM; when SIG never switched there is no reduction (agrees only with a paper "
                             "delta of 0 or N/A); otherwise agrees when our delta and the paper's have the same sign."
                       : std::string()),
          {"group", "task", "runs", "reached", "final success IQM", "CI low", "CI high", "kappa", "T_sig", "switched",
           "delta"},
          {}};
  if (o.paper) t.columns.insert(t.columns.end(), {"paper", "paper kappa", "paper delta", "verdict"});
  for (const auto& env : envs(d)) {
    const auto groups = runs_by_group(d, env, true);
    for (const auto& [g, runs] : groups) {
      const CellStats c = stats_of(d, runs);
      std::optional<Interval> ci;
      if (!c.final_success.empty()) ci = bootstrap_interval({c.final_success}, iqm, o.resamples, o.seed);
      std::optional<double> delta;
      CellStats base;
      std::optional<Interval> base_ci;
      if (!is_baseline(g)) {
        if (const auto it = groups.find(baseline_of(g)); it != groups.end()) {
          base = stats_of(d, it->second);
          if (!base.final_success.empty())
            base_ci = bootstrap_interval({base.final_success}, iqm, o.resamples, o.seed);
          if (base.kappa && c.kappa && *base.kappa > 0) delta = (*base.kappa - *c.kappa) / *base.kappa;
        }
      }
      std::vector<Cell> row{Cell::str(label(d, g)),
                            Cell::str(env),
                            Cell::num(double(c.runs)),
                            Cell::num(double(c.reached)),
                            ci ? Cell::num(ci->point, 2) : Cell::missing(),
                            ci ? Cell::num(ci->lo, 2) : Cell::missing(),
                            ci ? Cell::num(ci->hi, 2) : Cell::missing(),
                            Cell::opt(c.kappa),
                            Cell::opt(c.t_sig),
                            Cell::str(std::to_string(c.switched) + "/" + std::to_string(c.runs)),
                            delta ? Cell::pct(*delta) : Cell::missing()};
      if (o.paper) {
        const PaperRow* p = o.paper->find(g.algorithm, g.mcac);
        const bool base_row = is_baseline(g), sig_row = paper_comparable(g);
        row.push_back(Cell::str(p && (base_row || sig_row) ? p->label + (sig_row ? " + SIG" : "") : std::string()));
        const auto& kappas = base_row ? (p ? p->kappa0 : std::map<std::string, double>{})
                                      : (p ? p->kappa1 : std::map<std::string, double>{});
        const auto k = kappas.find(env);
        row.push_back(p && (base_row || sig_row) && k != kappas.end() ? Cell::num(k->second) : Cell::str(""));
        const auto pd = p && sig_row ? p->delta.find(env) : decltype(p->delta.end()){};
        // Blank where the paper has nothing to set beside the row; N/A where its value is N/A.
        if (p && sig_row && pd != p->delta.end()) row.push_back(pd->second ? Cell::pct(*pd->second) : Cell::missing());
        else row.push_back(Cell::str(""));
        row.push_back(Cell::str(sig_row ? verdict(base, c, base_ci, ci, delta, p, env) : std::string()));
      }
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

// A run's CPUs and builds, one entry per distinct start or resume, joined by " | ".
std::string joined(const std::vector<Platform>& ps, std::string Platform::*field) {
  std::string s;
  for (const auto& p : ps) s += (s.empty() ? "" : " | ") + p.*field;
  return s;
}

Table run_results(const ReportData& d) {
  Table t{"run_results", "Every run: its cell, result, and the CPU and build it ran on",
          "One row per run. final success = the last evaluation round's success rate; kappa = env steps at the end; "
          "T_sig = first switch timestep. cpu, compiler, build, flags and git_revision (the commit the executable was "
          "built from) come from the run's platform events (one per start or resume; ' | ' between parts that ran "
          "elsewhere or with another build); empty for runs recorded before siglab wrote them. "
          "With native = 1 (-march=native) the same seed gives the same numbers only on the same CPU model and build.",
          {"run_key", "run_id", "experiment", "group", "task", "seed", "status", "final success", "reached",
           "env steps to threshold", "T_sig", "kappa", "T_task", "cpu", "compiler", "build_type", "native",
           "march_native", "flags", "git_revision"},
          {}};
  for (const auto& r : d.runs) {
    const auto s = final_eval(d, r, true);
    std::string native;
    for (const auto& p : r.platforms) native += (native.empty() ? "" : " | ") + std::string(p.native ? "1" : "0");
    t.rows.push_back({Cell::str(r.run_key), Cell::num(double(r.run_id)), Cell::str(r.group.experiment),
                      Cell::str(label(d, r.group)), Cell::str(r.env), Cell::num(double(r.seed)), Cell::str(r.status),
                      s ? Cell::num(*s, 2) : Cell::missing(), Cell::num(r.reached ? 1 : 0),
                      r.steps_to_threshold ? Cell::num(double(*r.steps_to_threshold)) : Cell::missing(),
                      r.switch_timestep ? Cell::num(double(*r.switch_timestep)) : Cell::missing(),
                      Cell::num(double(r.env_steps)), Cell::num(double(r.total_timesteps)),
                      Cell::str(joined(r.platforms, &Platform::cpu)), Cell::str(joined(r.platforms, &Platform::compiler)),
                      Cell::str(joined(r.platforms, &Platform::build_type)), Cell::str(native),
                      Cell::str(joined(r.platforms, &Platform::march_native)),
                      Cell::str(joined(r.platforms, &Platform::flags)),
                      Cell::str(joined(r.platforms, &Platform::git_revision))});
  }
  return t;
}

}  // namespace

void add_cells_section(const ReportData& d, const Options& o, Report& r) {
  Section sec{"cells", "Cells: success, kappa, T_sig and delta per treatment and task", {}};
  for (Table t : {cells_table(d, o), run_results(d)}) {
    sec.body += html_table(t);
    r.tables.push_back(std::move(t));
  }
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
