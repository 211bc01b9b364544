# Unit tests of the MBPO generator's classes (siglab_mbpo_core, linked as a static library).
siglab_add_test(siglab_mbpo_test
  SOURCES ensemble_test.cpp training_test.cpp rollout_test.cpp
  LINK siglab_mbpo_core
  LABELS unit)
target_include_directories(siglab_mbpo_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/nn)  # grad_check.hpp
