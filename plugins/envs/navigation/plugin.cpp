// The navigation plugin library: one component, the Navigation task.
#include "navigation.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-navigation", "1.0.0", siglab::envs::Navigation)
