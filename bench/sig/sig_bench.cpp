// SAC alone vs SAC + SIG: time per timestep of the learning work at Lift's dimensions (obs 42,
// act 7, horizon 50) or Navigation's (obs 2, act 2, horizon 100), on synthetic transitions,
// without an environment (the env's cost is the same on both sides). Per timestep:
//   SAC        one update on 256 transitions
//   SAC + SIG  the same update + one SSG update on 256 real transitions every train_every
//              timesteps (SIG's option; 1, the paper's, by default), its time divided by it
//              + imagination: B trajectories of H steps every B timesteps (policy = the SAC actor,
//                stochastic), its time divided by B
// H = h_env is the longest imagination SII can ask for (H_sig = h_env at L_ssg = 0), H = h_env/2
// the value at L_ssg = l0/2. Each phase is timed in thread CPU time (robust on a shared machine, where
// wall time also counts the waits for a core) and in wall time; the table's ms are CPU ms.
//
//   siglab_sig_bench [timesteps=300] [rounds=3] [lift|navigation] [train_every=1] [hidden=256]
// hidden: the width of both layers of SAC's networks and of SSG's three models (the reduced-scale
// experiments run 64).
#include "imagination.hpp"
#include "reward_filter.hpp"
#include "sac.hpp"
#include "ssg.hpp"

#include <siglab/rl/replay_buffer.hpp>
#include <siglab/sdk/callbacks.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <ctime>
#include <vector>

using namespace siglab;
using Clock = std::chrono::steady_clock;

namespace {

int kObs = 42, kAct = 7;
constexpr uint32_t kBatch = 256;

// kBatch synthetic transitions at the task's dimensions, every step non-terminal.
rl::BatchStorage synthetic(sdk::Rng& rng) {
  rl::BatchStorage d;
  d.resize(kBatch, 1, uint32_t(kObs), uint32_t(kAct));
  for (float& x : d.obs) x = float(rng.normal());
  for (float& x : d.act) x = float(rng.uniform(-1, 1));
  for (float& x : d.reward) x = rng.uniform() < 0.1 ? 0.0f : -1.0f;
  for (size_t i = 0; i < d.next_obs.size(); ++i) d.next_obs[i] = d.obs[i] + 0.05f * float(rng.normal());
  d.mask.assign(kBatch, 1.0f);
  return d;
}

// Thread CPU seconds and wall seconds since a mark.
struct Mark {
  Clock::time_point wall = Clock::now();
  double cpu = cpu_now();
  static double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  }
  double cpu_s() const { return cpu_now() - cpu; }
  double wall_s() const { return std::chrono::duration<double>(Clock::now() - wall).count(); }
};

struct SacPolicy {
  algorithms::Sac* sac;
  siglab_policy c_api() {
    return {sizeof(siglab_policy), this,
            [](void* c, const float* obs, uint32_t n, uint32_t, int32_t det, float* act, uint32_t) -> siglab_status {
              static_cast<SacPolicy*>(c)->sac->act(obs, n, det != 0, act);
              return SIGLAB_OK;
            },
            nullptr};
  }
};

struct CountingSink {
  int64_t rows = 0;
  siglab_transition_sink c_api() {
    return {sizeof(siglab_transition_sink), this, [](void* c, const siglab_batch* t) -> siglab_status {
              static_cast<CountingSink*>(c)->rows += t->n;
              return SIGLAB_OK;
            },
            nullptr};
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int timesteps = argc > 1 ? std::atoi(argv[1]) : 300;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  const bool navigation = argc > 3 && std::string(argv[3]) == "navigation";
  const int train_every = argc > 4 ? std::max(1, std::atoi(argv[4])) : 1;
  const int hidden = argc > 5 ? std::max(1, std::atoi(argv[5])) : 256;
  if (navigation) kObs = kAct = 2;
  const uint32_t h_env = navigation ? 100 : 50;
  sdk::Rng rng(1);
  const rl::BatchStorage data = synthetic(rng);
  const siglab_batch batch = data.view();

  algorithms::SacConfig sac_config = algorithms::SacConfig::defaults();
  sac_config.hidden = {hidden, hidden};
  algorithms::Sac sac(sac_config, kObs, kAct, 2);
  sdk::Rng init(3);
  sig::SsgOptions ssg_options;
  ssg_options.hidden = {hidden, hidden};
  sig::Ssg ssg(ssg_options, kObs, kAct, init);
  // Lift's levels: -1 (not lifted), 0 (lifted, terminal); Navigation's -100 (collision), -1, 0
  // (goal), the first and last terminal. eps0 is widened so that the untrained RIM's predictions
  // count as certain and every trajectory runs its full H steps (worst case).
  const sig::RewardFilter filter = navigation ? sig::RewardFilter({-100.0f, -1.0f, 0.0f}, {1, 0, 1}, 1e9f)
                                              : sig::RewardFilter({-1.0f, 0.0f}, {0, 1}, 1e9f);
  sig::Imaginer imaginer(kObs, kAct, sig::UncertainPolicy::discard);
  SacPolicy policy{&sac};
  const siglab_policy p = policy.c_api();
  CountingSink sink;
  const siglab_transition_sink s = sink.c_api();

  // Warm-up: workspaces sized, caches filled.
  for (int i = 0; i < 20; ++i) {
    sac.update(batch, nullptr, i);
    ssg.update(batch);
  }

  std::printf("SAC vs SAC + SIG per timestep, %s: obs %d, act %d, batch %u, nets %dx%d (SSG: three Linear "
              "layers), SSG trained every %d timestep(s)\n",
              navigation ? "navigation" : "lift", kObs, kAct, kBatch, hidden, hidden, train_every);
  std::printf("%-6s %-4s %-4s %10s %10s %11s %11s %6s %10s\n", "round", "H", "B", "sac_ms", "ssg_ms", "imagine_ms",
              "sac+sig_ms", "ratio", "wall_ratio");
  const uint32_t horizons[] = {h_env, h_env / 2};
  const uint32_t batches[] = {1, 10, 50};
  for (int r = 0; r < rounds; ++r) {
    for (uint32_t h : horizons) {
      for (uint32_t b : batches) {
        Mark m;
        for (int t = 0; t < timesteps; ++t) sac.update(batch, nullptr, t);
        const double sac_s = m.cpu_s() / timesteps, sac_w = m.wall_s() / timesteps;
        m = Mark();
        for (int t = 0; t < timesteps; t += train_every) ssg.update(batch);
        const double ssg_s = m.cpu_s() / timesteps, ssg_w = m.wall_s() / timesteps;
        // Imagination: timesteps/B rounds of B trajectories (at least one round).
        const int calls = std::max(1, timesteps / int(b));
        m = Mark();
        for (int c = 0; c < calls; ++c)
          imaginer.run(ssg, filter, data.obs.data() + size_t(c % (kBatch / b)) * b * kObs, b, h, sdk::Policy(&p),
                       sdk::TransitionSink(&s));
        const double imagine_s = m.cpu_s() / (double(calls) * b), imagine_w = m.wall_s() / (double(calls) * b);
        const double total = sac_s + ssg_s + imagine_s;
        std::printf("%-6d %-4u %-4u %10.3f %10.3f %11.3f %11.3f %6.2f %10.2f\n", r + 1, h, b, 1e3 * sac_s,
                    1e3 * ssg_s, 1e3 * imagine_s, 1e3 * total, total / sac_s, (sac_w + ssg_w + imagine_w) / sac_w);
      }
    }
  }
  std::printf("(imagined transitions appended: %lld)\n", static_cast<long long>(sink.rows));
  return 0;
}
