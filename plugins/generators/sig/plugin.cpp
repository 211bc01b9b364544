// The siglab_sig plugin library: the Sig generator (sig.cpp, in siglab_sig_core) behind the C ABI.
#include "sig.hpp"

#include <siglab/sdk/plugin.hpp>

SIGLAB_PLUGIN("siglab-sig", "1.0.0", siglab::sig::Sig)
