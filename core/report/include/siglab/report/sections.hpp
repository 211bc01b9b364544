// The report's sections, one builder each. A builder appends its Section to r.sections and every
// table it makes (also those shown only in the CSV export) to r.tables.
#pragma once

#include <siglab/report/curves.hpp>
#include <siglab/report/report.hpp>
#include <siglab/report/svg.hpp>

namespace siglab::report {

void add_curves_section(const ReportData& d, const Options& o, Report& r);       // 1. eval curves
void add_losses_section(const ReportData& d, const Options& o, Report& r);       // 2. L_ssg, sigma_t
void add_interaction_section(const ReportData& d, const Options& o, Report& r);  // 3. table 2, ablations
void add_aggregate_section(const ReportData& d, const Options& o, Report& r);    // 4. IQM, profiles
void add_runs_section(const ReportData& d, const Options& o, Report& r);         // 5. runs, configs, time
void add_cells_section(const ReportData& d, const Options& o, Report& r);        // 6. per cell and per run
void add_generators_section(const ReportData& d, const Options& o, Report& r);   // 7. generators head to head

// The plot's SVG, also kept in r.figures for --figures as <name>.svg ("success-lift"; plot ids are
// numbered for the page and would not say what a file shows).
std::string figure(Report& r, const Plot& p, int width, int height, const std::string& name);

// How --smooth was applied, for the captions ("none" or the weight and rule).
std::string smoothing_text(const Options& o);

// A long-format curve table: env, group, metric, timestep, n, mean, stderr.
Table curve_table(std::string id, std::string title);
void append_curve_rows(Table& t, const std::string& env, const std::string& group, const std::string& metric,
                       const SeriesStats& s);

}  // namespace siglab::report
