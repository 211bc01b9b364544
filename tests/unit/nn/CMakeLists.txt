# Unit tests of core/nn, rl/targets.hpp and the SAC/TD3 cores (linked as static libraries).
siglab_add_test(siglab_nn_test
  SOURCES mlp_test.cpp tanh_gaussian_test.cpp adam_test.cpp param_ops_test.cpp checkpoint_test.cpp
          q_function_test.cpp
  LINK siglab_nn
  LABELS unit)

siglab_add_test(siglab_targets_test SOURCES targets_test.cpp LINK siglab_nn LABELS unit)

if(TARGET siglab_sac_core AND TARGET siglab_td3_core)
  siglab_add_test(siglab_algorithms_nn_test
    SOURCES sac_test.cpp td3_test.cpp
    LINK siglab_sac_core siglab_td3_core
    LABELS unit)
endif()

# Its own executable: it interposes malloc to count allocations.
if(TARGET siglab_sac_core AND TARGET siglab_td3_core AND NOT SIGLAB_SANITIZE)
  siglab_add_test(siglab_nn_alloc_test SOURCES alloc_test.cpp LINK siglab_sac_core siglab_td3_core LABELS unit)
endif()
