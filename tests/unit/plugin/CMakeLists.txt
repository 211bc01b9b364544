siglab_add_test(plugin_loader_test SOURCES loader_test.cpp advice_read_test.cpp sha256_test.cpp LINK siglab_plugin LABELS unit)
add_dependencies(plugin_loader_test fixture_abi_too_new fixture_abi_too_old fixture_no_entry fixture_table_too_small
                 fixture_declines_host fixture_duplicate fixture_failing siglab_pendulum siglab_random)
