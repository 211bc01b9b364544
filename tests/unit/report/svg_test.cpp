// core/report/svg and html: ticks, labels, lines, bands, dotted tails, escaping.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <siglab/report/curves.hpp>
#include <siglab/report/html.hpp>
#include <siglab/report/svg.hpp>

using namespace siglab::report;

namespace {
size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("nice ticks are 1, 2 or 5 times a power of ten", "[report][svg]") {
  CHECK(nice_ticks(0, 1, 5) == std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1});
  CHECK(nice_ticks(0, 3000, 6) == std::vector<double>{0, 500, 1000, 1500, 2000, 2500, 3000});
  CHECK(nice_ticks(-1300, -200, 5) == std::vector<double>{-1200, -1000, -800, -600, -400, -200});
}

TEST_CASE("tick labels use k and M for large steps", "[report][svg]") {
  CHECK(tick_label(25000, 5000) == "25k");
  CHECK(tick_label(1500000, 500000) == "1.5M");
  CHECK(tick_label(0.2, 0.2) == "0.2");
  CHECK(tick_label(0.25, 0.05) == "0.25");
  CHECK(tick_label(0, 5000) == "0");
  CHECK(tick_label(-400, 200) == "-400");
}

TEST_CASE("a plot draws the band, a solid line turning dotted, markers and an escaped legend", "[report][svg]") {
  Plot p{.id = "t", .title = "lift: a <b>&"};
  p.lines.push_back({.label = "sac + sig", .color = "#123456", .x = {0, 1, 2, 3}, .y = {0, 0.5, 0.7, 0.9},
                     .lo = {0, 0.4, 0.6, 0.8}, .hi = {0, 0.6, 0.8, 1.0}, .dotted_from = 1.5});
  p.vlines.push_back({1.5, "#123456", "switch"});
  p.hlines.push_back({0.8, "#c00", "eps = 0.800"});
  const std::string s = p.svg();
  CHECK(count(s, "<svg") == 1);
  CHECK(count(s, "<polygon") == 1);
  CHECK(count(s, "<polyline") == 2);                       // solid part, dotted part
  CHECK(count(s, "stroke-dasharray=\"1.5,3\"") == 1);     // the dotted tail
  CHECK(s.find("lift: a &lt;b&gt;&amp;") != std::string::npos);
  CHECK(s.find("switch") != std::string::npos);
  CHECK(s.find("eps = 0.800") != std::string::npos);
  CHECK(s.find("sac + sig") != std::string::npos);
  CHECK(s == p.svg());  // byte-stable
}

TEST_CASE("a NaN breaks a line, a lone point is a dot, an empty plot says so", "[report][svg]") {
  Plot p;
  p.lines.push_back({.label = "x", .color = "#000", .x = {0, 1, 2, 3}, .y = {1, std::nan(""), 2, 3}});
  CHECK(count(p.svg(), "<polyline") == 1);  // the points 2, 3
  CHECK(count(p.svg(), "<circle") == 1);    // the lone first point
  Plot empty;
  CHECK(empty.svg().find("no data") != std::string::npos);
}

TEST_CASE("escape makes any database text inert in HTML", "[report][html]") {
  CHECK(escape("<script>alert('x')</script> & \"q\"") ==
        "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;q&quot;");
}

TEST_CASE("tables show N/A for missing values and percentages, CSV keeps full precision", "[report][html]") {
  Table t{"t", "T", "c", {"a", "b", "c"}, {{Cell::str("x<y"), Cell::pct(0.35051), Cell::missing()}}};
  const std::string h = html_table(t);
  CHECK(h.find("<td>x&lt;y</td>") != std::string::npos);
  CHECK(h.find("<td class=\"n\">35.05%</td>") != std::string::npos);
  CHECK(h.find("<td class=\"na\">N/A</td>") != std::string::npos);
  CHECK(Cell::pct(0.35051).csv_text() == "0.35050999999999999");
  CHECK(Cell::num(-0.0001, 2).html_text() == "0.00");
  CHECK(Cell::num(std::nan("")).kind == Cell::Kind::Missing);
}

TEST_CASE("a -Inf point is skipped and counted, not a blank curve", "[report][svg]") {
  const double inf = std::numeric_limits<double>::infinity();
  // Two runs; one has a -Inf return at t=2. With smoothing a single -Inf used to poison every
  // later point of its run, and the mean over runs with it: the plot came out empty.
  const std::vector<std::vector<Point>> runs = {{{1, -10}, {2, -inf}, {3, -8}}, {{1, -12}, {2, -9}, {3, -7}}};
  for (double smooth : {0.0, 0.6}) {
    const SeriesStats s = aggregate(runs, smooth);
    CHECK(s.not_finite == 1);
    REQUIRE(s.t == std::vector<double>{1, 2, 3});
    CHECK(s.n == std::vector<int>{2, 1, 2});
    for (double m : s.mean) CHECK(std::isfinite(m));
  }
  Plot p;
  p.title = "returns";
  p.note = "1 points not finite (NaN or +-Inf): not drawn";
  p.lines.push_back({"a", "#000", {1, 2, 3}, {-10, -9, -8}});
  const std::string svg = p.svg();
  CHECK(count(svg, "not finite") == 1);
  CHECK(count(svg, "<polyline") == 1);
}
