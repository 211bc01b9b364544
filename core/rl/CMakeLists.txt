# Replay data and the numbers computed on it, shared by the trainer and the algorithm plugins.
add_library(siglab_rl STATIC replay_buffer.cpp mc_returns.cpp)
target_include_directories(siglab_rl PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(siglab_rl PUBLIC siglab_abi siglab_sdk)
