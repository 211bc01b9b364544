// Parsing the JSON a user hands siglab (config files, sweep files, --set values, manifest cells):
// nesting is limited before anything is built, and every error names the source and the key
// path where the parser stood, so "1e400" says which key holds it instead of a library message.
#pragma once

#include <siglab/run/json_schema.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace siglab::run {

// Deeper than any config siglab reads (run configs nest 4 levels, sweeps 6); a file 100,000
// levels deep must be refused, not followed into a stack overflow.
constexpr int kMaxJsonDepth = 64;

// Parses text; throws ConfigError("SOURCE: ...") naming the key path on malformed JSON, a number
// out of range, or nesting deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(std::string_view text, const std::string& source);

// Reads and parses a file: "SOURCE: cannot open config file: <why>" tells a missing file, a
// directory and a file without read permission apart.
nlohmann::json load_json_file(const std::string& path);

}  // namespace siglab::run
