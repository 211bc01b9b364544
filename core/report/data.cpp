#include <siglab/report/data.hpp>

#include <siglab/db/sqlite_stmt.hpp>

#include <nlohmann/json.hpp>

#include <limits>
#include <string_view>
#include <set>
#include <tuple>

namespace siglab::report {
namespace {

using db::detail::Stmt;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every query takes the experiment filter as ?1 (NULL = all experiments).
Stmt prepare(const db::Database& db, const std::string& sql, const std::optional<std::string>& experiment) {
  Stmt s(db.handle(), db.path(), sql);
  if (experiment) s.bind(1, std::string_view(*experiment));
  else s.bind_null(1);
  return s;
}

std::optional<double> opt_double(const Stmt& s, int i) {
  if (s.column_is_null(i)) return std::nullopt;
  return s.column_double(i);
}
std::optional<int64_t> opt_int(const Stmt& s, int i) {
  if (s.column_is_null(i)) return std::nullopt;
  return s.column_int64(i);
}
double real_or_nan(const Stmt& s, int i) { return s.column_is_null(i) ? kNaN : s.column_double(i); }

// The AVM flag (kAvmOptions) as 1/0, -1 when the config does not say (no generator, or no such option).
int avm_flag(const std::string& config_json) {
  const auto j = nlohmann::json::parse(config_json, nullptr, false);
  if (j.is_discarded()) return -1;
  for (const auto& option : kAvmOptions) {
    const auto ptr = nlohmann::json::json_pointer(option);
    if (!j.contains(ptr)) continue;
    const auto& v = j.at(ptr);
    if (v.is_boolean()) return v.get<bool>() ? 1 : 0;
    if (v.is_number()) return v.get<double>() != 0.0 ? 1 : 0;
  }
  return -1;
}

// A read transaction, so that every query sees the same snapshot while runs keep writing.
class ReadSnapshot {
 public:
  explicit ReadSnapshot(const db::Database& db) : db_(db) { db::detail::exec(db.handle(), db.path(), "BEGIN"); }
  ~ReadSnapshot() {
    try {
      db::detail::exec(db_.handle(), db_.path(), "COMMIT");
    } catch (...) {  // nothing was written; a failed COMMIT of a read cannot lose data
    }
  }
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  const db::Database& db_;
};

void load_runs(const db::Database& db, ReportData& d) {
  auto s = prepare(db, R"(
    SELECT rs.run_id, rs.experiment, rs.algorithm, rs.env, rs.generator, rs.switch_mode, rs.seed,
           rs.status, rs.stored_status, rs.heartbeat_age_s, COALESCE(rs.failure_reason, ''),
           rs.env_steps, rs.total_timesteps, r.config_json, es.switch_timestep, es.switch_env_steps,
           st.threshold, st.reached, st.env_steps
    FROM run_status rs JOIN runs r ON r.run_id = rs.run_id
    JOIN v_env_steps es ON es.run_id = rs.run_id
    JOIN v_steps_to_threshold st ON st.run_id = rs.run_id
    WHERE ?1 IS NULL OR rs.experiment = ?1 ORDER BY rs.run_id)", d.experiment);
  std::set<std::string> experiments;
  while (s.step()) {
    RunRecord r;
    r.run_id = s.column_int64(0);
    r.group.experiment = s.column_text(1);
    r.group.algorithm = s.column_text(2);
    r.env = s.column_text(3);
    r.group.generator = s.column_text(4);
    r.group.switch_mode = s.column_text(5);
    r.seed = s.column_int64(6);
    r.status = s.column_text(7);
    r.stored_status = s.column_text(8);
    r.heartbeat_age_s = s.column_double(9);
    r.failure_reason = s.column_text(10);
    r.env_steps = s.column_int64(11);
    r.total_timesteps = s.column_int64(12);
    r.config_json = s.column_text(13);
    r.switch_timestep = opt_int(s, 14);
    r.switch_env_steps = opt_int(s, 15);
    r.threshold = s.column_double(16);
    r.reached = s.column_int64(17) != 0;
    r.steps_to_threshold = opt_int(s, 18);
    r.group.avm = avm_flag(r.config_json);
    experiments.insert(r.group.experiment);
    d.runs.push_back(std::move(r));
  }
  d.experiments.assign(experiments.begin(), experiments.end());
}

// The runs of the filtered experiments, for the per-run tables below.
constexpr const char* kRunFilter =
    "JOIN runs r ON r.run_id = t.run_id JOIN experiments x ON x.experiment_id = r.experiment_id "
    "WHERE (?1 IS NULL OR x.name = ?1)";

void load_evals(const db::Database& db, ReportData& d) {
  auto s = prepare(db, std::string("SELECT t.run_id, t.timestep, t.env_steps, t.success_rate, t.mean_return "
                                   "FROM v_eval t ") + kRunFilter + " ORDER BY t.run_id, t.timestep",
                   d.experiment);
  while (s.step())
    d.evals[s.column_int64(0)].push_back({s.column_int64(1), s.column_int64(2), s.column_double(3), real_or_nan(s, 4)});
}

void load_scalars(const db::Database& db, ReportData& d) {
  std::string keys;
  for (const auto& k : kLossKeys)
    for (const auto& stored : k.stored) keys += (keys.empty() ? "'" : ", '") + stored + "'";
  auto s = prepare(db, std::string("SELECT t.run_id, t.key, t.timestep, t.value FROM scalars t ") + kRunFilter +
                           " AND t.key IN (" + keys + ") ORDER BY t.run_id, t.key, t.timestep",
                   d.experiment);
  std::map<int64_t, std::map<std::string, std::vector<Point>>> by_stored_key;
  while (s.step()) by_stored_key[s.column_int64(0)][s.column_text(1)].push_back({s.column_int64(2), real_or_nan(s, 3)});
  // One series per name and run: a run that logged both spellings is read from the preferred one.
  for (auto& [run, series] : by_stored_key)
    for (const auto& k : kLossKeys)
      for (const auto& stored : k.stored)
        if (auto it = series.find(stored); it != series.end()) {
          d.scalars[run][k.name] = std::move(it->second);
          break;
        }
}

void load_timings(const db::Database& db, ReportData& d) {
  auto s = prepare(db, std::string("SELECT t.run_id, t.phase, SUM(t.seconds) FROM timings t ") + kRunFilter +
                           " GROUP BY t.run_id, t.phase",
                   d.experiment);
  while (s.step()) d.timings[s.column_int64(0)][s.column_text(1)] = real_or_nan(s, 2);
}

void load_reduction(const db::Database& db, ReportData& d) {
  auto s = prepare(db, R"(
    SELECT experiment, algorithm, env, generator, switch_mode, k0, k1, delta, n0, n0_success, n1,
           n1_success, env_steps_to_threshold0, env_steps_to_threshold1, COALESCE(mcac, -1), COALESCE(avm, -1)
    FROM v_reduction_ratio WHERE ?1 IS NULL OR experiment = ?1
    ORDER BY experiment, algorithm, env, generator, switch_mode, mcac, avm DESC)", d.experiment);
  while (s.step()) {
    ReductionRow r{s.column_text(0), s.column_text(1), s.column_text(2), s.column_text(3), s.column_text(4),
                   opt_double(s, 5), opt_double(s, 6), opt_double(s, 7), opt_double(s, 12), opt_double(s, 13),
                   s.column_int64(8), s.column_int64(9), s.column_int64(10), s.column_int64(11),
                   int(s.column_int64(14)), int(s.column_int64(15))};
    d.reduction.push_back(std::move(r));
  }
}

void load_switch_ablation(const db::Database& db, ReportData& d) {
  std::string cols;
  for (const char* side : {"fixed", "adaptive"})
    for (const char* c : {"n", "no_switch", "switch_timestep", "env_steps", "success_rate", "env_steps_to_threshold"})
      cols += std::string(", ") + side + "_" + c;
  auto s = prepare(db, "SELECT experiment, algorithm, env, generator" + cols +
                           ", COALESCE(mcac, -1), COALESCE(avm, -1) FROM v_switch_ablation WHERE ?1 IS NULL OR experiment = ?1"
                           " ORDER BY experiment, algorithm, env, generator, mcac, avm DESC",
                   d.experiment);
  while (s.step()) {
    SwitchAblationRow r{s.column_text(0), s.column_text(1), s.column_text(2), s.column_text(3), {}, {}};
    int c = 4;
    for (AblationSide* side : {&r.fixed, &r.adaptive}) {
      side->n = s.column_int64(c++);
      side->no_switch = s.column_int64(c++);
      side->switch_timestep = opt_double(s, c++);
      side->env_steps = opt_double(s, c++);
      side->success_rate = opt_double(s, c++);
      side->env_steps_to_threshold = opt_double(s, c++);
    }
    r.mcac = int(s.column_int64(c++));
    r.avm = int(s.column_int64(c++));
    d.switch_ablation.push_back(std::move(r));
  }
}

}  // namespace

bool GroupKey::operator<(const GroupKey& o) const {
  auto key = [](const GroupKey& g) {
    const int rank = g.switch_mode == "never" ? 0 : g.switch_mode == "fixed" ? 1 : 2;
    return std::make_tuple(std::string_view(g.experiment), std::string_view(g.algorithm), g.generator != "none",
                           std::string_view(g.generator), rank, std::string_view(g.switch_mode), -g.avm);
  };
  return key(*this) < key(o);
}

std::string GroupKey::label(bool with_experiment) const {
  std::string s = algorithm;
  std::string detail;
  if (generator != "none") {
    s += " + " + generator;
    detail = switch_mode == "never" ? "no switch" : switch_mode;
    if (avm == 0) detail += ", w/o AVM";
  } else if (switch_mode != "never") {
    detail = switch_mode + " switch, less interact";
  }
  if (!detail.empty()) s += " (" + detail + ")";
  return with_experiment ? experiment + ": " + s : s;
}

ReportData load(const db::Database& db, const std::optional<std::string>& experiment) {
  ReportData d;
  d.db_path = db.path();
  d.experiment = experiment;
  ReadSnapshot snapshot(db);
  load_runs(db, d);
  load_evals(db, d);
  load_scalars(db, d);
  load_timings(db, d);
  load_reduction(db, d);
  load_switch_ablation(db, d);
  return d;
}

}  // namespace siglab::report
