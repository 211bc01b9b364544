// The lift plugin library: one component, the Lift task.
#include "lift.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-lift", "1.0.0", siglab::envs::Lift)
