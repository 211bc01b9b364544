# core/report: statistics, SVG/HTML primitives, and whole reports on synthetic databases.
siglab_add_test(report_unit_tests
  SOURCES stats_test.cpp svg_test.cpp csv_test.cpp report_test.cpp cells_test.cpp generators_test.cpp
  LINK siglab_report siglab_db siglab_sdk SQLite::SQLite3
  LABELS unit)
