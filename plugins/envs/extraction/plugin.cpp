// The extraction plugin library: one component, the Extraction task.
#include "extraction.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-extraction", "1.0.0", siglab::envs::Extraction)
