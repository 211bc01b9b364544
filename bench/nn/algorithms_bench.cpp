// siglab_algorithms_bench: the update rate of the five algorithm classes at the spec's defaults
// and at the sizes the Navigation curves use (docs/results.md); prints figures, asserts nothing.
//
//   siglab_algorithms_bench [--quick]
//
// One thread, CPU time of this thread (a loaded machine slows the wall clock, not this figure
// much; run it on an idle one anyway). Synthetic batches: windows are all valid (the GQE worst
// case), the demo batch for OEFD holds 128 transitions.
#include "cql.hpp"
#include "gqe.hpp"
#include "oefd.hpp"

#include <siglab/sdk/random.hpp>

#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

using namespace siglab;

namespace {

bool quick = false;

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

double seconds_per_call(const std::function<void()>& f, double min_s) {
  if (quick) min_s /= 8;
  f();  // warm-up: workspaces sized
  int calls = 0;
  const double t0 = thread_seconds();
  double t = t0;
  while (t - t0 < min_s) {
    f();
    ++calls;
    t = thread_seconds();
  }
  return (t - t0) / calls;
}

// n samples of seq_len steps, every step valid.
struct Windows {
  std::vector<float> obs, act, reward, next_obs, mask, mc;
  std::vector<uint8_t> zeros, ones;
  siglab_batch view{};
  Windows(uint32_t n, uint32_t seq_len, uint32_t od, uint32_t ad) {
    sdk::Rng rng(1);
    const std::size_t rows = std::size_t{n} * seq_len;
    auto fill = [&](std::vector<float>& v, std::size_t k) {
      v.resize(k);
      for (float& x : v) x = static_cast<float>(rng.uniform(-1, 1));
    };
    fill(obs, rows * od);
    fill(act, rows * ad);
    fill(reward, rows);
    fill(next_obs, rows * od);
    mask.assign(rows, 1.0f);
    mc.assign(rows, -10.0f);
    zeros.assign(rows, 0);
    ones.assign(rows, 1);
    view = siglab_batch{sizeof(siglab_batch), n, seq_len, od, ad, obs.data(), act.data(), reward.data(),
                        next_obs.data(), mask.data(), mc.data(), zeros.data(), zeros.data(), ones.data()};
  }
};

void row(const char* algo, const std::string& what, int od, int ad, double s) {
  std::printf("%-5s %-38s %2d/%-3d %10.3f %10.1f\n", algo, what.c_str(), od, ad, s * 1e3, 1.0 / s);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--quick") quick = true;
  std::printf("# siglab algorithms bench (1 thread, thread CPU time)\n");
  std::printf("%-5s %-38s %-6s %10s %10s\n", "algo", "setting", "obs/act", "ms/update", "updates/s");
  const int dims[][2] = {{2, 2}, {42, 7}};  // Navigation, Lift
  for (const auto& d : dims) {
    const int od = d[0], ad = d[1];
    int64_t t = 0;
    for (const std::vector<int>& hidden : {std::vector<int>{256, 256}, std::vector<int>{64, 64}}) {
      const std::string h = std::to_string(hidden[0]) + "/" + std::to_string(hidden[1]);
      algorithms::SacConfig sc = algorithms::SacConfig::defaults();
      sc.hidden = hidden;
      Windows one(256, 1, od, ad);
      algorithms::Sac sac(sc, od, ad, 1);
      row("sac", "batch 256, hidden " + h, od, ad, seconds_per_call([&] { sac.update(one.view, nullptr, t++); }, 0.5));
      for (uint32_t n : {8u, 16u, 32u}) {
        algorithms::GqeConfig gc = algorithms::GqeConfig::defaults();
        gc.sac = sc;
        gc.n = n;
        algorithms::Gqe gqe(gc, od, ad, 1);
        Windows w(256, n, od, ad);
        row("gqe", "batch 256 x n " + std::to_string(n) + ", hidden " + h, od, ad,
            seconds_per_call([&] { gqe.update(w.view, nullptr, t++); }, 0.5));
      }
      algorithms::OefdConfig oc = algorithms::OefdConfig::defaults();
      oc.td3.hidden = hidden;
      algorithms::Oefd oefd(oc, od, ad, 1);
      Windows demos(128, 1, od, ad);
      row("oefd", "batch 256 + demos 128, hidden " + h, od, ad,
          seconds_per_call([&] { oefd.update(one.view, &demos.view, t++); }, 0.5));
    }
    for (const uint32_t batch : {1024u, 256u}) {
      algorithms::CqlConfig cc = algorithms::CqlConfig::defaults();  // hidden 32/32, N = 10
      cc.sac.batch_size = batch;
      algorithms::Cql cql(cc, od, ad, 1);
      Windows b(batch, 1, od, ad);
      row("cql", "batch " + std::to_string(batch) + ", N 10, hidden 32/32", od, ad,
          seconds_per_call([&] { cql.update(b.view, nullptr, t++); }, 0.5));
    }
  }
  return 0;
}
