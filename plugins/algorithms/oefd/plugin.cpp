// The siglab_oefd plugin library: the Oefd class (oefd.cpp, in siglab_oefd_core) behind the C ABI.
#include "oefd.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-oefd", "1.0.0", siglab::algorithms::Oefd)
