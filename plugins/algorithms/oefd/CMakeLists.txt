# OEFD: TD3 with Q-filtered behaviour cloning; the class lives in a static library (tests link it).
add_library(siglab_oefd_core STATIC oefd.cpp q_filter.cpp)
target_include_directories(siglab_oefd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_oefd_core PUBLIC siglab_td3_core)

siglab_add_plugin(siglab_oefd SOURCES plugin.cpp LINK siglab_oefd_core)
