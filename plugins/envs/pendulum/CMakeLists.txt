siglab_add_plugin(siglab_pendulum SOURCES pendulum.cpp)
