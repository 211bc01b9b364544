// The push plugin library: one component, the Push task.
#include "push.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-push", "1.0.0", siglab::envs::Push)
