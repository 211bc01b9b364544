#include <siglab/sweep/manifest.hpp>

#include <siglab/run/json_schema.hpp>
#include <siglab/run/json_text.hpp>
#include <siglab/sweep/run_key.hpp>

#include <filesystem>
#include <fstream>

namespace siglab::sweep {

namespace {

using nlohmann::json;
using run::ConfigError;

Cell parse_line(const std::string& text, const std::string& where) {
  Cell c;
  try {
    const json j = run::parse_json_text(text, where);
    c.index = j.at("index").get<size_t>();
    c.key = j.at("key").get<std::string>();
    c.axes = j.at("axes");
    c.overrides = j.at("overrides").get<std::vector<std::string>>();
    c.config = j.at("config");
  } catch (const json::exception& e) {
    throw ConfigError(where + ": not a manifest line: " + e.what());
  }
  if (!c.config.is_object()) throw ConfigError(where + ": \"config\" must be an object");
  return c;
}

}  // namespace

std::string manifest_line(const Cell& cell) {
  return json{{"index", cell.index}, {"key", cell.key}, {"axes", cell.axes},
              {"overrides", cell.overrides}, {"config", cell.config}}
      .dump();
}

void write_manifest(const std::string& path, const std::vector<Cell>& cells) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError(path + ": cannot write the manifest");
    for (const auto& c : cells) out << manifest_line(c) << '\n';
    out.flush();
    if (!out) throw ConfigError(path + ": writing the manifest failed");
  }
  std::filesystem::rename(tmp, path);
}

std::vector<Cell> read_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the manifest");
  std::vector<Cell> cells;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    Cell c = parse_line(line, path + ":" + std::to_string(n));
    if (c.index != cells.size())
      throw ConfigError(path + ":" + std::to_string(n) + ": index " + std::to_string(c.index) + ", expected " +
                        std::to_string(cells.size()));
    cells.push_back(std::move(c));
  }
  return cells;
}

Cell read_manifest_cell(const std::string& path, size_t index) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the manifest");
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    if (n++ != index) continue;
    const std::string where = path + ":" + std::to_string(n);
    Cell c = parse_line(line, where);
    if (c.index != index)
      throw ConfigError(where + ": line holds index " + std::to_string(c.index) + ", not " + std::to_string(index));
    if (run_key(c.config) != c.key)
      throw ConfigError(where + ": key " + c.key + " is not the key of the line's config (was the line edited? "
                        "expand the sweep again)");
    return c;
  }
  throw ConfigError(path + ": no cell " + std::to_string(index) + " (the manifest has " + std::to_string(n) +
                    " lines)");
}

}  // namespace siglab::sweep
