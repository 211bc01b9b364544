// SHA-256 of a file, recorded with every run so a result can be traced to the exact plugin binary.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace siglab::plugin {

// Lowercase hex digest of the file's bytes; throws std::runtime_error naming the file if unreadable.
std::string sha256_file(const std::string& path);
// The same of bytes in memory (checkpoint bodies, config texts).
std::string sha256_bytes(std::span<const uint8_t> bytes);

}  // namespace siglab::plugin
