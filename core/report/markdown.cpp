// --format md: every table as a GitHub-flavoured Markdown table under its title, for pasting into
// (or regenerating a part of) a results document. Numbers are shown as the HTML shows them.
#include <siglab/report/report.hpp>

#include <algorithm>

namespace siglab::report {
namespace {

// A cell's text with the characters that would end a cell or a row made inert.
std::string md_cell(const std::string& text) {
  std::string s;
  for (char c : text) {
    if (c == '|') s += "\\|";
    else if (c == '\n' || c == '\r') s += ' ';
    else s += c;
  }
  return s;
}

}  // namespace

std::string markdown_table(const Table& t) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on `" " + s + " |"`.
  std::string s = "### ";
  s.append(md_cell(t.title)).append("\n\n");
  if (!t.caption.empty()) s.append(md_cell(t.caption)).append("\n\n");
  if (t.rows.empty()) return s.append("(no rows)\n\n");
  s.append("|");
  for (const auto& c : t.columns) s.append(" ").append(md_cell(c)).append(" |");
  s.append("\n|");
  for (size_t i = 0; i < t.columns.size(); ++i) s.append("---|");
  s.append("\n");
  for (const auto& row : t.rows) {
    s.append("|");
    for (const auto& cell : row) s.append(" ").append(md_cell(cell.html_text())).append(" |");
    s.append("\n");
  }
  return s.append("\n");
}

std::string render_markdown(const Report& r, const std::vector<std::string>& only) {
  std::string s;
  for (const auto& t : r.tables)
    if (only.empty() || std::find(only.begin(), only.end(), t.id) != only.end()) s += markdown_table(t);
  return s;
}

}  // namespace siglab::report
