// SHA-256 of a file, recorded with every run so a result can be traced to the exact plugin binary.
#pragma once

#include <string>

namespace siglab::plugin {

// Lowercase hex digest of the file's bytes; throws std::runtime_error naming the file if unreadable.
std::string sha256_file(const std::string& path);

}  // namespace siglab::plugin
