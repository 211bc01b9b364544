siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
siglab_add_plugin(siglab_pendulum SOURCES pendulum.cpp)
