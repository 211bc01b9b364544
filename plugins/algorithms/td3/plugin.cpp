// The siglab_td3 plugin library: the Td3 class (td3.cpp, in siglab_td3_core) behind the C ABI.
#include "td3.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-td3", "1.0.0", siglab::algorithms::Td3)
