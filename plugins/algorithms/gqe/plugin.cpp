// The siglab_gqe plugin library: the Gqe class (gqe.cpp, in siglab_gqe_core) behind the C ABI.
#include "gqe.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-gqe", "1.0.0", siglab::algorithms::Gqe)
