# A siglab sample generator built outside the siglab tree, against an installed siglab:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<siglab install prefix> && cmake --build build
#   siglab plugins --plugin-dir build
cmake_minimum_required(VERSION 3.20)
project(siglab_generator_template LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(siglab 0.1 REQUIRED)   # headers of the ABI and SDK, and siglab_add_plugin()

siglab_add_plugin(template_generator SOURCES template_generator.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
