#include <siglab/report/data.hpp>

#include <siglab/db/sqlite_stmt.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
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

// An on/off option of the config as 1/0: the first of `options` (JSON pointers) it holds; -1 when it
// holds none (no generator, or no such option).
int config_flag(const nlohmann::json& config, const std::vector<std::string>& options) {
  if (config.is_discarded()) return -1;
  for (const auto& option : options) {
    const auto ptr = nlohmann::json::json_pointer(option);
    if (!config.contains(ptr)) continue;
    const auto& v = config.at(ptr);
    if (v.is_boolean()) return v.get<bool>() ? 1 : 0;
    if (v.is_number()) return v.get<double>() != 0.0 ? 1 : 0;
  }
  return -1;
}

std::string config_text(const nlohmann::json& config, const char* pointer) {
  const auto ptr = nlohmann::json::json_pointer(pointer);
  if (config.is_discarded() || !config.contains(ptr) || !config.at(ptr).is_string()) return "";
  return config.at(ptr).get<std::string>();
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
    SELECT rs.run_id, COALESCE(r.run_key, ''), rs.experiment, rs.algorithm, rs.env, rs.generator, rs.switch_mode, rs.seed,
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
    r.run_key = s.column_text(1);
    r.group.experiment = s.column_text(2);
    r.group.algorithm = s.column_text(3);
    r.env = s.column_text(4);
    r.group.generator = s.column_text(5);
    r.group.switch_mode = s.column_text(6);
    r.seed = s.column_int64(7);
    r.status = s.column_text(8);
    r.stored_status = s.column_text(9);
    r.heartbeat_age_s = s.column_double(10);
    r.failure_reason = s.column_text(11);
    r.env_steps = s.column_int64(12);
    r.total_timesteps = s.column_int64(13);
    r.config_json = s.column_text(14);
    r.switch_timestep = opt_int(s, 15);
    r.switch_env_steps = opt_int(s, 16);
    r.threshold = s.column_double(17);
    r.reached = s.column_int64(18) != 0;
    r.steps_to_threshold = opt_int(s, 19);
    const auto config = nlohmann::json::parse(r.config_json, nullptr, false);
    r.group.avm = config_flag(config, kAvmOptions);
    r.group.mcac = config_flag(config, {"/algorithm/config/mcac"});
    r.group.rim = config_text(config, "/generator/config/rim");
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

void load_platforms(const db::Database& db, ReportData& d) {
  auto s = prepare(db, std::string("SELECT t.run_id, t.payload FROM events t ") + kRunFilter +
                           " AND t.kind = 'platform' ORDER BY t.run_id, t.event_id",
                   d.experiment);
  std::map<int64_t, RunRecord*> by_id;
  for (auto& r : d.runs) by_id[r.run_id] = &r;
  while (s.step()) {
    const auto it = by_id.find(s.column_int64(0));
    const auto j = nlohmann::json::parse(s.column_text(1), nullptr, false);
    if (it == by_id.end() || !j.is_object()) continue;
    Platform p;
    p.cpu = j.value("cpu", "");
    p.compiler = j.value("compiler", "");
    p.build_type = j.value("build_type", "");
    p.flags = j.value("flags", "");
    p.march_native = j.value("march_native", "");
    p.git_revision = j.value("git_revision", "");
    p.native = j.value("native", false);
    auto& list = it->second->platforms;
    if (list.empty() || !(list.back() == p)) list.push_back(std::move(p));
  }
}

void load_timings(const db::Database& db, ReportData& d) {
  auto s = prepare(db, std::string("SELECT t.run_id, t.phase, SUM(t.seconds) FROM timings t ") + kRunFilter +
                           " GROUP BY t.run_id, t.phase",
                   d.experiment);
  while (s.step()) d.timings[s.column_int64(0)][s.column_text(1)] = real_or_nan(s, 2);
  // Cumulative seconds per run: CPU where the run has the cpu timing, else its phases' wall sum.
  auto c = prepare(db, std::string("SELECT t.run_id, t.timestep, SUM(CASE WHEN t.phase = 'cpu' THEN 0 ELSE t.seconds END), "
                                   "SUM(CASE WHEN t.phase = 'cpu' THEN t.seconds END) FROM timings t ") +
                           kRunFilter + " GROUP BY t.run_id, t.timestep ORDER BY t.run_id, t.timestep",
                   d.experiment);
  std::map<int64_t, std::vector<Point>> wall, cpu;
  while (c.step()) {
    const int64_t run = c.column_int64(0), t = c.column_int64(1);
    for (auto [series, col] : {std::pair{&wall, 2}, std::pair{&cpu, 3}}) {
      if (c.column_is_null(col)) continue;
      auto& v = (*series)[run];
      const double add = real_or_nan(c, col);
      v.push_back({t, (v.empty() ? 0.0 : v.back().value) + (std::isfinite(add) ? add : 0.0)});
    }
  }
  for (auto& [run, series] : wall) {
    const auto k = cpu.find(run);
    if (k != cpu.end() && k->second.size() == series.size()) {
      d.timed_seconds[run] = std::move(k->second);
      d.cpu_timed.insert(run);
    } else {
      d.timed_seconds[run] = std::move(series);
    }
  }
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
    // SIG's default RIM first; other variants after it, by name.
    const bool other_rim = !g.rim.empty() && g.rim != "levels";
    return std::make_tuple(std::string_view(g.experiment), std::string_view(g.algorithm), g.mcac, g.generator != "none",
                           std::string_view(g.generator), rank, std::string_view(g.switch_mode), -g.avm, other_rim,
                           std::string_view(g.rim));
  };
  return key(*this) < key(o);
}

std::string GroupKey::label(bool with_experiment) const {
  std::string s = algorithm + (mcac == 1 ? "+mcac" : "");
  std::string detail;
  if (generator != "none") {
    s += " + " + generator;
    detail = switch_mode == "never" ? "no switch" : switch_mode;
    if (avm == 0) detail += ", w/o AVM";
    if (!rim.empty() && rim != "levels") detail += ", RIM " + rim;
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
  load_platforms(db, d);
  load_timings(db, d);
  load_reduction(db, d);
  load_switch_ablation(db, d);
  return d;
}

}  // namespace siglab::report
