// Merging per-run database files into one: what `siglab merge` does. A sweep writes one file per
// run (one writer per file, never a shared file over NFS); the merge gathers them for the views.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <siglab/db/experiment_db.hpp>

namespace siglab::db {

struct MergeStats {
  int64_t runs_added = 0;
  int64_t runs_present = 0;  // already in the target (same run_uuid): skipped with their rows
  // Finished runs of a sweep cell (run_key) the target already holds finished: the same cell run
  // again elsewhere (two sweep directories), skipped so that it does not count as a second seed.
  int64_t cells_present = 0;
  int64_t scalar_points = 0, events = 0, episodes = 0, timings = 0;

  MergeStats& operator+=(const MergeStats& o) {
    runs_added += o.runs_added;
    runs_present += o.runs_present;
    cells_present += o.cells_present;
    scalar_points += o.scalar_points;
    events += o.events;
    episodes += o.episodes;
    timings += o.timings;
    return *this;
  }
};

// Copies every run of `source` whose run_uuid `into` does not hold yet, with its points, events,
// episodes and timings, in one transaction: a failure leaves `into` as it was. Experiments and
// metric keys are matched by name and get the target's ids; task_thresholds the target lacks are
// copied (the target's own values win). Merging a file twice adds nothing.
// Refuses a source written by a newer schema, one that is not a siglab database, and the target
// itself. A source of an older schema is merged column by column (what it lacks stays NULL).
MergeStats merge_file(Database& into, const std::string& source);

// PRAGMA integrity_check and foreign_key_check: one line per problem, empty when clean.
std::vector<std::string> integrity_problems(Database& db);

}  // namespace siglab::db
