#include <siglab/report/html.hpp>

namespace siglab::report {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_table(const Table& t) {
  std::string h = "<h3>" + escape(t.title) + "</h3>\n";
  if (!t.caption.empty()) h += "<p class=\"cap\">" + escape(t.caption) + "</p>\n";
  h += "<div class=\"tw\"><table id=\"" + escape(t.id) + "\">\n<thead><tr>";
  for (const auto& c : t.columns) h += "<th>" + escape(c) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    h += "<tr>";
    for (const auto& cell : row) {
      const char* cls = cell.kind == Cell::Kind::Number ? " class=\"n\""
                        : cell.kind == Cell::Kind::Missing ? " class=\"na\"" : "";
      h += std::string("<td") + cls + ">" + escape(cell.html_text()) + "</td>";
    }
    h += "</tr>\n";
  }
  if (t.rows.empty())
    h += "<tr><td class=\"na\" colspan=\"" + std::to_string(t.columns.size()) + "\">no rows</td></tr>\n";
  return h + "</tbody></table></div>\n";
}

namespace {

// Print-friendly, readable without any external resource.
constexpr const char* kStyle = R"(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:24px auto;max-width:1240px;color:#222;font-size:14px}
h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;border-bottom:1px solid #ccc;padding-bottom:3px;margin-top:28px}
h3{font-size:15px;margin:18px 0 6px}.note{color:#555}
table{border-collapse:collapse;margin:4px 0 16px;font-size:13px}.cap{color:#555;margin:2px 0;font-size:13px}
.tw{overflow-x:auto;max-width:100%}
th,td{border:1px solid #ddd;padding:3px 7px;text-align:left;vertical-align:top}th{background:#f3f3f3}
td.n{text-align:right;font-variant-numeric:tabular-nums}td.na{color:#999;text-align:center}
.figs{display:flex;flex-wrap:wrap;gap:10px}.figs svg{border:1px solid #eee}
.toc li{margin:2px 0}.empty{color:#777;font-style:italic}
)";

}  // namespace

std::string html_document(const std::string& title, const std::string& note_html,
                          const std::vector<Section>& sections) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
                  escape(title) + "</h1>\n<p class=\"note\">" + note_html + "</p>\n<ol class=\"toc\">\n";
  for (const auto& s : sections) h += "<li><a href=\"#" + escape(s.id) + "\">" + escape(s.title) + "</a></li>\n";
  h += "</ol>\n";
  for (const auto& s : sections)
    h += "<section id=\"" + escape(s.id) + "\">\n<h2>" + escape(s.title) + "</h2>\n" + s.body + "</section>\n";
  return h + "</body>\n</html>\n";
}

}  // namespace siglab::report
