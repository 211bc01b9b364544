// siglab merge OUT.db IN.db...: gathers per-run database files (a sweep's cells, a Slurm array's
// results) into one. One transaction per input file; idempotent by run_uuid; the result is
// checked with integrity_check and foreign_key_check before the command reports success.
#include "cli_common.hpp"
#include "commands.hpp"

#include <siglab/db/merge.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace siglab::cli {

int merge_into(const std::string& out, const std::vector<std::string>& inputs, bool quiet) {
  std::unique_ptr<db::Database> target;
  try {
    // The target is a database by design, but never one of the inputs.
    for (const auto& in : inputs) {
      std::error_code ec;
      if (std::filesystem::equivalent(out, in, ec))
        throw std::runtime_error(out + ": is also given as an input; merge into a separate file");
    }
    target = std::make_unique<db::Database>(db::Database::open(out));
  } catch (const std::exception& e) {
    std::cerr << "siglab merge: " << e.what() << "\n";
    return kExitUsage;
  }
  db::MergeStats total;
  int failed_files = 0;
  for (const auto& in : inputs) {
    try {
      total += db::merge_file(*target, in);
    } catch (const std::exception& e) {
      // One unreadable file does not spoil the others; each is its own transaction.
      std::cerr << "siglab merge: " << e.what() << "\n";
      ++failed_files;
    }
  }
  const auto problems = db::integrity_problems(*target);
  for (const auto& p : problems) std::cerr << "siglab merge: " << out << ": " << p << "\n";
  if (!quiet) {
    std::printf("merged %zu file(s) into %s: %lld run(s) added, %lld already present, %lld finished sweep cell(s) "
                "already finished there skipped; %lld points, %lld events, %lld episodes, %lld timings%s\n",
                inputs.size() - size_t(failed_files), out.c_str(), (long long)total.runs_added,
                (long long)total.runs_present, (long long)total.cells_present, (long long)total.scalar_points,
                (long long)total.events,
                (long long)total.episodes, (long long)total.timings,
                problems.empty() ? "; integrity and foreign keys ok" : "");
  }
  if (!problems.empty()) return kExitRunFailed;
  return failed_files > 0 ? kExitUsage : kExitOk;
}

Command add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "Merge per-run database files into one (idempotent by run_uuid)");
  struct Options {
    std::string out;
    std::vector<std::string> inputs;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("out", o->out, "Target database (created if missing)")->required();
  cmd->add_option("inputs", o->inputs, "Database files to merge into it")->required();
  cmd->add_flag("--quiet", o->quiet, "No summary line");
  return {cmd, [o] { return merge_into(o->out, o->inputs, o->quiet); }};
}

}  // namespace siglab::cli
