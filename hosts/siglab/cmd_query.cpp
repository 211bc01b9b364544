// siglab query: one SQL statement against an experiment database opened read-only.
#include "cli_common.hpp"
#include "commands.hpp"

#include <siglab/db/experiment_db.hpp>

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

const std::string kReadOnly =
    "siglab query only reads, and this statement would write; to change a database use the sqlite3 shell on a copy";

// Why the statement is not run, or "": query runs exactly one statement, and only one that reads
// (VACUUM INTO, a write or a second statement after the first would otherwise run or be dropped
// without a word).
std::string refuse_statement(sqlite3* db, sqlite3_stmt* stmt, const char* tail) {
  if (stmt == nullptr) return "the SQL holds no statement";
  sqlite3_stmt* next = nullptr;
  const char* rest = nullptr;
  // Whitespace, comments and a final ';' prepare to no statement; anything else is a second one.
  const int rc = sqlite3_prepare_v2(db, tail, -1, &next, &rest);
  const bool more = rc != SQLITE_OK || next != nullptr;
  sqlite3_finalize(next);
  if (more) {
    std::string second(tail);
    second = second.substr(second.find_first_not_of(" \t\r\n;"));
    if (second.size() > 40) second = second.substr(0, 37) + "...";
    return "one statement at a time: the SQL goes on after the first with \"" + second + "\"";
  }
  if (!sqlite3_stmt_readonly(stmt)) return kReadOnly;
  return {};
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
              if (const std::string refused = refuse_statement(db.handle(), raw, tail); !refused.empty()) {
                std::cerr << "siglab query: " << refused << "\n";
                return kExitUsage;
              }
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
                std::cerr << "siglab query: " << o->db << ": "
                          << ((rc & 0xff) == SQLITE_READONLY ? kReadOnly : std::string(sqlite3_errmsg(db.handle()))) << "\n";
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
