// MBPO vs SIG: the generator's CPU cost per env step, at MBPO's defaults (7 members of 4x200 SiLU,
// batch 256, a retrain every 250 env steps, 400 rollouts per env step, 20 policy updates per env
// step) and at SIG's (one SSG update and one imagined trajectory of H steps per timestep, one
// policy update), on synthetic transitions at Lift's dimensions (obs 42, act 7) or Navigation's
// (obs 2, act 2). No environment: its cost is the same on every side. Per env step:
//   mbpo train     one epoch over `rows` real transitions (every member its bootstrap), times
//                  `epochs` (the retrain's epoch count; early stopping decides it in a run, and
//                  mbpo/epochs in the database says what it was), divided by 250
//   mbpo rollout   100k start states at length k with the SAC actor, divided by 250
//   mbpo policy    20 SAC updates on 256 transitions
//   sig            one SSG update + one imagined trajectory of H = h_env/2 + one SAC update
// Times are thread CPU seconds (robust on a shared machine).
//
//   siglab_mbpo_bench [lift|navigation] [rows=20000] [epochs=10] [sac_hidden=256]
#include "ensemble_training.hpp"
#include "gaussian_ensemble.hpp"
#include "imagination.hpp"
#include "mbpo_config.hpp"
#include "model_rollout.hpp"
#include "reward_filter.hpp"
#include "sac.hpp"
#include "ssg.hpp"

#include <siglab/rl/replay_buffer.hpp>
#include <siglab/sdk/callbacks.hpp>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

using namespace siglab;

namespace {

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  const bool navigation = argc > 1 && std::string(argv[1]) == "navigation";
  const int rows = argc > 2 ? std::atoi(argv[2]) : 20000;
  const int epochs = argc > 3 ? std::atoi(argv[3]) : 10;
  const int sac_hidden = argc > 4 ? std::atoi(argv[4]) : 256;
  const int obs = navigation ? 2 : 42, act = navigation ? 2 : 7;
  const uint32_t h_env = navigation ? 100 : 50;
  const mbpo::MbpoConfig config = mbpo::MbpoConfig::defaults();
  sdk::Rng rng(1);

  // Real data: random states, actions, small moves, sparse rewards.
  std::vector<float> x(size_t(rows) * (obs + act)), y(size_t(rows) * (obs + 1));
  for (int i = 0; i < rows; ++i) {
    for (int d = 0; d < obs + act; ++d) x[size_t(i) * (obs + act) + d] = float(rng.normal());
    for (int d = 0; d < obs; ++d) y[size_t(i) * (obs + 1) + d] = 0.05f * float(rng.normal());
    y[size_t(i) * (obs + 1) + obs] = rng.uniform() < 0.1 ? 0.0f : -1.0f;
  }
  mbpo::EnsembleOptions eo;
  eo.in = obs + act;
  eo.out = obs + 1;
  eo.hidden = config.hidden;
  eo.members = int(config.members);
  eo.weight_decay = config.weight_decay;
  eo.lr = config.lr;
  mbpo::GaussianEnsemble ensemble(eo, rng);
  mbpo::InputScaler scaler;
  mbpo::TrainingOptions to;
  to.batch_size = config.batch_size;
  to.max_epochs = 1;
  to.elites = int(config.elites);
  const std::vector<float> no_holdout;
  double t0 = cpu_now();
  const auto trained = mbpo::train_ensemble(ensemble, scaler, x, y, no_holdout, no_holdout, to, rng);
  const double epoch_s = cpu_now() - t0;

  algorithms::SacConfig sc = algorithms::SacConfig::defaults();
  sc.hidden = {sac_hidden, sac_hidden};
  algorithms::Sac sac(sc, obs, act, 2);
  rl::BatchStorage batch;
  batch.resize(256, 1, uint32_t(obs), uint32_t(act));
  for (float& v : batch.obs) v = float(rng.normal());
  for (float& v : batch.act) v = float(rng.uniform(-1, 1));
  for (float& v : batch.reward) v = -1.0f;
  for (size_t i = 0; i < batch.next_obs.size(); ++i) batch.next_obs[i] = batch.obs[i] + 0.05f * float(rng.normal());
  batch.mask.assign(256, 1.0f);
  const siglab_batch b = batch.view();
  for (int i = 0; i < 20; ++i) sac.update(b, nullptr, i);
  t0 = cpu_now();
  for (int i = 0; i < 200; ++i) sac.update(b, nullptr, i);
  const double sac_update_s = (cpu_now() - t0) / 200;

  // Rollouts: 100k starts (400 x 250), in chunks, never terminal (worst case: every row runs k steps).
  mbpo::RolloutTask task;
  task.obs_dim = obs;
  task.act_dim = act;
  mbpo::ModelRollout rollout(task);
  const std::vector<int> elites = trained.elites;
  std::vector<float> starts(size_t(config.rollout_chunk) * obs);
  for (float& v : starts) v = float(rng.normal());
  int64_t stored = 0;
  const mbpo::ActFn policy = [&](const float* o, uint32_t n, float* a) { sac.act(o, n, false, a); };
  const mbpo::AppendFn sink = [&](const mbpo::TrajectoryOut& t) { stored += t.n; };
  const uint64_t total = uint64_t(config.rollouts_per_step) * config.train_every;
  std::printf("MBPO vs SIG per env step, %s (obs %d, act %d): ensemble %u x 4x200 SiLU, %d real rows, %d epochs "
              "per retrain; SAC %dx%d\n",
              navigation ? "navigation" : "lift", obs, act, config.members, rows, epochs, sac_hidden, sac_hidden);
  std::printf("one epoch over %d rows: %.3f s CPU -> train %.3f ms per env step at %d epochs per retrain\n", rows,
              epoch_s, 1e3 * epoch_s * epochs / config.train_every, epochs);
  const double policy_ms = 1e3 * sac_update_s * config.updates_per_step;
  std::printf("%-8s %12s %12s %12s %12s\n", "length", "train_ms", "rollout_ms", "policy_ms", "total_ms");
  for (uint32_t k : {1u, 5u, 15u}) {
    mbpo::RolloutStats stats;
    t0 = cpu_now();
    // A tenth of the starts, scaled: the cost is linear in them.
    const uint64_t measured = total / 10;
    for (uint64_t done = 0; done < measured; done += config.rollout_chunk)
      rollout.run(ensemble, scaler, elites, starts.data(), uint32_t(std::min<uint64_t>(config.rollout_chunk, measured - done)),
                  k, false, 0.0f, policy, sink, rng, stats);
    const double rollout_ms = 1e3 * (cpu_now() - t0) * 10.0 / config.train_every;
    const double train_ms = 1e3 * epoch_s * epochs / config.train_every;
    std::printf("%-8u %12.3f %12.3f %12.3f %12.3f\n", k, train_ms, rollout_ms, policy_ms, train_ms + rollout_ms + policy_ms);
  }

  // SIG at its defaults (256x256 SSG), per timestep.
  sdk::Rng init(3);
  sig::Ssg ssg(sig::SsgOptions{}, obs, act, init);
  const sig::RewardFilter filter = navigation ? sig::RewardFilter({-100.0f, -1.0f, 0.0f}, {1, 0, 1}, 1e9f)
                                              : sig::RewardFilter({-1.0f, 0.0f}, {0, 1}, 1e9f);
  sig::Imaginer imaginer(obs, act, sig::UncertainPolicy::discard);
  struct Ctx {
    algorithms::Sac* sac;
  } ctx{&sac};
  const siglab_policy p{sizeof(siglab_policy), &ctx,
                        [](void* c, const float* o, uint32_t n, uint32_t, int32_t det, float* a, uint32_t) -> siglab_status {
                          static_cast<Ctx*>(c)->sac->act(o, n, det != 0, a);
                          return SIGLAB_OK;
                        },
                        nullptr};
  const siglab_transition_sink s{sizeof(siglab_transition_sink), &stored,
                                 [](void* c, const siglab_batch* t) -> siglab_status {
                                   *static_cast<int64_t*>(c) += t->n;
                                   return SIGLAB_OK;
                                 },
                                 nullptr};
  for (int i = 0; i < 20; ++i) ssg.update(b);
  const int steps = 200;
  t0 = cpu_now();
  for (int i = 0; i < steps; ++i) ssg.update(b);
  const double ssg_ms = 1e3 * (cpu_now() - t0) / steps;
  t0 = cpu_now();
  for (int i = 0; i < steps; ++i)
    imaginer.run(ssg, filter, batch.obs.data() + size_t(i % 256) * obs, 1, h_env / 2, sdk::Policy(&p), sdk::TransitionSink(&s));
  const double imagine_ms = 1e3 * (cpu_now() - t0) / steps;
  std::printf("sig: ssg %.3f ms + imagine (H %u) %.3f ms + policy %.3f ms = %.3f ms per timestep\n", ssg_ms, h_env / 2,
              imagine_ms, 1e3 * sac_update_s, ssg_ms + imagine_ms + 1e3 * sac_update_s);
  std::printf("(model transitions stored: %lld)\n", static_cast<long long>(stored));
  return 0;
}
