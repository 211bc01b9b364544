siglab_add_test(rl_test SOURCES replay_buffer_test.cpp replay_capacity_test.cpp mc_returns_test.cpp LINK siglab_rl LABELS unit)
