#include <siglab/sweep/sweep_file.hpp>

#include <siglab/run/run_config.hpp>
#include <siglab/sweep/run_key.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace siglab::sweep {

namespace {

using nlohmann::json;
using run::ConfigError;

// Named axes in the order they apply; dotted keys come after them, "seed" last.
const std::vector<std::string> kNamedAxes = {"algorithm", "task", "generator", "switch", "avm"};
const std::set<std::string> kTopLevel = {"experiment", "description", "base", "axes", "exclude", "rules"};

struct Axis {
  std::string name;
  std::vector<json> values;
};

bool is_named(const std::string& name) {
  return name == "seed" || std::find(kNamedAxes.begin(), kNamedAxes.end(), name) != kNamedAxes.end();
}

std::vector<Axis> read_axes(const json& sweep, const std::string& origin) {
  if (!sweep.contains("axes")) return {};
  const json& axes = sweep["axes"];
  if (!axes.is_object()) throw ConfigError(origin + ": \"axes\" must be an object of lists");
  for (const auto& [name, values] : axes.items()) {
    if (!values.is_array() || values.empty())
      throw ConfigError(origin + ": axes." + name + " must be a non-empty list");
    if (!is_named(name) && name.find('.') == std::string::npos)
      throw ConfigError(origin + ": axes." + name +
                        ": unknown axis (algorithm, task, generator, switch, avm, seed, or a dotted config key)");
  }
  std::vector<Axis> out;
  auto take = [&](const std::string& name) { out.push_back({name, axes[name].get<std::vector<json>>()}); };
  for (const auto& name : kNamedAxes)
    if (axes.contains(name)) take(name);
  for (const auto& [name, values] : axes.items())  // json objects iterate in sorted key order
    if (!is_named(name)) take(name);
  if (axes.contains("seed")) take("seed");
  return out;
}

std::string assign(const std::string& key, const json& value) { return key + "=" + value.dump(); }

// Sets component `role` (algorithm | env | generator) to a name or a whole {name, config} object.
void component(const json& raw, const std::string& role, const json& value, std::vector<std::string>& out) {
  if (value.is_object()) {
    out.push_back(assign(role, value));
    return;
  }
  if (!value.is_string()) throw ConfigError("a component is a name or a {\"name\", \"config\"} object");
  const auto it = raw.find(role);
  const bool same = it != raw.end() && it->is_object() && it->value("name", "") == value.get<std::string>();
  out.push_back(same ? assign(role + ".name", value) : assign(role, json{{"name", value}}));
}

// The assignments one axis value makes, given the config built by the axes before it.
std::vector<std::string> overrides_for(const std::string& axis, const json& value, const json& raw) {
  std::vector<std::string> out;
  if (axis == "algorithm") {
    component(raw, "algorithm", value, out);
  } else if (axis == "task") {
    component(raw, "env", value, out);
  } else if (axis == "generator") {
    if (value.is_null() || value == "none") out.push_back("generator=null");
    else component(raw, "generator", value, out);
  } else if (axis == "switch") {
    if (value.is_string()) {
      out.push_back(assign("trainer.schedule.mode", value));
    } else if (value.is_object()) {
      for (const auto& [k, v] : value.items()) out.push_back(assign("trainer.schedule." + k, v));
    } else {
      throw ConfigError("a switch value is a mode or an object of trainer.schedule keys");
    }
  } else if (axis == "avm") {
    if (!value.is_boolean()) throw ConfigError("an avm value is true or false");
    // AVM is part of a generator: a cell without one has nothing to switch off.
    const auto it = raw.find("generator");
    if (it != raw.end() && it->is_object()) out.push_back(assign("generator.config.avm", value));
  } else if (axis.rfind("generator.", 0) == 0) {
    // Like avm: a generator's option means nothing in a cell without one (the cells then coincide
    // and are run once).
    const auto it = raw.find("generator");
    if (it != raw.end() && it->is_object()) out.push_back(assign(axis, value));
  } else {
    out.push_back(assign(axis, value));  // "seed" and dotted keys
  }
  return out;
}

json load_base(const json& sweep, const std::string& base_dir, const std::string& origin) {
  if (!sweep.contains("base")) throw ConfigError(origin + ": \"base\" (a run config or its path) is missing");
  const json& base = sweep["base"];
  json raw;
  if (base.is_string()) {
    std::filesystem::path p = base.get<std::string>();
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    raw = run::load_json_file(p.string());
  } else if (base.is_object()) {
    raw = base;
  } else {
    throw ConfigError(origin + ": \"base\" must be a run config object or a path to one");
  }
  if (!raw.is_object()) throw ConfigError(origin + ": the base config must be a JSON object");
  if (sweep.contains("experiment")) raw["experiment"] = sweep["experiment"];
  return raw;
}

// A partial assignment of axis values ("exclude" entries, rules' "when"); a list means any of.
void check_matcher(const json& m, const std::vector<Axis>& axes, const std::string& where) {
  if (!m.is_object() || m.empty()) throw ConfigError(where + " must be an object of axis values");
  for (const auto& [name, v] : m.items()) {
    const bool known = std::any_of(axes.begin(), axes.end(), [&](const Axis& a) { return a.name == name; });
    if (!known) throw ConfigError(where + "." + name + " is not an axis of this sweep");
  }
}

bool matches(const json& cell_axes, const json& m) {
  for (const auto& [name, v] : m.items()) {
    const json& have = cell_axes.at(name);
    const bool ok = v.is_array() ? std::find(v.begin(), v.end(), have) != v.end() : have == v;
    if (!ok) return false;
  }
  return true;
}

std::vector<json> read_excludes(const json& sweep, const std::vector<Axis>& axes, const std::string& origin) {
  if (!sweep.contains("exclude")) return {};
  if (!sweep["exclude"].is_array()) throw ConfigError(origin + ": \"exclude\" must be a list of objects");
  std::vector<json> out;
  for (size_t i = 0; i < sweep["exclude"].size(); ++i) {
    check_matcher(sweep["exclude"][i], axes, origin + ": exclude[" + std::to_string(i) + "]");
    out.push_back(sweep["exclude"][i]);
  }
  return out;
}

bool excluded(const json& cell_axes, const std::vector<json>& excludes) {
  return std::any_of(excludes.begin(), excludes.end(), [&](const json& e) { return matches(cell_axes, e); });
}

// Rules: [{"when": {axis: value(s)}, "set": {"dotted.key": value}}], inline, in a file, or in a
// list of files applied in order (shared by several sweeps: the paper's T_task per algorithm group
// and task in one, SIG's per-task settings in another).
json rules_from_file(const std::string& name, const std::string& base_dir, std::string& where) {
  std::filesystem::path p = name;
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  where = p.string();
  json rules = run::load_json_file(p.string());
  if (!rules.is_array()) throw ConfigError(where + ": rules must be a list of {\"when\", \"set\"} objects");
  return rules;
}

std::vector<json> read_rules(const json& sweep, const std::vector<Axis>& axes, const std::string& base_dir,
                             const std::string& origin) {
  if (!sweep.contains("rules")) return {};
  const json& spec = sweep["rules"];
  // Each source: (where it came from, its rules).
  std::vector<std::pair<std::string, json>> sources;
  if (spec.is_string()) {
    std::string where;
    json r = rules_from_file(spec.get<std::string>(), base_dir, where);
    sources.emplace_back(where, std::move(r));
  } else if (spec.is_array() && !spec.empty() && std::all_of(spec.begin(), spec.end(), [](const json& e) { return e.is_string(); })) {
    for (const auto& file : spec) {
      std::string where;
      json r = rules_from_file(file.get<std::string>(), base_dir, where);
      sources.emplace_back(where, std::move(r));
    }
  } else if (spec.is_array()) {
    sources.emplace_back(origin + ": rules", spec);
  } else {
    throw ConfigError(origin + ": rules must be a list of {\"when\", \"set\"} objects, a file of them, or a list of such files");
  }
  std::vector<json> out;
  for (const auto& [where, rules] : sources) {
    for (size_t i = 0; i < rules.size(); ++i) {
      const std::string at = where + "[" + std::to_string(i) + "]";
      const json& r = rules[i];
      if (!r.is_object() || !r.contains("when") || !r.contains("set") || !r["set"].is_object())
        throw ConfigError(at + " must be {\"when\": {axis: value}, \"set\": {\"dotted.key\": value}}");
      check_matcher(r["when"], axes, at + ".when");
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace

namespace {

// The base's component settings that did not reach cells naming another component: a cell that
// names another algorithm (or generator) than the base's starts from that plugin's own config.
// Said per component and key, so that a sweep meant to run one network size everywhere does not
// run another one in silence (issue 16's GQE cells ran 256/256 that way).
std::vector<std::string> lost_base_settings(const json& base, const std::vector<Cell>& cells) {
  std::vector<std::string> notes;
  for (const char* role : {"algorithm", "generator"}) {
    const auto b = base.find(role);
    if (b == base.end() || !b->is_object() || !b->contains("config") || !(*b)["config"].is_object()) continue;
    const std::string base_name = b->value("name", "");
    // cell component name -> (cells, base keys whose value it did not get)
    std::map<std::string, std::pair<size_t, std::set<std::string>>> lost;
    for (const auto& cell : cells) {
      const auto c = cell.config.find(role);
      if (c == cell.config.end() || !c->is_object() || c->value("name", "") == base_name) continue;
      const json& config = c->contains("config") ? (*c)["config"] : json::object();
      std::set<std::string> keys;
      for (const auto& [k, v] : (*b)["config"].items())
        if (!config.contains(k) || config[k] != v) keys.insert(k);
      if (keys.empty()) continue;
      auto& entry = lost[c->value("name", "")];
      ++entry.first;
      entry.second.insert(keys.begin(), keys.end());
    }
    for (const auto& [name, entry] : lost) {
      std::string keys;
      for (const auto& k : entry.second) keys += (keys.empty() ? "" : ", ") + std::string(role) + ".config." + k;
      notes.push_back(std::to_string(entry.first) + " cell(s) name " + role + " '" + name + "', not the base's '" +
                      base_name + "': they start from " + name + "'s own config, so the base's settings (" + keys +
                      ") do not reach them. If meant for every " + role + ", set them with a rule or an axis.");
    }
  }
  return notes;
}

}  // namespace

std::vector<Cell> expand(const json& sweep, const std::string& base_dir, const std::string& origin,
                         std::vector<std::string>* notes) {
  if (!sweep.is_object()) throw ConfigError(origin + ": a sweep file is a JSON object");
  for (const auto& [k, v] : sweep.items())
    if (kTopLevel.count(k) == 0)
      throw ConfigError(origin + ": unknown key \"" + k + "\" (experiment, description, base, axes, exclude)");
  const json base = load_base(sweep, base_dir, origin);
  const std::vector<Axis> axes = read_axes(sweep, origin);
  const std::vector<json> excludes = read_excludes(sweep, axes, origin);
  const std::vector<json> rules = read_rules(sweep, axes, base_dir, origin);

  std::vector<Cell> cells;
  std::set<std::string> seen;
  std::vector<size_t> at(axes.size(), 0);  // an odometer over the axes; the last one turns fastest
  for (bool more = true; more;) {
    Cell cell;
    cell.axes = json::object();
    for (size_t a = 0; a < axes.size(); ++a) cell.axes[axes[a].name] = axes[a].values[at[a]];
    if (!excluded(cell.axes, excludes)) {
      json raw = base;
      try {
        for (size_t a = 0; a < axes.size(); ++a) {
          for (auto& o : overrides_for(axes[a].name, axes[a].values[at[a]], raw)) {
            run::apply_override(raw, o);
            cell.overrides.push_back(std::move(o));
          }
        }
        for (const auto& r : rules) {
          if (!matches(cell.axes, r["when"])) continue;
          for (const auto& [key, v] : r["set"].items()) {
            cell.overrides.push_back(assign(key, v));
            run::apply_override(raw, cell.overrides.back());
          }
        }
        cell.config = run::resolve_run_config(raw).resolved;
      } catch (const ConfigError& e) {
        throw ConfigError(origin + ": cell " + describe(cell) + ": " + e.what());
      }
      cell.key = run_key(cell.config);
      if (seen.insert(cell.key).second) {
        cell.index = cells.size();
        cells.push_back(std::move(cell));
      }
    }
    more = false;
    for (size_t a = axes.size(); a-- > 0;) {
      if (++at[a] < axes[a].values.size()) {
        more = true;
        break;
      }
      at[a] = 0;
    }
  }
  if (notes)
    for (auto& n : lost_base_settings(base, cells)) notes->push_back(origin + ": " + std::move(n));
  return cells;
}

std::vector<Cell> expand_file(const std::string& path, std::vector<std::string>* notes) {
  const json sweep = run::load_json_file(path);
  return expand(sweep, std::filesystem::path(path).parent_path().string(), path, notes);
}

std::string describe(const Cell& cell) {
  std::string out;
  for (const auto& [name, v] : cell.axes.items())
    out += (out.empty() ? "" : " ") + name + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  return out.empty() ? "(base)" : out;
}

}  // namespace siglab::sweep
