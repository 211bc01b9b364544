# Experiment-database figures: write rate, bytes per point, view latency. Programs, not tests.
add_executable(db_write_bench db_write_bench.cpp)
target_link_libraries(db_write_bench PRIVATE siglab_db SQLite::SQLite3)
add_executable(db_views_bench db_views_bench.cpp)
target_link_libraries(db_views_bench PRIVATE siglab_db SQLite::SQLite3)
