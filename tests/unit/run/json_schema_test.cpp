// The JSON Schema subset: every keyword it claims, with the message a user sees.
#include <catch2/catch.hpp>

#include <siglab/run/json_schema.hpp>

using nlohmann::json;
using siglab::run::ConfigError;
using siglab::run::validate;

namespace {
const json kSchema = json::parse(R"({
  "type": "object", "additionalProperties": false, "required": ["name"],
  "properties": {
    "name": {"type": "string"},
    "lr": {"type": "number", "default": 0.0003, "minimum": 0, "maximum": 1},
    "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1}, "default": [256, 256]},
    "mode": {"type": "string", "enum": ["a", "b"], "default": "a"},
    "nested": {"type": "object", "additionalProperties": false,
               "properties": {"k": {"type": "integer", "default": 3}}}
  }})");

std::string message_of(const json& value) {
  try {
    validate(kSchema, value, "algorithm.config");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("defaults are filled, nested objects included", "[schema]") {
  const json out = validate(kSchema, json{{"name", "x"}}, "");
  CHECK(out["lr"] == 0.0003);
  CHECK(out["hidden"] == json::array({256, 256}));
  CHECK(out["mode"] == "a");
  CHECK(out["nested"]["k"] == 3);
}

TEST_CASE("each violation names the key and what is wrong", "[schema]") {
  CHECK(message_of({{"name", "x"}, {"lr", "fast"}}) ==
        "algorithm.config.lr: expected number, got string \"fast\"");
  CHECK(message_of({{"name", "x"}, {"lrr", 1}}).rfind("algorithm.config.lrr: unknown key (known: ", 0) == 0);
  CHECK(message_of(json::object()) == "algorithm.config.name: required key is missing");
  CHECK(message_of({{"name", "x"}, {"lr", 2}}) == "algorithm.config.lr: 2 is above the maximum 1");
  CHECK(message_of({{"name", "x"}, {"lr", -1}}) == "algorithm.config.lr: -1 is below the minimum 0");
  CHECK(message_of({{"name", "x"}, {"mode", "c"}}) == "algorithm.config.mode: \"c\" is not one of [\"a\",\"b\"]");
  CHECK(message_of({{"name", "x"}, {"hidden", {256, 0}}}) == "algorithm.config.hidden[1]: 0 is below the minimum 1");
  CHECK(message_of({{"name", "x"}, {"nested", {{"z", 1}}}}).rfind("algorithm.config.nested.z: unknown key", 0) == 0);
  CHECK(message_of({{"name", "x"}, {"hidden", {1.5}}}) ==
        "algorithm.config.hidden[0]: expected integer, got number 1.5");
}

TEST_CASE("an integer written as 2.0 is accepted as the integer 2", "[schema]") {
  const json out = validate(kSchema, json{{"name", "x"}, {"nested", {{"k", 2.0}}}}, "");
  CHECK(out["nested"]["k"].is_number_integer());
  CHECK(out["nested"]["k"] == 2);
}
