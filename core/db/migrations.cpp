#include "db/migrations.hpp"

#include <array>

namespace siglab::db::detail {

namespace {
// Append new steps here (schemas/migrations/NNN_what.sql, embedded like the v1 schema).
constexpr std::array<Migration, 1> kMigrations{{
    {0, &schema_v1_sql},
}};
}  // namespace

std::span<const Migration> migrations() { return kMigrations; }
int current_schema_version() { return static_cast<int>(kMigrations.size()); }

}  // namespace siglab::db::detail
