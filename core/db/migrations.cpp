#include <siglab/db/migrations.hpp>

#include <array>

namespace siglab::db::detail {

namespace {
// Append new steps here (schemas/migrations/NNN_what.sql, embedded like the v1 schema).
constexpr std::array<Migration, 3> kMigrations{{
    {0, &schema_v1_sql},
    {1, &migration_002_sweep_sql},
    {2, &migration_003_sig_levels_sql},
}};
}  // namespace

std::span<const Migration> migrations() { return kMigrations; }
int current_schema_version() { return static_cast<int>(kMigrations.size()); }

}  // namespace siglab::db::detail
