// A guard on the test suite itself: CTest's discovery (Catch.cmake) cuts a test name at a ';'
// (a CMake list separator), Catch then matches no test, and CTest reports a pass. Eighteen tests
// were silently not run that way, one of them failing. No name may hold a ';'.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

TEST_CASE("no test name holds a semicolon, which CTest's discovery would silently skip", "[meta]") {
  namespace fs = std::filesystem;
  const std::regex name(R"re(TEST_CASE\s*\(\s*"([^"]*)")re");
  size_t files = 0, names = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SIGLAB_TEST_SOURCE_DIR) / "tests")) {
    if (e.path().extension() != ".cpp") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    ++files;
    for (std::sregex_iterator it(s.begin(), s.end(), name), end; it != end; ++it) {
      ++names;
      INFO(e.path().string() << ": " << (*it)[1]);
      CHECK((*it)[1].str().find(';') == std::string::npos);
    }
  }
  CHECK(files > 50);
  CHECK(names > 300);
}
