# Built-in plugins tested through the real .so and the C ABI, as the host uses them.
siglab_add_test(pendulum_test SOURCES pendulum_test.cpp LINK siglab_plugin LABELS plugin)
add_dependencies(pendulum_test siglab_pendulum siglab_random)

# Each plugin built directly from "{}" resolves exactly its schema's defaults (the classes come
# from the plugins' static cores).
siglab_add_test(schema_defaults_test SOURCES schema_defaults_test.cpp
  LINK siglab_sac_core siglab_td3_core siglab_gqe_core siglab_cql_core siglab_oefd_core siglab_sig_core siglab_mbpo_core
       siglab_navigation_core siglab_extraction_core siglab_push_core siglab_lift_core siglab_door_core
  LABELS plugin)
