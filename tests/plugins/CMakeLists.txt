# Built-in plugins tested through the real .so and the C ABI, as the host uses them.
siglab_add_test(pendulum_test SOURCES pendulum_test.cpp LINK siglab_plugin LABELS plugin)
add_dependencies(pendulum_test siglab_pendulum siglab_random)
