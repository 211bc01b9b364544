// The siglab_sac plugin library: the Sac class (sac.cpp, in siglab_sac_core) behind the C ABI.
#include "sac.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-sac", "1.0.0", siglab::algorithms::Sac)
