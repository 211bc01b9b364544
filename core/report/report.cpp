#include <siglab/report/report.hpp>

#include <siglab/report/sections.hpp>

namespace siglab::report {

std::string figure(Report& r, const Plot& p, int width, int height, const std::string& name) {
  r.figures.push_back({name, p.svg(width, height)});
  return r.figures.back().svg;
}

Report build_report(const ReportData& d, const Options& o) {
  Report r;
  add_curves_section(d, o, r);
  add_losses_section(d, o, r);
  add_interaction_section(d, o, r);
  add_aggregate_section(d, o, r);
  add_runs_section(d, o, r);
  add_cells_section(d, o, r);
  add_generators_section(d, o, r);
  return r;
}

std::string render_html(const ReportData& d, const Options& o, const Report& r) {
  size_t finished = 0;
  for (const auto& run : d.runs) finished += run.finished();
  std::string note = "Database <code>" + escape(d.db_path) + "</code>, experiment " +
                     (o.experiment ? "<code>" + escape(*o.experiment) + "</code>" : std::string("(all)")) + ": " +
                     std::to_string(d.runs.size()) + " runs, " + std::to_string(finished) + " finished. Made by " +
                     "<code>siglab report</code>; every table is also available with <code>--format csv</code>.";
  const std::string title = "siglab report" + (o.experiment ? ": " + *o.experiment : std::string());
  return html_document(title, note, r.sections);
}

}  // namespace siglab::report
