# An algorithm plugin built outside the siglab tree on the installed network and RL toolkits:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<siglab install prefix> && cmake --build build
#   siglab plugins --plugin-dir build
cmake_minimum_required(VERSION 3.20)
project(siglab_nn_algorithm LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(siglab 0.1 REQUIRED)   # siglab::sdk, siglab::nn, siglab::rl and siglab_add_plugin()

siglab_add_plugin(ddpg_algorithm SOURCES ddpg.cpp LINK siglab::nn siglab::rl OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
