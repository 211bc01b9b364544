# siglab_sweep: sweep files -> grid cells -> manifest; the local worker pool and the Slurm
# job-array launcher that both run `siglab run --manifest M --index I`, one cell per process.
add_library(siglab_sweep STATIC cost_estimate.cpp local_runner.cpp manifest.cpp run_key.cpp slurm_script.cpp
            sweep_file.cpp)
# Its own include root only: <siglab/sweep/xxx.hpp>. Not installed: sweeps are the host's.
target_include_directories(siglab_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(siglab_sweep PUBLIC siglab_run siglab_db nlohmann_json::nlohmann_json)
