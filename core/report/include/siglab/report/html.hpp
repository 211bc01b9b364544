// HTML output: escaping and the pieces of the one self-contained report page (inline CSS and SVG,
// no scripts, no network).
#pragma once

#include <siglab/report/table.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace siglab::report {

// Escapes & < > " ' so that any text from the database (names, configs, errors) is inert in
// element content and in attribute values alike.
std::string escape(std::string_view text);

// The table's title (<h3>), its caption, and the <table> (scrolls sideways when wide): a header
// row and one row per table row; numbers right-aligned, missing values N/A.
std::string html_table(const Table& t);

struct Section {
  std::string id, title;
  std::string body;  // HTML, already escaped
};

// The whole page: title, a note (source file, experiment), a contents list and the sections.
std::string html_document(const std::string& title, const std::string& note_html,
                          const std::vector<Section>& sections);

}  // namespace siglab::report
