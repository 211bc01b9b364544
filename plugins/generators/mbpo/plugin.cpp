// The siglab_mbpo plugin library: the Mbpo generator (mbpo.cpp, in siglab_mbpo_core) behind the C ABI.
#include "mbpo.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-mbpo", "1.0.0", siglab::mbpo::Mbpo)
