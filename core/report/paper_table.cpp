#include <siglab/report/paper_table.hpp>

#include <cmath>
#include <stdexcept>

namespace siglab::report {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw std::runtime_error(file + ": " + key + ": " + what);
}

const nlohmann::json& member(const nlohmann::json& j, const char* name, const std::string& file,
                             const std::string& at) {
  if (!j.is_object() || !j.contains(name)) fail(file, at + name, "missing");
  return j.at(name);
}

std::string text(const nlohmann::json& j, const char* name, const std::string& file, const std::string& at) {
  const auto& v = member(j, name, file, at);
  if (!v.is_string() || v.get<std::string>().empty()) fail(file, at + name, "must be a non-empty string");
  return v.get<std::string>();
}

// {"task": number, ...}; with allow_null, null is the paper's N/A.
template <class Value>
std::map<std::string, Value> per_task(const nlohmann::json& row, const char* name, const std::string& file,
                                      const std::string& at, bool allow_null, double lo, double hi) {
  std::map<std::string, Value> out;
  if (!row.contains(name)) return out;
  const auto& m = row.at(name);
  if (!m.is_object()) fail(file, at + name, "must be an object of task: number");
  for (const auto& item : m.items()) {
    const std::string task = item.key();
    const nlohmann::json& v = item.value();
    const std::string key = at + name + "." + task;
    if (v.is_null() && allow_null) {
      out.emplace(task, Value{});
      continue;
    }
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(file, key, "must be a number");
    const double x = v.get<double>();
    if (x < lo || x > hi) fail(file, key, "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out.emplace(task, Value(x));
  }
  return out;
}

}  // namespace

const PaperRow* PaperTable::find(const std::string& algorithm, int mcac) const {
  for (const auto& r : rows)
    if (r.algorithm == algorithm && r.mcac == (mcac == 1 ? 1 : 0)) return &r;
  return nullptr;
}

PaperTable parse_paper_table(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) fail(file, "(top)", "must be an object with \"source\" and \"rows\"");
  PaperTable t;
  t.source = text(j, "source", file, "");
  const auto& rows = member(j, "rows", file, "");
  if (!rows.is_array() || rows.empty()) fail(file, "rows", "must be a non-empty array");
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const std::string at = "rows[" + std::to_string(i) + "].";
    PaperRow r;
    r.label = text(row, "label", file, at);
    r.algorithm = text(row, "algorithm", file, at);
    const auto& mcac = member(row, "mcac", file, at);
    if (!mcac.is_boolean()) fail(file, at + "mcac", "must be true or false");
    r.mcac = mcac.get<bool>() ? 1 : 0;
    r.kappa0 = per_task<double>(row, "kappa0", file, at, false, 0, 1e12);
    r.kappa1 = per_task<double>(row, "kappa1", file, at, false, 0, 1e12);
    r.delta = per_task<std::optional<double>>(row, "delta", file, at, true, -1e6, 1);
    if (row.contains("notes")) {
      if (!row.at("notes").is_object()) fail(file, at + "notes", "must be an object of task: text");
      for (const auto& [task, v] : row.at("notes").items()) {
        if (!v.is_string()) fail(file, at + "notes." + task, "must be a string");
        r.notes[task] = v.get<std::string>();
      }
    }
    if (t.find(r.algorithm, r.mcac)) fail(file, at + "algorithm", "a second row for " + r.algorithm + (r.mcac ? " + MCAC" : ""));
    t.rows.push_back(std::move(r));
  }
  return t;
}

}  // namespace siglab::report
