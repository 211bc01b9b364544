// Test helpers: run a command and capture what it printed, temporary directories.
#pragma once

#include <string>
#include <vector>

namespace siglab::test {

struct Result {
  int exit_code = -1;  // 128+N if killed by signal N
  std::string out;     // stdout and stderr together
};

// Runs argv[0] with arguments (no shell), waits, returns its exit code and output.
Result run(const std::vector<std::string>& argv);
// The same through /bin/sh -c (for pipes or redirections).
Result shell(const std::string& command);
// Starts argv[0] with arguments in the background, its output to /dev/null; returns its pid.
int spawn(const std::vector<std::string>& argv);
// Waits for a spawned process: its exit code, 128+N if killed by signal N.
int wait_exit(int pid);

// A fresh directory under the build tree's Testing/, removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace siglab::test
