# Catch2 v2 tests, one executable per area, discovered into CTest. Labels: unit, plugin, e2e, slow.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(siglab_test_main STATIC test_main.cpp support/process.cpp)
target_link_libraries(siglab_test_main PUBLIC Catch2::Catch2)
target_include_directories(siglab_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(siglab_test_main PUBLIC
  SIGLAB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SIGLAB_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SIGLAB_TEST_PLUGIN_DIR="${SIGLAB_PLUGIN_OUTPUT_DIR}"
  SIGLAB_TEST_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixtures")
target_link_libraries(siglab_test_main PUBLIC SQLite::SQLite3)
target_compile_definitions(siglab_test_main PUBLIC SIGLAB_TEST_HOST_EXE="$<TARGET_FILE:siglab>")

# siglab_add_test(<name> SOURCES <files> [LINK <libs>] [LABELS <labels>] [TIMEOUT <s>])
function(siglab_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE siglab_test_main ${T_LINK})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # PROPERTIES takes key value pairs, and Catch.cmake's discovery script unescapes twice: a list
  # of labels must travel as one value with its semicolons escaped for both passes.
  string(REPLACE ";" "\\\\\\\\;" labels "${T_LABELS}")
  # --warn NoTests: a name the discovery mangled (it cut names at ';') matches no test, and Catch
  # then fails instead of passing with nothing run.
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT})
endfunction()

# Areas, in dependency order. Each must exist: a missing folder is a configure error, not a
# silently smaller suite.
add_subdirectory(fixtures)
foreach(area layering unit/sdk unit/nn unit/rl unit/db unit/plugin unit/run unit/ode unit/arm unit/sig unit/mbpo unit/sweep unit/report
             plugins e2e e2e/sig e2e/mbpo e2e/sweep e2e/report fuzz)
  add_subdirectory(${area})
endforeach()
