#include <siglab/report/table.hpp>

#include <cmath>
#include <cstdio>

namespace siglab::report {

Cell Cell::str(std::string s) {
  Cell c;
  c.kind = Kind::Text;
  c.text = std::move(s);
  return c;
}

Cell Cell::num(double v, int decimals) {
  if (std::isnan(v)) return missing();
  Cell c;
  c.kind = Kind::Number;
  c.number = v;
  c.decimals = decimals;
  return c;
}

Cell Cell::pct(double ratio, int decimals) {
  Cell c = num(ratio, decimals);
  c.percent = true;
  return c;
}

Cell Cell::opt(const std::optional<double>& v, int decimals) {
  return v ? num(*v, decimals) : missing();
}

Cell Cell::missing() { return Cell{}; }

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  // -0.0001 rounded to "-0.00" reads as a sign that is not there.
  if (s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) s.erase(0, 1);
  return s;
}

std::string Cell::html_text() const {
  switch (kind) {
    case Kind::Text: return text;
    case Kind::Missing: return "N/A";
    case Kind::Number: return percent ? fixed(100.0 * number, decimals) + "%" : fixed(number, decimals);
  }
  return {};
}

std::string Cell::csv_text() const {
  switch (kind) {
    case Kind::Text: return text;
    case Kind::Missing: return {};
    case Kind::Number: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", number);
      return buf;
    }
  }
  return {};
}

}  // namespace siglab::report
