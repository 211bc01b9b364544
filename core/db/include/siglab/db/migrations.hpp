// Schema migrations: the ordered steps from an empty file (user_version 0) to the current schema.
#pragma once

#include <span>
#include <string_view>

namespace siglab::db::detail {

// schemas/experiment.sql and schemas/migrations/*.sql, embedded at build time (generated from
// schema_sql.cpp.in).
std::string_view schema_v1_sql();
std::string_view migration_002_sweep_sql();  // 1 -> 2: runs.run_key, mcac, avm; views by them
std::string_view migration_003_sig_levels_sql();  // 2 -> 3: v_sig_levels, v_sig_imagination, T_sig in v_avm_ablation

// One step user_version `from` -> `from + 1`. Steps only ever get appended: a released step is
// never edited, because files in the wild were migrated by it.
struct Migration {
  int from;
  std::string_view (*sql)();
};

std::span<const Migration> migrations();
int current_schema_version();  // = migrations().size()

}  // namespace siglab::db::detail
