// Golden scalars per algorithm (tests/support/golden.hpp): at a fixed seed, a few updates of SAC,
// TD3, GQE, OEFD and CQL on fixed synthetic batches, then every reported scalar (its last value
// and its sum over the updates) and probes of the trained networks: the deterministic action and
// Q_1 at four fixed inputs. The pinned values change only when an update's math changes on purpose.
#include "algo_test_util.hpp"
#include "golden.hpp"
#include "window_batch.hpp"

#include "cql.hpp"
#include "gqe.hpp"
#include "oefd.hpp"

#include <catch2/catch.hpp>

using namespace siglab;

namespace {

constexpr int kObs = 3, kAct = 2, kUpdates = 6;
using Scalars = std::vector<std::pair<std::string, double>>;

// The probe inputs: the first four rows of a fixed batch.
const test::FakeBatch& probe() {
  static const test::FakeBatch b(4, kObs, kAct, 99);
  return b;
}

// Sums of the deterministic actions and of Q_1 (critic 0) at the probe inputs.
template <class Algo>
void probes(Algo& algo, Scalars& out) {
  const test::FakeBatch& p = probe();
  float act[4 * kAct];
  algo.act(p.obs.data(), 4, true, act);
  double a = 0.0;
  for (float v : act) a += v;
  nn::QWorkspace ws;
  const nn::ConstMatMap q =
      algo.critic(0).forward(ws, nn::batch_view(p.obs.data(), kObs, 4), nn::batch_view(p.act.data(), kAct, 4));
  out.emplace_back("probe action sum", a);
  out.emplace_back("probe q1 sum", static_cast<double>(q.sum()));
}

template <class Algo>
Scalars run(Algo& algo, const test::ScalarLog& log, const siglab_batch& batch, const siglab_batch* demos) {
  for (int k = 0; k < kUpdates; ++k) algo.update(batch, demos, k);
  Scalars out;
  log.into(out);
  probes(algo, out);
  return out;
}

}  // namespace

TEST_CASE("golden scalars: SAC with automatic alpha", "[golden][sac]") {
  algorithms::SacConfig c = algorithms::SacConfig::defaults();
  c.hidden = {32, 32};
  c.batch_size = 64;
  c.auto_alpha = true;
  test::ScalarLog log;
  algorithms::Sac sac(c, kObs, kAct, 5, &log.host);
  const test::FakeBatch b(64, kObs, kAct, 6);
  test::check_golden(run(sac, log, b.view, nullptr), {
      {"alpha", 0.199640289},
      {"entropy", 1.29405964},
      {"loss/actor", -0.302276572},
      {"loss/alpha", -5.30652648},
      {"loss/critic", 0.454102233},
      {"q/mean", 0.0891198572},
      {"sum alpha", 1.19874059},
      {"sum entropy", 7.84633729},
      {"sum loss/actor", -1.88200151},
      {"sum loss/alpha", -31.9563294},
      {"sum loss/critic", 2.74657188},
      {"sum q/mean", 0.595410354},
      {"probe action sum", 0.912894609},
      {"probe q1 sum", 0.189610839},
  });
}

TEST_CASE("golden scalars: TD3", "[golden][td3]") {
  algorithms::Td3Config c = algorithms::Td3Config::defaults();
  c.hidden = {32, 32};
  c.batch_size = 64;
  test::ScalarLog log;
  algorithms::Td3 td3(c, kObs, kAct, 5, &log.host);
  const test::FakeBatch b(64, kObs, kAct, 6);
  test::check_golden(run(td3, log, b.view, nullptr), {
      {"loss/actor", -0.180487918},
      {"loss/critic", 1.18235862},
      {"q/mean", -0.00938303769},
      {"sum loss/actor", -0.565881757},
      {"sum loss/critic", 7.2701709},
      {"sum q/mean", 0.00443454087},
      {"probe action sum", -0.294103712},
      {"probe q1 sum", 0.789243698},
  });
}

TEST_CASE("golden scalars: GQE on windows of 8 from a replay buffer", "[golden][gqe]") {
  algorithms::GqeConfig c = algorithms::GqeConfig::defaults();
  c.sac.hidden = {32, 32};
  c.sac.batch_size = 64;
  c.n = 8;
  test::ScalarLog log;
  algorithms::Gqe gqe(c, kObs, kAct, 5, &log.host);
  const test::WindowBatch w(64, 8, kObs, kAct, 6);
  test::check_golden(run(gqe, log, w.view, nullptr), {
      {"alpha", 0.200000003},
      {"entropy", 1.28524827},
      {"loss/actor", -0.351394235},
      {"loss/critic", 1.45645201},
      {"q/mean", 0.127037123},
      {"sum alpha", 1.20000002},
      {"sum entropy", 7.86009345},
      {"sum loss/actor", -2.07629821},
      {"sum loss/critic", 8.81717795},
      {"sum q/mean", 0.718428552},
      {"probe action sum", 0.923555566},
      {"probe q1 sum", 0.400946259},
  });
}

TEST_CASE("golden scalars: OEFD with a demo batch", "[golden][oefd]") {
  algorithms::OefdConfig c = algorithms::OefdConfig::defaults();
  c.td3.hidden = {32, 32};
  c.td3.batch_size = 64;
  c.demo_batch_size = 16;
  test::ScalarLog log;
  algorithms::Oefd oefd(c, kObs, kAct, 5, &log.host);
  const test::FakeBatch b(64, kObs, kAct, 6), demos(16, kObs, kAct, 7);
  test::check_golden(run(oefd, log, b.view, &demos.view), {
      {"bc/kept_fraction", 0.5},
      {"loss/actor", 0.560306867},
      {"loss/bc", 0.74062115},
      {"loss/critic", 1.18235379},
      {"q/mean", -0.00938303769},
      {"sum bc/kept_fraction", 1.5},
      {"sum loss/actor", 1.67995967},
      {"sum loss/bc", 2.24558845},
      {"sum loss/critic", 7.27015895},
      {"sum q/mean", 0.00443454087},
      {"probe action sum", -0.227309873},
      {"probe q1 sum", 0.789243698},
  });
}

TEST_CASE("golden scalars: CQL", "[golden][cql]") {
  algorithms::CqlConfig c = algorithms::CqlConfig::defaults();
  c.sac.batch_size = 64;
  c.samples = 4;
  test::ScalarLog log;
  algorithms::Cql cql(c, kObs, kAct, 5, &log.host);
  const test::FakeBatch b(64, kObs, kAct, 6);
  test::check_golden(run(cql, log, b.view, nullptr), {
      {"alpha", 0.998201311},
      {"entropy", 1.33323472},
      {"loss/actor", -1.41314594},
      {"loss/alpha", -0.00500029061},
      {"loss/cql", 7.70149287},
      {"loss/critic", 1.25383276},
      {"q/mean", 0.129374221},
      {"sum alpha", 5.9937036},
      {"sum entropy", 7.86615754},
      {"sum loss/actor", -8.37007766},
      {"sum loss/alpha", -0.0149382135},
      {"sum loss/cql", 46.3975907},
      {"sum loss/critic", 7.71021086},
      {"sum q/mean", 0.716250468},
      {"probe action sum", 0.871561361},
      {"probe q1 sum", 0.418736398},
  });
}
