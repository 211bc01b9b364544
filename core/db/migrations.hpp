// Schema migrations: the ordered steps from an empty file (user_version 0) to the current schema.
#pragma once

#include <span>
#include <string_view>

namespace siglab::db::detail {

// schemas/experiment.sql, embedded at build time (generated schema_sql.cpp).
std::string_view schema_v1_sql();

// One step user_version `from` -> `from + 1`. Steps only ever get appended: a released step is
// never edited, because files in the wild were migrated by it.
struct Migration {
  int from;
  std::string_view (*sql)();
};

std::span<const Migration> migrations();
int current_schema_version();  // = migrations().size()

}  // namespace siglab::db::detail
