// The siglab_cql plugin library: the Cql class (cql.cpp, in siglab_cql_core) behind the C ABI.
#include "cql.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-cql", "1.0.0", siglab::algorithms::Cql)
