// A report table: named columns and typed cells. The HTML shows cells rounded for reading
// (N/A for a missing value, the paper's notation); the CSV keeps full precision for re-analysis.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace siglab::report {

struct Cell {
  enum class Kind { Text, Number, Missing };
  Kind kind = Kind::Missing;
  std::string text;       // Text
  double number = 0.0;    // Number, as stored (a ratio stays a ratio, also in the CSV)
  int decimals = 0;       // digits after the point in the HTML
  bool percent = false;   // HTML shows 100 * number with a % sign

  static Cell str(std::string s);
  static Cell num(double v, int decimals = 0);       // NaN becomes Missing
  static Cell pct(double ratio, int decimals = 2);   // 0.3505 -> "35.05%"
  static Cell opt(const std::optional<double>& v, int decimals = 0);
  static Cell missing();

  std::string html_text() const;  // unescaped display text
  std::string csv_text() const;   // full precision (%.17g), empty when missing
};

struct Table {
  std::string id;       // file stem of the CSV and the HTML anchor, e.g. "reduction_ratio"
  std::string title;
  std::string caption;  // how the numbers were made (source view, rule)
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
};

// "%.Nf" of v, with thousands left unseparated so a reader can paste a number into SQL.
std::string fixed(double v, int decimals);

}  // namespace siglab::report
