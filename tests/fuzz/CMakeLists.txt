# The config fuzzer (issue 18): the target, its corpus replayed in every build, and the libFuzzer
# binary where clang is installed (scripts/install-deps.sh installs it), run for 30 s by CTest.
set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/config_input.cpp)
siglab_add_test(fuzz_corpus_test SOURCES corpus_replay_test.cpp ${fuzz_sources} LINK siglab_run LABELS unit)
target_include_directories(fuzz_corpus_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

find_program(SIGLAB_CLANGXX NAMES clang++ clang++-14)
set(fuzz_probe_ok FALSE)
if(SIGLAB_CLANGXX)
  # libFuzzer's runtime is a separate Debian package (libclang-rt-14-dev): link a probe first.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${SIGLAB_CLANGXX} -fsanitize=fuzzer ${CMAKE_CURRENT_BINARY_DIR}/probe.cpp
                          -o ${CMAKE_CURRENT_BINARY_DIR}/probe RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(probe_rc EQUAL 0)
    set(fuzz_probe_ok TRUE)
  endif()
endif()
if(NOT fuzz_probe_ok)
  message(WARNING "clang++ with libFuzzer not found: the config fuzzer is not built (scripts/install-deps.sh "
                  "installs clang and libclang-rt-14-dev); its corpus is still replayed by fuzz_corpus_test")
  return()
endif()

set(fuzz_all ${fuzz_sources} ${PROJECT_SOURCE_DIR}/core/run/json_text.cpp ${PROJECT_SOURCE_DIR}/core/run/json_schema.cpp
    ${PROJECT_SOURCE_DIR}/core/run/run_config.cpp ${PROJECT_BINARY_DIR}/core/run/embedded_kRunConfigSchema.cpp)
set(fuzz_run_headers ${PROJECT_SOURCE_DIR}/core/run/include/siglab/run)
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/siglab_config_fuzzer)
add_custom_command(OUTPUT ${fuzzer}
  COMMAND ${SIGLAB_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -DSIGLAB_LIBFUZZER -I${PROJECT_SOURCE_DIR}/core/run/include -I${CMAKE_CURRENT_SOURCE_DIR} ${fuzz_all} -o ${fuzzer}
  DEPENDS ${fuzz_all} ${fuzz_run_headers}/run_config.hpp ${fuzz_run_headers}/json_text.hpp
          ${fuzz_run_headers}/json_schema.hpp ${CMAKE_CURRENT_SOURCE_DIR}/config_input.hpp
  COMMENT "Building the config fuzzer with clang (libFuzzer, ASan, UBSan)" VERBATIM)
add_custom_target(config_fuzzer_binary ALL DEPENDS ${fuzzer})
# New inputs go to a working corpus in the build tree (the first directory); the committed seed
# corpus and the regressions are read only. A finding is written next to it and fails the test.
set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(MAKE_DIRECTORY ${work})
add_test(NAME "fuzz: config parsing, --set and validation, 30 s of libFuzzer"
         COMMAND ${fuzzer} -max_total_time=30 -timeout=5 -rss_limit_mb=2048 -max_len=4096
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${work}
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/config ${CMAKE_CURRENT_SOURCE_DIR}/regressions/config)
set_tests_properties("fuzz: config parsing, --set and validation, 30 s of libFuzzer" PROPERTIES LABELS "fuzz" TIMEOUT 120)
