// The stable key of a sweep cell: the same resolved config always gives the same key, on any
// machine and in any run of `siglab sweep expand`; a sweep (re)run finds a cell's results by it.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace siglab::sweep {

// 32 lowercase hex digits: FNV-1a (128-bit) of the config's canonical text. nlohmann::json keeps
// object keys sorted, so the text does not depend on the order keys were written in. Not a
// cryptographic hash: it tells cells apart, it does not guard against forgery.
std::string run_key(const nlohmann::json& resolved_config);

}  // namespace siglab::sweep
