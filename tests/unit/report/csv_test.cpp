// core/report/csv: quoting, full precision, missing values, safe file names.
#include <catch2/catch.hpp>

#include "process.hpp"

#include <siglab/report/report.hpp>

#include <filesystem>

using namespace siglab;

TEST_CASE("CSV export: one file per table, RFC 4180 quoting, full precision, safe names", "[report][csv]") {
  test::TempDir dir("report-csv");
  report::Report r;
  r.tables.push_back({"table2_exp/../x", "T", "", {"a", "b,c", "d"},
                      {{report::Cell::str("say \"hi\", then\nleave"), report::Cell::pct(0.1), report::Cell::missing()}}});
  const auto files = report::write_csv(r, dir.file("out"));
  REQUIRE(files.size() == 1);
  CHECK(std::filesystem::path(files[0]).filename() == "table2_exp_.._x.csv");
  CHECK(std::filesystem::path(files[0]).parent_path() == dir.file("out"));
  CHECK(test::read_file(files[0]) == "a,\"b,c\",d\n\"say \"\"hi\"\", then\nleave\",0.10000000000000001,\n");
}
