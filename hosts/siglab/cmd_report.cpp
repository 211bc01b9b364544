// siglab report: an HTML page (or CSV files) of an experiment database, opened read-only.
#include "cli_common.hpp"
#include "commands.hpp"

#include <siglab/db/experiment_db.hpp>
#include <siglab/report/report.hpp>
#include <siglab/run/json_text.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace siglab::cli {

Command add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report", "Write a self-contained HTML report (curves, table 2, ablations, IQM, runs) or CSV tables");
  struct Options {
    std::string db, out, format = "html", experiment, paper, figures;
    std::vector<std::string> tables;
    report::Options report;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--db", o->db, "Experiment database file")->required();
  cmd->add_option("--experiment", o->experiment, "Only this experiment's runs (default: all)");
  cmd->add_option("--out", o->out,
                  "Output: the HTML file (default report.html), the CSV folder (default report_csv), or the "
                  "Markdown file (default report.md)");
  cmd->add_option("--format", o->format, "html, csv or md (Markdown tables)")
      ->check(CLI::IsMember({"html", "csv", "md"}))
      ->capture_default_str();
  cmd->add_option("--paper", o->paper,
                  "Published numbers (JSON) to set beside every cell, with a verdict per row, e.g. "
                  "experiments/paper/table2.paper.json");
  cmd->add_option("--figures", o->figures, "Also write every plot as DIR/<plot id>.svg (for documents)");
  cmd->add_option("--tables", o->tables, "With --format md: only these tables (ids, e.g. cells run_results)");
  cmd->add_option("--smooth", o->report.smooth, "Debiased EMA weight for the curves, 0 = none (TensorBoard's slider)")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
  cmd->add_option("--bootstrap", o->report.resamples, "Stratified bootstrap replicates for the IQM intervals")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--budget", o->report.budget,
                  "Generators head to head: only evaluations up to this many env steps (runs of other lengths "
                  "compared at an equal budget)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--bootstrap-seed", o->report.seed, "Seed of the bootstrap (the report is reproducible)")
      ->capture_default_str();
  return {cmd, [o] {
            if (!std::filesystem::exists(o->db)) {
              std::cerr << "siglab report: " << o->db << ": no such database file\n";
              return kExitUsage;
            }
            if (!o->experiment.empty()) o->report.experiment = o->experiment;
            const bool csv = o->format == "csv", md = o->format == "md";
            const std::string out = !o->out.empty() ? o->out : csv ? "report_csv" : md ? "report.md" : "report.html";
            try {
              // The CSV folder may exist (its tables are replaced); a file in its place is checked.
              if (!csv || (std::filesystem::exists(out) && !std::filesystem::is_directory(out)))
                refuse_overwrite("--out", out, {o->db});
              if (!o->paper.empty()) o->report.paper = report::parse_paper_table(run::load_json_file(o->paper), o->paper);
              auto db = db::Database::open(o->db, db::OpenMode::ReadOnly);
              const auto data = report::load(db, o->report.experiment);
              if (o->report.experiment && data.runs.empty()) {
                std::cerr << "siglab report: " << o->db << ": no runs in experiment '" << *o->report.experiment
                          << "'\n";
                return kExitUsage;
              }
              const auto rep = report::build_report(data, o->report);
              if (!o->figures.empty()) {
                const auto files = report::write_figures(rep, o->figures);
                std::cout << "siglab report: " << files.size() << " figures (SVG) in " << o->figures << "\n";
              }
              if (csv) {
                const auto files = report::write_csv(rep, out);
                std::cout << "siglab report: " << files.size() << " CSV tables in " << out << "\n";
                return kExitOk;
              }
              if (md) {
                for (const auto& id : o->tables) {
                  bool known = false;
                  for (const auto& t : rep.tables) known = known || t.id == id;
                  if (!known) {
                    std::cerr << "siglab report: --tables: no table '" << id << "' in this report (--format csv lists them)\n";
                    return kExitUsage;
                  }
                }
              }
              std::ofstream f(out, std::ios::binary);
              f << (md ? report::render_markdown(rep, o->tables) : report::render_html(data, o->report, rep));
              if (!f) {
                std::cerr << "siglab report: " << out << ": cannot write\n";
                return kExitUsage;
              }
              std::cout << "siglab report: " << data.runs.size() << " runs -> " << out << "\n";
              return kExitOk;
            } catch (const std::exception& e) {
              std::cerr << "siglab report: " << e.what() << "\n";
              return kExitUsage;
            }
          }};
}

}  // namespace siglab::cli
