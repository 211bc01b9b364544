// The sweep subcommands' expansion: the cells, and on stderr what the user may not expect (the
// base's algorithm or generator settings that cells naming another component do not get).
#pragma once

#include <siglab/sweep/sweep_file.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace siglab::cli {

inline std::vector<sweep::Cell> expand_sweep(const std::string& file) {
  std::vector<std::string> notes;
  auto cells = sweep::expand_file(file, &notes);
  for (const auto& n : notes) std::cerr << "siglab sweep: note: " << n << "\n";
  return cells;
}

}  // namespace siglab::cli
