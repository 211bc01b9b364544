// What a run ran on, recorded with it: the machine's name, its CPU model and the build's flags.
// With -march=native the same seed gives the same numbers only on the same CPU model and build,
// so a reader reproducing a run needs both (docs/results.md, "Reproducing a row").
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace siglab::cli {

std::string hostname();
// /proc/cpuinfo's first "model name" (the same on every core of the machines we use), or
// "unknown" where there is none, with the vendor, family, model and stepping numbers.
std::string cpu_model();
// The `platform` event's payload: {"host", "cpu", "compiler", "build_type", "native", "march_native", "flags",
// "git_revision"}. Written when a run starts and again at every resume, which may be elsewhere.
nlohmann::json platform_payload();

}  // namespace siglab::cli
