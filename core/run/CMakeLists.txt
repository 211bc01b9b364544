# The trainer loop (paper's Algorithm 1), run configs and their validation, the interaction schedule.
add_library(siglab_run STATIC checkpoint.cpp demonstrations.cpp json_schema.cpp json_text.cpp run_config.cpp session.cpp trainer.cpp)
target_include_directories(siglab_run PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(siglab_run PUBLIC siglab_plugin siglab_rl siglab_db nlohmann_json::nlohmann_json)
siglab_embed_text(siglab_run kRunConfigSchema ${PROJECT_SOURCE_DIR}/schemas/run-config.schema.json)
