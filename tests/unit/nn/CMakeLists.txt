# Unit tests of core/nn, siglab/rl/targets.hpp and the SAC/TD3 cores (linked as static libraries).
siglab_add_test(siglab_nn_test
  SOURCES mlp_test.cpp tanh_gaussian_test.cpp adam_test.cpp param_ops_test.cpp checkpoint_test.cpp
          q_function_test.cpp twin_critic_test.cpp gemm_test.cpp
  LINK siglab_nn
  LABELS unit)

# Its own executable: the pin it checks happens once per process, at the first layer built.
siglab_add_test(siglab_nn_blocking_test SOURCES blocking_test.cpp LINK siglab_nn LABELS unit)

siglab_add_test(siglab_targets_test SOURCES targets_test.cpp LINK siglab_nn siglab_rl LABELS unit)

siglab_add_test(siglab_algorithms_nn_test
  SOURCES sac_test.cpp td3_test.cpp
  LINK siglab_sac_core siglab_td3_core
  LABELS unit)

# GQE, OEFD, CQL and MCAC across all five (the cores built on SAC and TD3).
siglab_add_test(siglab_algorithms_ext_test
  SOURCES gqe_test.cpp oefd_test.cpp cql_test.cpp mcac_all_test.cpp golden_test.cpp
  LINK siglab_gqe_core siglab_oefd_core siglab_cql_core siglab_rl
  LABELS unit)

# Its own executable: it interposes malloc to count allocations, which the sanitizers' allocator
# does not allow (SIGLAB_SANITIZE builds go without it, as they say).
if(NOT SIGLAB_SANITIZE)
  siglab_add_test(siglab_nn_alloc_test SOURCES alloc_test.cpp LINK siglab_sac_core siglab_td3_core LABELS unit)
endif()
