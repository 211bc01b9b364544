# siglab_report: `siglab report` as a library (data from the database's views, statistics, SVG
# plots, HTML and CSV), so tests check each part without going through the CLI.
add_library(siglab_report STATIC
  csv.cpp
  curves.cpp
  data.cpp
  groups.cpp
  html.cpp
  markdown.cpp
  paper_table.cpp
  report.cpp
  section_aggregate.cpp
  section_cells.cpp
  section_generators.cpp
  section_curves.cpp
  section_interaction.cpp
  section_losses.cpp
  section_runs.cpp
  stats.cpp
  svg.cpp
  table.cpp)
# Its own include root only: <siglab/report/xxx.hpp>. Not installed: the report is the host's.
target_include_directories(siglab_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(siglab_report PUBLIC siglab_db nlohmann_json::nlohmann_json PRIVATE siglab_sdk)
