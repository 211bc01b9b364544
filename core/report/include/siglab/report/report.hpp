// siglab report: one self-contained HTML page (or a folder of CSV files) from an experiment
// database: learning curves, SIG's loss and switch statistics, the paper's table 2 and ablations,
// rliable aggregates, and the run list with config differences and the compute split.
#pragma once

#include <siglab/report/data.hpp>
#include <siglab/report/html.hpp>
#include <siglab/report/paper_table.hpp>
#include <siglab/report/table.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace siglab::report {

struct Options {
  std::optional<std::string> experiment;  // only this experiment's runs
  double smooth = 0.0;                    // debiased EMA weight for the curves, in [0, 1)
  int resamples = 2000;                   // stratified bootstrap replicates
  uint64_t seed = 2021;                   // bootstrap seed: the same report every time
  std::optional<PaperTable> paper;        // --paper: published numbers to set beside the cells
  std::optional<int64_t> budget;          // --budget: the head-to-head section stops at this many env steps
};

// A plot of the report as a standalone SVG file (--figures): id = its file stem, e.g. "success-lift".
struct Figure {
  std::string id, svg;
};

struct Report {
  std::vector<Section> sections;
  std::vector<Table> tables;  // every table of the report, in order, for --format csv
  std::vector<Figure> figures;  // every plot, in order, for --figures
};

Report build_report(const ReportData& d, const Options& o);
std::string render_html(const ReportData& d, const Options& o, const Report& r);
// One DIR/<table id>.csv per table (header row, full precision; characters other than letters,
// digits, '_', '-', '.' in the id become '_'). Returns the paths written.
std::vector<std::string> write_csv(const Report& r, const std::string& dir);
// One DIR/<plot id>.svg per figure (the id made a safe file name as for the CSV). Returns the paths.
std::vector<std::string> write_figures(const Report& r, const std::string& dir);
// One Markdown table (title, caption, header, rows as the HTML rounds them), and every table of
// the report in order, or only those whose id is in `only`.
std::string markdown_table(const Table& t);
std::string render_markdown(const Report& r, const std::vector<std::string>& only = {});

}  // namespace siglab::report
