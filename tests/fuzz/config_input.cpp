#include "config_input.hpp"

#include <siglab/run/run_config.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace siglab::fuzz {
namespace {

using nlohmann::json;

// A plugin-like schema beside the host's own: nested objects, arrays, enums, integer bounds.
const json& component_schema() {
  static const json schema = json::parse(R"({"type": "object", "additionalProperties": false, "properties": {
      "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 65536}, "default": [64, 64]},
      "rim": {"type": "string", "enum": ["levels", "l1"], "default": "levels"},
      "horizon": {"type": "integer", "minimum": 1, "maximum": 1000000, "default": 200},
      "eps": {"type": "number", "minimum": 0, "default": 1.5},
      "model": {"type": "object", "default": {}, "properties": {"k": {"type": ["integer", "null"], "default": null}}}}})");
  return schema;
}

[[noreturn]] void finding(const char* what, const std::string& text) {
  std::fprintf(stderr, "fuzz finding: %s: %s\n", what, text.c_str());
  std::abort();
}

}  // namespace

int config_input(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string text = input;
  std::vector<std::string> sets;
  if (const auto cut = input.find("\n--set\n"); cut != std::string::npos) {
    text = input.substr(0, cut);
    std::stringstream lines(input.substr(cut + 7));
    for (std::string line; std::getline(lines, line);) sets.push_back(line);
  }
  try {
    json raw = run::parse_json_text(text, "fuzz.json");
    if (!raw.is_object()) return 0;  // the host refuses it the same way
    for (const auto& s : sets) run::apply_override(raw, s);
    run::RunConfig config = run::resolve_run_config(raw);
    // A component config goes through the same validation the plugins' schemas get.
    if (raw.contains("algorithm") && raw["algorithm"].is_object() && raw["algorithm"].contains("config"))
      run::resolve_component_config(config, "algorithm", component_schema());
    (void)config.resolved.dump();  // what the database stores
  } catch (const run::ConfigError&) {
    return 0;  // refused with a message: the intended outcome for bad input
  } catch (const json::exception& e) {
    finding("a raw JSON exception escaped", e.what());
  } catch (const std::exception& e) {
    finding("an exception other than ConfigError escaped", e.what());
  }
  return 0;
}

}  // namespace siglab::fuzz

#ifdef SIGLAB_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return siglab::fuzz::config_input(data, size); }
#endif
