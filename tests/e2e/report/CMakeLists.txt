# siglab report end to end: real runs, the HTML parsed and rendered by headless chromium, CSV.
siglab_add_test(report_e2e_test SOURCES report_e2e_test.cpp LABELS e2e TIMEOUT 600)
target_include_directories(report_e2e_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/report)
add_dependencies(report_e2e_test siglab siglab_pendulum siglab_random)
