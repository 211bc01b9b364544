// Runs looked up by their sweep cell's key (runs.run_key): is a cell done, and closing the row of
// a cell whose process died without saying so.
#pragma once

#include <cstdint>
#include <string>

#include <siglab/db/experiment_db.hpp>

namespace siglab::db {

struct CellRuns {
  int64_t attempts = 0;       // runs with the key
  bool finished = false;      // one of them finished
  std::string latest_status;  // of the newest attempt ("" when there is none)
  std::string latest_reason;  // its failure_reason
};

CellRuns cell_runs(const Database& db, const std::string& run_key);

// Marks the key's runs still 'running' as failed with `reason` (their process is known dead: a
// signal killed it, or the sweep that started it was stopped). Returns how many it changed.
int64_t fail_running_runs(Database& db, const std::string& run_key, const std::string& reason);

}  // namespace siglab::db
