// Validates a JSON config against the JSON Schema subset plugins declare, and fills defaults.
//
// Supported keywords: type (a name or a list of names), properties, required, default, minimum,
// maximum, enum, items, additionalProperties (false = unknown keys are errors), description.
// Objects with "properties" get every declared default filled in; an absent object that has
// properties with defaults is created, so a plugin always sees its complete config.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace siglab::run {

// A config the user wrote that cannot be used. The message starts with the dotted path of the
// offending key, e.g. "algorithm.config.lr: expected number, got string \"fast\"".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns `value` completed with defaults, or throws ConfigError. `path` prefixes messages.
nlohmann::json validate(const nlohmann::json& schema, const nlohmann::json& value, const std::string& path);

}  // namespace siglab::run
