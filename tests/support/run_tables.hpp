// Test helper: the rows a run writes that must not depend on how it was run (scalars, episodes,
// events other than resumes), as text in write order, to compare a resumed run with one left alone.
#pragma once

#include "sqlite_rows.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace siglab::test {

// The file holds one run (a cell's file, or a run's own).
inline Rows run_tables(const std::string& db) {
  Rows all = query(db,
                   "SELECT 'scalar', timestep, env_steps, key, printf('%.17g', value) FROM scalars ORDER BY key, timestep");
  for (auto& r : query(db, "SELECT 'episode', timestep, env_steps, kind, printf('%.17g', return) || ' ' || length || ' ' || "
                           "success FROM episodes ORDER BY episode_id"))
    all.push_back(r);
  for (auto& r : query(db, "SELECT 'event', timestep, env_steps, kind, payload FROM events WHERE kind NOT IN ('resume', 'platform') "
                           "ORDER BY event_id"))
    all.push_back(r);
  return all;
}

inline void require_same_tables(const std::string& a, const std::string& b) {
  const Rows ra = run_tables(a), rb = run_tables(b);
  REQUIRE(ra.size() == rb.size());
  for (size_t i = 0; i < ra.size(); ++i) {
    INFO("row " << i);
    REQUIRE(ra[i] == rb[i]);
  }
}

}  // namespace siglab::test
