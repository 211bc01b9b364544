siglab_add_test(sdk_test SOURCES plugin_glue_test.cpp abi13_test.cpp random_test.cpp test_names_test.cpp LINK siglab_sdk LABELS unit)
