siglab_add_test(run_test SOURCES checkpoint_test.cpp host_callbacks_test.cpp json_schema_test.cpp run_config_test.cpp schedule_test.cpp
                          report_names_test.cpp LINK siglab_run LABELS unit)
