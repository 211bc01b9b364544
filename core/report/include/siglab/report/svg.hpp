// SVG line plots drawn directly (no plotting library, no script): axes with round ticks, mean
// lines, shaded bands, dotted tails, vertical and horizontal markers and a legend. Output is
// byte-stable for the same input, so a report can be diffed.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace siglab::report {

struct Line {
  std::string label{};  // legend text; empty = not in the legend
  std::string color{};
  std::vector<double> x{}, y{};     // NaN y breaks the line
  std::vector<double> lo{}, hi{};   // band (same length as x) or empty; NaN points are skipped
  double dotted_from = std::numeric_limits<double>::quiet_NaN();  // x where the line turns dotted
  bool dashed = false;
};

struct Marker {
  double at = 0;       // x of a vertical marker, y of a horizontal one
  std::string color{};
  std::string label;   // drawn beside the marker
};

struct Plot {
  std::string id = "plot";  // unique within the page (names the clip path)
  std::string title{}, xlabel{}, ylabel{};
  std::optional<std::pair<double, double>> y_range{};  // fixed y axis (success rate: 0..1)
  std::optional<double> x_min{};                       // start the x axis here (timesteps: 0)
  std::vector<Line> lines{};
  std::vector<Marker> vlines{}, hlines{};
  std::string note{};  // a line under the title, e.g. how many points were not finite

  std::string svg(int width = 600, int height = 340) const;
};

// About `target` round tick values (1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 5);
// A tick label with the digits the step needs; 25000 -> "25k", 1500000 -> "1.5M".
std::string tick_label(double v, double step);
// The i-th colour of a colour-blind-safe palette (Tableau 10), cycling.
const char* palette(size_t i);

}  // namespace siglab::report
