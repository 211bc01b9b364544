cmake_minimum_required(VERSION 3.20)
project(siglab VERSION 0.1.0 DESCRIPTION "RL experiment platform with plugin algorithms, ODE tasks and SIG"
        LANGUAGES C CXX)

option(SIGLAB_NATIVE "Compile with -march=native (fast GEMMs; binaries only for this CPU kind)" ON)
option(SIGLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIGLAB_BUILD_TESTS "Build the Catch2 tests" ON)
option(SIGLAB_BUILD_BENCH "Build the benchmark programs in bench/" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
# Static libraries (nn, rl, the ODE toolkit) end up inside plugin modules.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()
if(SIGLAB_NATIVE)
  add_compile_options(-march=native)
endif()
# The env plugins, their tests and their bench call this first: they are built for the plain
# target baseline even with SIGLAB_NATIVE, so an env's trajectories (and the golden hashes that pin
# them) depend on the compiler and the Debian packages, not on the CPU model. With -march=native,
# Lift's and Door's hashes differed between a Zen 4 and a Xeon (Eigen's FMA and vector paths in
# the arm's controller); the physics is ODE's, a Debian build, so the speed cost is small.
macro(siglab_portable_floating_point)
  get_directory_property(_siglab_options COMPILE_OPTIONS)
  list(REMOVE_ITEM _siglab_options -march=native)
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "${_siglab_options}")
endmacro()
if(SIGLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Build tree mirrors the install tree, so the host finds its plugins the same way in both:
# <prefix>/bin/siglab and <prefix>/lib/siglab/plugins/*.so
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(SIGLAB_PLUGIN_SUBDIR lib/siglab/plugins)
set(SIGLAB_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${SIGLAB_PLUGIN_SUBDIR})

find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Threads REQUIRED)

include(cmake/SiglabPlugin.cmake)
include(cmake/EmbedText.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(hosts)
if(SIGLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIGLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The installed CMake package: find_package(siglab) gives siglab::sdk and siglab_add_plugin().
include(CMakePackageConfigHelpers)
install(EXPORT siglabTargets NAMESPACE siglab:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/siglab)
configure_package_config_file(cmake/siglabConfig.cmake.in ${CMAKE_BINARY_DIR}/siglabConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/siglab)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/siglabConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/siglabConfig.cmake ${CMAKE_BINARY_DIR}/siglabConfigVersion.cmake
              cmake/SiglabPlugin.cmake cmake/siglab_plugin.map
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/siglab)
# What a user writes run configs against: the run-config schema (also compiled into the host) and
# the example configs (quickstart, the paper's grids, the validation runs).
install(FILES schemas/run-config.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/siglab/schemas)
install(DIRECTORY experiments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/siglab/experiments FILES_MATCHING PATTERN "*.json")
