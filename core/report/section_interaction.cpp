// Section 3: the paper's table 2 (env interaction steps kappa with and without SIG, and delta,
// eqs. 15-17) from v_reduction_ratio, the fixed-vs-adaptive switch ablation from
// v_switch_ablation, and the with/without-AVM ablation (the AVM flag lives in config_json).
#include <siglab/report/groups.hpp>
#include <siglab/report/sections.hpp>

#include <map>
#include <set>
#include <tuple>

namespace siglab::report {
namespace {

// Paper layout: a column per task; per algorithm a row of k0, then per treatment a row of k1 and
// a row of delta. N/A where the view gives NULL (a side that never reached the threshold).
Table table2(const ReportData& d, const std::string& experiment) {
  std::set<std::string> env_set;
  for (const auto& row : d.reduction)
    if (row.experiment == experiment) env_set.insert(row.env);
  const std::vector<std::string> env_list(env_set.begin(), env_set.end());
  Table t{"table2" + (d.experiments.size() > 1 ? "_" + experiment : std::string()),
          "Env interaction steps (paper table 2)" + (d.experiments.size() > 1 ? ": " + experiment : std::string()),
          "kappa = mean final env_steps of the finished runs that reached the success threshold; "
          "delta = (k0 - k1) / k0; N/A when a side has no such run (v_reduction_ratio).",
          {"algorithm"}, {}};
  for (const auto& e : env_list) t.columns.push_back(e);

  // (algorithm, MCAC option) -> env -> k0, and treatment group (in legend order) -> env -> row.
  // SAC and SAC + MCAC ("SM") are separate baselines, as the view keeps them.
  std::map<std::pair<std::string, int>, std::map<std::string, std::optional<double>>> k0;
  std::map<GroupKey, std::map<std::string, const ReductionRow*>> treated;
  for (const auto& row : d.reduction) {
    if (row.experiment != experiment) continue;
    k0[{row.algorithm, row.mcac}][row.env] = row.k0;
    GroupKey g;
    g.experiment = experiment;
    g.algorithm = row.algorithm;
    g.generator = row.generator;
    g.switch_mode = row.switch_mode;
    g.avm = row.avm;
    g.mcac = row.mcac;
    treated[g][row.env] = &row;
  }
  for (const auto& [base_key, by_env] : k0) {
    GroupKey base_group;
    base_group.experiment = experiment;
    base_group.algorithm = base_key.first;
    base_group.generator = "none";
    base_group.switch_mode = "never";
    base_group.mcac = base_key.second;
    std::vector<Cell> base{Cell::str(base_group.label(false))};
    for (const auto& e : env_list) base.push_back(by_env.count(e) ? Cell::opt(by_env.at(e)) : Cell::missing());
    t.rows.push_back(std::move(base));
    for (const auto& [g, rows] : treated) {
      if (g.algorithm != base_key.first || g.mcac != base_key.second) continue;
      std::vector<Cell> k1{Cell::str(g.label(false))}, delta{Cell::str("delta")};
      for (const auto& e : env_list) {
        const auto it = rows.find(e);
        k1.push_back(it != rows.end() ? Cell::opt(it->second->k1) : Cell::missing());
        delta.push_back(it != rows.end() && it->second->delta ? Cell::pct(*it->second->delta) : Cell::missing());
      }
      t.rows.push_back(std::move(k1));
      t.rows.push_back(std::move(delta));
    }
  }
  return t;
}

Table reduction_long(const ReportData& d) {
  Table t{"reduction_ratio", "Reduction ratio, every treatment",
          "v_reduction_ratio as stored; n*_success = finished runs that reached the threshold.",
          {"experiment", "algorithm", "env", "generator", "switch_mode", "mcac", "avm", "k0", "k1", "delta", "n0",
           "n0_success", "n1", "n1_success", "env_steps_to_threshold0", "env_steps_to_threshold1"},
          {}};
  for (const auto& r : d.reduction)
    t.rows.push_back({Cell::str(r.experiment), Cell::str(r.algorithm), Cell::str(r.env), Cell::str(r.generator),
                      Cell::str(r.switch_mode), r.mcac < 0 ? Cell::missing() : Cell::num(r.mcac), r.avm < 0 ? Cell::missing() : Cell::num(r.avm),
                      Cell::opt(r.k0, 1), Cell::opt(r.k1, 1),
                      r.delta ? Cell::pct(*r.delta) : Cell::missing(), Cell::num(r.n0), Cell::num(r.n0_success),
                      Cell::num(r.n1), Cell::num(r.n1_success), Cell::opt(r.steps_to_threshold0, 1),
                      Cell::opt(r.steps_to_threshold1, 1)});
  return t;
}

Table switch_ablation(const ReportData& d) {
  Table t{"switch_ablation", "Fixed vs adaptive switch",
          "v_switch_ablation: finished runs; switch = first switch event; success = fraction that reached the "
          "threshold; steps to threshold = env_steps at the first eval round that reached it.",
          {"experiment", "algorithm", "env", "generator", "mcac", "avm"}, {}};
  for (const char* side : {"fixed", "adaptive"})
    for (const char* c : {"n", "switch timestep", "env steps", "success", "env steps to threshold", "no switch"})
      t.columns.push_back(std::string(side) + " " + c);
  for (const auto& r : d.switch_ablation) {
    std::vector<Cell> row{Cell::str(r.experiment), Cell::str(r.algorithm), Cell::str(r.env), Cell::str(r.generator),
                          r.mcac < 0 ? Cell::missing() : Cell::num(r.mcac), r.avm < 0 ? Cell::missing() : Cell::num(r.avm)};
    for (const AblationSide* s : {&r.fixed, &r.adaptive}) {
      row.push_back(Cell::num(s->n));
      row.push_back(Cell::opt(s->switch_timestep, 1));
      row.push_back(Cell::opt(s->env_steps, 1));
      row.push_back(s->success_rate ? Cell::pct(*s->success_rate, 1) : Cell::missing());
      row.push_back(Cell::opt(s->env_steps_to_threshold, 1));
      row.push_back(Cell::num(s->no_switch));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// With vs without AVM: the views do not know the flag, so this groups runs directly, with the
// rules of v_reduction_ratio (finished runs; kappa over those that reached the threshold).
Table avm_ablation(const ReportData& d) {
  Table t{"avm_ablation", "With vs without AVM",
          "finished generator runs grouped by generator.config.avm (or .use_avm, the SIG plugin's name; not set = "
          "the generator's default); "
          "kappa = mean final env_steps of the runs that reached the threshold. Read it with the switch "
          "timestep: without AVM, L_A leaves L_ssg while eps and tau stay, so that side switches earlier "
          "for a mechanical reason.",
          {"experiment", "algorithm", "env", "generator", "switch_mode", "AVM", "n", "n_success", "kappa",
           "env steps to threshold", "switch timestep"},
          {}};
  // Ordered as the table reads: the cell (experiment, algorithm, env, generator, switch), then AVM.
  using Cell6 = std::tuple<std::string, std::string, std::string, std::string, std::string, int>;
  std::map<Cell6, std::vector<const RunRecord*>> cells;
  for (const auto& r : d.runs)
    if (r.finished() && r.group.generator != "none")
      cells[{r.group.experiment, r.group.algorithm, r.env, r.group.generator, r.group.switch_mode, r.group.avm}]
          .push_back(&r);
  for (const auto& [key, runs] : cells) {
    const GroupKey& g = runs.front()->group;
    const std::string& env = runs.front()->env;
    double kappa = 0, steps = 0;
    int n_success = 0;
    for (const auto* r : runs)
      if (r->reached) {
        kappa += static_cast<double>(r->env_steps);
        steps += static_cast<double>(*r->steps_to_threshold);
        ++n_success;
      }
    const auto sw = mean_switch_timestep(runs);
    t.rows.push_back({Cell::str(g.experiment), Cell::str(g.algorithm), Cell::str(env), Cell::str(g.generator),
                      Cell::str(g.switch_mode), Cell::str(g.avm == 1 ? "with" : g.avm == 0 ? "without" : "not set"),
                      Cell::num(static_cast<double>(runs.size())), Cell::num(n_success),
                      n_success ? Cell::num(kappa / n_success, 1) : Cell::missing(),
                      n_success ? Cell::num(steps / n_success, 1) : Cell::missing(), Cell::opt(sw, 1)});
  }
  return t;
}

}  // namespace

void add_interaction_section(const ReportData& d, const Options&, Report& r) {
  Section sec{"interaction", "Interaction steps and ablations", {}};
  if (d.reduction.empty())
    sec.body += "<p class=\"empty\">No treatment group (a generator or a switch) with a matching baseline "
                "(generator none, switch never) in this report, so table 2 is empty.</p>\n";
  for (const auto& experiment : d.experiments) {
    Table t = table2(d, experiment);
    if (t.rows.empty()) continue;
    sec.body += html_table(t);
    r.tables.push_back(std::move(t));
  }
  for (Table t : {reduction_long(d), switch_ablation(d), avm_ablation(d)}) {
    sec.body += html_table(t);
    r.tables.push_back(std::move(t));
  }
  r.sections.push_back(std::move(sec));
}

}  // namespace siglab::report
