// siglab query: one SQL statement against an experiment database opened read-only.
#include "cli_common.hpp"
#include "commands.hpp"

#include "db/experiment_db.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace siglab::cli {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

Command add_query_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("query", "Run one SQL query on an experiment database (opened read-only)");
  struct Options {
    std::string db = "siglab.db", sql;
    bool csv = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--db", o->db, "Database file")->capture_default_str();
  cmd->add_option("sql", o->sql, "The SQL, e.g. \"SELECT * FROM runs\"")->required();
  cmd->add_flag("--csv", o->csv, "Print CSV with a header row instead of a table");
  return {cmd, [o] {
            if (!std::filesystem::exists(o->db)) {
              std::cerr << "siglab query: " << o->db << ": no such database file\n";
              return kExitUsage;
            }
            try {
              auto db = db::Database::open(o->db, db::OpenMode::ReadOnly);
              sqlite3_stmt* raw = nullptr;
              const char* tail = nullptr;
              if (sqlite3_prepare_v2(db.handle(), o->sql.c_str(), -1, &raw, &tail) != SQLITE_OK) {
                std::cerr << "siglab query: " << o->db << ": " << sqlite3_errmsg(db.handle()) << "\n";
                return kExitUsage;
              }
              std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt(raw, sqlite3_finalize);
              const int columns = sqlite3_column_count(raw);
              std::vector<std::vector<std::string>> rows(1);
              for (int c = 0; c < columns; ++c) rows[0].push_back(sqlite3_column_name(raw, c));
              int rc;
              while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
                auto& row = rows.emplace_back();
                for (int c = 0; c < columns; ++c) {
                  const auto* text = sqlite3_column_text(raw, c);
                  row.push_back(text ? reinterpret_cast<const char*>(text) : (o->csv ? "" : "NULL"));
                }
              }
              if (rc != SQLITE_DONE) {
                std::cerr << "siglab query: " << o->db << ": " << sqlite3_errmsg(db.handle()) << "\n";
                return kExitUsage;
              }
              if (o->csv) {
                for (const auto& row : rows)
                  for (size_t c = 0; c < row.size(); ++c) std::cout << csv_field(row[c]) << (c + 1 < row.size() ? "," : "\n");
                return kExitOk;
              }
              std::vector<size_t> width(columns, 0);
              for (const auto& row : rows)
                for (int c = 0; c < columns; ++c) width[c] = std::max(width[c], std::min<size_t>(row[c].size(), 60));
              for (size_t r = 0; r < rows.size(); ++r) {
                for (int c = 0; c < columns; ++c) {
                  std::string cell = rows[r][c].size() > 60 ? rows[r][c].substr(0, 57) + "..." : rows[r][c];
                  cell.resize(width[c], ' ');
                  std::cout << cell << (c + 1 < columns ? "  " : "\n");
                }
                if (r == 0)
                  for (int c = 0; c < columns; ++c) std::cout << std::string(width[c], '-') << (c + 1 < columns ? "  " : "\n");
              }
              std::cout << "(" << rows.size() - 1 << " row" << (rows.size() == 2 ? "" : "s") << ")\n";
              return kExitOk;
            } catch (const std::exception& e) {
              std::cerr << "siglab query: " << e.what() << "\n";
              return kExitUsage;
            }
          }};
}

}  // namespace siglab::cli
