// Test helper: reads back what siglab report wrote, without an HTML library: the cells of a
// <table id=...>, tag counts, and the points of every polyline.
#pragma once

#include <string>
#include <vector>

namespace siglab::test {

inline std::string unescape(std::string s) {
  const std::pair<const char*, const char*> kEntities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : kEntities)
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::string(from).size(), to);
  return s;
}

// Body rows of the table with this id, each cell's text unescaped; empty when there is no such table.
inline std::vector<std::vector<std::string>> table_rows(const std::string& html, const std::string& id) {
  std::vector<std::vector<std::string>> rows;
  const size_t start = html.find("<table id=\"" + id + "\">");
  if (start == std::string::npos) return rows;
  const size_t body = html.find("<tbody>", start), end = html.find("</table>", start);
  for (size_t tr = html.find("<tr>", body); tr != std::string::npos && tr < end; tr = html.find("<tr>", tr + 1)) {
    const size_t tr_end = html.find("</tr>", tr);
    auto& row = rows.emplace_back();
    for (size_t td = html.find("<td", tr); td != std::string::npos && td < tr_end; td = html.find("<td", td + 1)) {
      const size_t open_end = html.find('>', td) + 1;
      row.push_back(unescape(html.substr(open_end, html.find("</td>", open_end) - open_end)));
    }
  }
  return rows;
}

inline size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// The points="..." attribute of every <polyline>, in order.
inline std::vector<std::string> polyline_points(const std::string& html) {
  std::vector<std::string> out;
  for (size_t at = html.find("<polyline"); at != std::string::npos; at = html.find("<polyline", at + 1)) {
    const size_t p = html.find("points=\"", at) + 8;
    out.push_back(html.substr(p, html.find('"', p) - p));
  }
  return out;
}

}  // namespace siglab::test
