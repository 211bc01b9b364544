# The trainer loop (paper's Algorithm 1), run configs and their validation, the interaction schedule.
add_library(siglab_run STATIC buffer_memory.cpp checkpoint.cpp demonstrations.cpp host_callbacks.cpp json_schema.cpp json_text.cpp run_config.cpp session.cpp trainer.cpp)
# Its own include root only: <siglab/run/xxx.hpp>. Not installed: the trainer is the host's.
target_include_directories(siglab_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(siglab_run PUBLIC siglab_plugin siglab_rl siglab_db nlohmann_json::nlohmann_json)
siglab_embed_text(siglab_run kRunConfigSchema ${PROJECT_SOURCE_DIR}/schemas/run-config.schema.json)
