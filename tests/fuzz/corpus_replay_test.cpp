// Replays the config fuzzer's seed corpus and every input it once failed on through the fuzz
// target, in every build (the fuzzer itself needs clang): a fixed finding stays fixed.
#include <catch2/catch.hpp>

#include "config_input.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

size_t replay(const fs::path& dir) {
  size_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    INFO(entry.path().string());
    CHECK(siglab::fuzz::config_input(reinterpret_cast<const uint8_t*>(s.data()), s.size()) == 0);
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("the config fuzzer's corpus and regressions are accepted or refused with a message", "[fuzz]") {
  const fs::path root = fs::path(SIGLAB_TEST_SOURCE_DIR) / "tests/fuzz";
  CHECK(replay(root / "corpus/config") >= 8);
  CHECK(replay(root / "regressions/config") >= 1);
}
