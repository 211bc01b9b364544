// The door plugin library: one component, the Door task.
#include "door.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-door", "1.0.0", siglab::envs::Door)
