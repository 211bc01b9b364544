# Replay data and the numbers computed on it (critic targets, MCAC bound, Monte Carlo returns),
# shared by the trainer and the algorithm plugins.
add_library(siglab_rl STATIC replay_buffer.cpp mc_returns.cpp)
add_library(siglab::rl ALIAS siglab_rl)
set_target_properties(siglab_rl PROPERTIES EXPORT_NAME rl)
# Its own include root only: <siglab/rl/xxx.hpp>; the batch it fills is the ABI's siglab_batch.
target_include_directories(siglab_rl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(siglab_rl PUBLIC siglab_abi siglab_base)
target_compile_features(siglab_rl PUBLIC cxx_std_20)
install(TARGETS siglab_rl EXPORT siglabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/siglab/rl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/siglab)
