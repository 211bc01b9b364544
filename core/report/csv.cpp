// --format csv: one file per table, RFC 4180 quoting, full-precision numbers; and --figures, one
// SVG file per plot, named the same safe way.
#include <siglab/report/report.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace siglab::report {
namespace {

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';  // a quote inside a quoted field is doubled
    q += c;
  }
  return q + "\"";
}

// Table ids carry experiment names; a file name must not (a '/' would point elsewhere).
std::string file_stem(const std::string& id) {
  std::string s = id;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return s.empty() || s[0] == '.' ? "_" + s : s;
}

}  // namespace

namespace {

// One file per item in dir: <safe stem of its id><ext>, its body written by `write`. Returns the
// paths; a file that cannot be written is an error naming it.
template <class Item, class Write>
std::vector<std::string> write_each(const std::vector<Item>& items, const std::string& dir, const char* ext,
                                    Write write) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  for (const auto& item : items) {
    // Ids hold experiment and group names (spaces, '+', '/'): the stem keeps letters, digits, _ - .
    const std::string path = (std::filesystem::path(dir) / (file_stem(item.id) + ext)).string();
    std::ofstream out(path, std::ios::binary);
    write(out, item);
    if (!out) throw std::runtime_error(path + ": cannot write");
    written.push_back(path);
  }
  return written;
}

}  // namespace

std::vector<std::string> write_figures(const Report& r, const std::string& dir) {
  return write_each(r.figures, dir, ".svg", [](std::ostream& out, const Figure& f) { out << f.svg; });
}

std::vector<std::string> write_csv(const Report& r, const std::string& dir) {
  return write_each(r.tables, dir, ".csv", [](std::ostream& out, const Table& t) {
    for (size_t c = 0; c < t.columns.size(); ++c) out << (c ? "," : "") << quoted(t.columns[c]);
    out << "\n";
    for (const auto& row : t.rows) {
      for (size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << quoted(row[c].csv_text());
      out << "\n";
    }
  });
}

}  // namespace siglab::report
