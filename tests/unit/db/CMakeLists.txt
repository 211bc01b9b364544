# core/db: schema, migrations, writer, crash semantics, the paper's views.
siglab_add_test(db_unit_tests
  SOURCES experiment_db_test.cpp run_writer_test.cpp run_resume_test.cpp crash_test.cpp views_test.cpp merge_test.cpp
  LINK siglab_db SQLite::SQLite3
  LABELS unit)
