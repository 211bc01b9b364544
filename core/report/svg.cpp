#include <siglab/report/svg.hpp>

#include <siglab/report/html.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace siglab::report {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  // A flat or empty range still needs an axis: widen it around its value.
  void ensure_width() {
    if (empty()) lo = 0, hi = 1;
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
      const double pad = std::abs(lo) > 0 ? 0.1 * std::abs(lo) : 1.0;
      lo -= pad;
      hi += pad;
    }
  }
};

// Data to pixels for one plot area.
struct Frame {
  double left, top, width, height;
  Range x, y;
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double py(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
};

std::string polyline(const std::vector<std::pair<double, double>>& pts, const std::string& color,
                     const char* dash) {
  if (pts.empty()) return {};
  // A lone point (one eval round, or one between NaNs) would draw nothing as a polyline.
  if (pts.size() == 1)
    return "<circle cx=\"" + num(pts[0].first) + "\" cy=\"" + num(pts[0].second) + "\" r=\"2.5\" fill=\"" +
           escape(color) + "\"/>\n";
  std::string s = "<polyline fill=\"none\" stroke=\"" + escape(color) + "\" stroke-width=\"1.8\"";
  if (dash) s += std::string(" stroke-dasharray=\"") + dash + "\"";
  s += " points=\"";
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i) s += ' ';
    s += num(pts[i].first);
    s += ',';
    s += num(pts[i].second);
  }
  return s + "\"/>\n";
}

// The band as one polygon per run of points where both bounds are known.
std::string band(const Line& l, const Frame& f) {
  std::string s;
  std::vector<size_t> run;
  auto emit = [&] {
    if (run.size() >= 2) {
      s += "<polygon fill=\"" + escape(l.color) + "\" fill-opacity=\"0.18\" stroke=\"none\" points=\"";
      for (size_t i : run) s += num(f.px(l.x[i])) + "," + num(f.py(l.hi[i])) + " ";
      for (auto it = run.rbegin(); it != run.rend(); ++it) s += num(f.px(l.x[*it])) + "," + num(f.py(l.lo[*it])) + " ";
      s.back() = '"';
      s += "/>\n";
    }
    run.clear();
  };
  for (size_t i = 0; i < l.x.size() && i < l.lo.size() && i < l.hi.size(); ++i) {
    if (std::isfinite(l.lo[i]) && std::isfinite(l.hi[i]) && std::isfinite(l.y[i])) run.push_back(i);
    else emit();
  }
  emit();
  return s;
}

// The line as polylines: broken at NaN, solid up to dotted_from and dotted from the last point
// at or before it (so the two parts join).
std::string line(const Line& l, const Frame& f) {
  std::string s;
  const char* base = l.dashed ? "6,3" : nullptr;
  std::vector<std::pair<double, double>> solid, dotted;
  auto emit = [&] {
    s += polyline(solid, l.color, base);
    s += polyline(dotted, l.color, "1.5,3");
    solid.clear();
    dotted.clear();
  };
  for (size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
    if (!std::isfinite(l.y[i]) || !std::isfinite(l.x[i])) {
      emit();
      continue;
    }
    const std::pair<double, double> p{f.px(l.x[i]), f.py(l.y[i])};
    if (std::isnan(l.dotted_from) || l.x[i] <= l.dotted_from) {
      solid.push_back(p);
    } else {
      if (dotted.empty() && !solid.empty()) dotted.push_back(solid.back());
      dotted.push_back(p);
    }
  }
  emit();
  return s;
}

}  // namespace

const char* palette(size_t i) {
  static const char* const kColors[] = {"#4e79a7", "#e15759", "#59a14f", "#f28e2b", "#b07aa1",
                                        "#76b7b2", "#edc948", "#ff9da7", "#9c755f", "#bab0ac"};
  return kColors[i % (sizeof kColors / sizeof kColors[0])];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo) || target < 1) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double frac = raw / mag;
  const double step = (frac < 1.5 ? 1 : frac < 3.5 ? 2 : frac < 7.5 ? 5 : 10) * mag;
  std::vector<double> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

std::string tick_label(double v, double step) {
  const char* suffix = "";
  double scale = 1;
  // The step decides, so that all labels of an axis share one unit.
  if (std::abs(step) >= 1e5) scale = 1e6, suffix = "M";
  else if (std::abs(step) >= 1e3) scale = 1e3, suffix = "k";
  const double s = step / scale;
  const int decimals = s >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(s) - 1e-9));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f%s", std::max(0, decimals), v / scale, v == 0 ? "" : suffix);
  return buf;
}

std::string Plot::svg(int width, int height) const {
  // Legend rows first: they decide the height below the axes.
  struct Entry { std::string label, color; bool dashed; double w; };
  std::vector<Entry> entries;
  for (const auto& l : lines)
    if (!l.label.empty()) entries.push_back({l.label, l.color, l.dashed, 34.0 + 6.6 * l.label.size()});
  std::vector<std::vector<Entry>> rows;
  double row_w = 0;
  for (auto& e : entries) {
    if (rows.empty() || row_w + e.w > width - 70) rows.emplace_back(), row_w = 0;
    rows.back().push_back(e);
    row_w += e.w;
  }
  const double legend_h = 18.0 * rows.size();
  const double total_h = height + legend_h;

  Frame f{64, 30, width - 64.0 - 18.0, height - 30.0 - 46.0, {}, {}};
  for (const auto& l : lines) {
    for (double v : l.x) f.x.add(v);
    for (double v : l.y) f.y.add(v);
    for (size_t i = 0; i < l.lo.size() && i < l.hi.size(); ++i) f.y.add(l.lo[i]), f.y.add(l.hi[i]);
  }
  for (const auto& m : vlines) f.x.add(m.at);
  for (const auto& m : hlines) f.y.add(m.at);
  const bool no_data = f.x.empty();
  if (x_min && !no_data) f.x.lo = std::min(f.x.lo, *x_min);
  f.x.ensure_width();
  if (y_range) {
    f.y.lo = y_range->first, f.y.hi = y_range->second;
  } else {
    f.y.ensure_width();
    const double pad = 0.05 * (f.y.hi - f.y.lo);
    f.y.lo -= pad, f.y.hi += pad;
  }

  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                  num(total_h) + "\" viewBox=\"0 0 " + std::to_string(width) + " " + num(total_h) +
                  "\" font-family=\"DejaVu Sans,Helvetica,Arial,sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  s += "<text x=\"" + num(width / 2.0) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" +
       escape(title) + "</text>\n";
  if (!note.empty())
    s += "<text x=\"" + num(width / 2.0) + "\" y=\"29\" text-anchor=\"middle\" font-size=\"10\" fill=\"#b00\">" +
         escape(note) + "</text>\n";

  // Grid and tick labels.
  const auto xt = nice_ticks(f.x.lo, f.x.hi, 6), yt = nice_ticks(f.y.lo, f.y.hi, 5);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  const double bottom = f.top + f.height, right = f.left + f.width;
  for (double v : xt) {
    const double x = f.px(v);
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(f.top) + "\" x2=\"" + num(x) + "\" y2=\"" + num(bottom) +
         "\" stroke=\"#eee\"/>\n<text x=\"" + num(x) + "\" y=\"" + num(bottom + 14) + "\" text-anchor=\"middle\">" +
         tick_label(v, xstep) + "</text>\n";
  }
  for (double v : yt) {
    const double y = f.py(v);
    s += "<line x1=\"" + num(f.left) + "\" y1=\"" + num(y) + "\" x2=\"" + num(right) + "\" y2=\"" + num(y) +
         "\" stroke=\"#eee\"/>\n<text x=\"" + num(f.left - 5) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\">" +
         tick_label(v, ystep) + "</text>\n";
  }
  s += "<path d=\"M" + num(f.left) + "," + num(f.top) + " V" + num(bottom) + " H" + num(right) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  s += "<text x=\"" + num(f.left + f.width / 2) + "\" y=\"" + num(bottom + 32) + "\" text-anchor=\"middle\">" +
       escape(xlabel) + "</text>\n";
  s += "<text transform=\"translate(14," + num(f.top + f.height / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
       escape(ylabel) + "</text>\n";
  if (no_data)
    s += "<text x=\"" + num(f.left + f.width / 2) + "\" y=\"" + num(f.top + f.height / 2) +
         "\" text-anchor=\"middle\" fill=\"#999\">no data</text>\n";

  // Data, clipped to the plot area so that a fixed y range cannot spill over the labels.
  const std::string clip = "clip-" + escape(id);
  s += "<clipPath id=\"" + clip + "\"><rect x=\"" + num(f.left) + "\" y=\"" + num(f.top - 2) + "\" width=\"" +
       num(f.width) + "\" height=\"" + num(f.height + 4) + "\"/></clipPath>\n<g clip-path=\"url(#" + clip + ")\">\n";
  for (const auto& l : lines) s += band(l, f);
  for (const auto& l : lines) s += line(l, f);
  for (const auto& m : hlines) {
    const double y = f.py(m.at);
    s += "<line x1=\"" + num(f.left) + "\" y1=\"" + num(y) + "\" x2=\"" + num(right) + "\" y2=\"" + num(y) +
         "\" stroke=\"" + escape(m.color) + "\" stroke-dasharray=\"8,4\"/>\n<text x=\"" + num(right - 4) + "\" y=\"" +
         num(y - 4) + "\" text-anchor=\"end\" fill=\"" + escape(m.color) + "\">" + escape(m.label) + "</text>\n";
  }
  for (size_t i = 0; i < vlines.size(); ++i) {
    const Marker& m = vlines[i];
    const double x = f.px(m.at);
    const double label_y = f.top + 10 + 11 * static_cast<double>(i % 4);  // staggered: switches often coincide
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(f.top) + "\" x2=\"" + num(x) + "\" y2=\"" + num(bottom) +
         "\" stroke=\"" + escape(m.color) + "\" stroke-dasharray=\"4,3\"/>\n<text x=\"" + num(x + 3) + "\" y=\"" +
         num(label_y) + "\" fill=\"" + escape(m.color) + "\">" + escape(m.label) + "</text>\n";
  }
  s += "</g>\n";

  // Legend.
  double y = height + 4;
  for (const auto& row : rows) {
    double x = f.left;
    for (const auto& e : row) {
      s += "<line x1=\"" + num(x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 24) + "\" y2=\"" + num(y) +
           "\" stroke=\"" + escape(e.color) + "\" stroke-width=\"3\"" + (e.dashed ? " stroke-dasharray=\"6,3\"" : "") +
           "/>\n<text x=\"" + num(x + 29) + "\" y=\"" + num(y + 4) + "\">" + escape(e.label) + "</text>\n";
      x += e.w;
    }
    y += 18;
  }
  return s + "</svg>\n";
}

}  // namespace siglab::report
