// siglab SDK: the Rng plugins draw from. It lives in siglab::base (header-only, no JSON) so that
// siglab::nn and siglab::rl use it without the SDK; this header keeps the SDK's spelling.
#pragma once

#include <siglab/base/random.hpp>
