// The fuzz target for what a user types or writes: a run config's JSON text, --set assignments
// and their validation. Shared by the libFuzzer binary (clang, SIGLAB_LIBFUZZER) and the Catch2
// test that replays the seed corpus and every input a fuzzer once broke on (gcc, every build).
#pragma once

#include <cstddef>
#include <cstdint>

namespace siglab::fuzz {

// Input: the config text, then optionally a line "--set" and one assignment per line. Returns 0
// when siglab accepted or refused it properly (ConfigError). Anything else escaping, a raw
// nlohmann exception above all, is a finding: it aborts, as a crash of the host would.
int config_input(const uint8_t* data, size_t size);

}  // namespace siglab::fuzz
