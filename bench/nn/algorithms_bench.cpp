// siglab_algorithms_bench: the update rate of the algorithm classes at the spec's defaults
// and at the sizes the Navigation curves use (docs/results.md); prints figures, asserts nothing.
//
//   siglab_algorithms_bench [--quick] [--only ALGO] [--hidden W]
//     ALGO: sac, td3, gqe, oefd or cql; W: 256 or 64 (only that width, e.g. under perf record)
//
// One thread, CPU time of this thread (a loaded machine slows the wall clock, not this figure
// much; run it on an idle one anyway). Synthetic batches: windows are all valid (the GQE worst
// case), the demo batch for OEFD holds 128 transitions.
#include "cql.hpp"
#include "gqe.hpp"
#include "oefd.hpp"
#include "per_call.hpp"

#include <siglab/rl/replay_buffer.hpp>

#include <siglab/sdk/random.hpp>

#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

using namespace siglab;

namespace {

bool quick = false;
std::string only;  // run only this algorithm's rows (empty: all)
int only_width = 0;  // run only this hidden width (0: both)
bool wanted(const char* algo) { return only.empty() || only == algo; }

double seconds_per_call(const std::function<void()>& f, double min_s) {
  if (quick) min_s /= 8;
  return bench::seconds_per_call(f, min_s, CLOCK_THREAD_CPUTIME_ID, 1);  // one warm call: workspaces sized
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

// Windows of seq_len steps sampled from a replay buffer of `stored` transitions in episodes of
// 20-100 steps (Navigation's horizon is 100), every third ending in a terminal: the invalid tail
// steps and overlapping windows a real run hands GQE.
struct BufferWindows {
  rl::ReplayBuffer buffer;
  rl::BatchStorage storage;
  siglab_batch view{};
  double valid_share = 0;
  BufferWindows(uint32_t n, uint32_t seq_len, uint32_t od, uint32_t ad, std::size_t stored)
      : buffer(od, ad, stored) {
    sdk::Rng rng(2);
    std::vector<float> obs(od), next(od), act(ad);
    auto fill = [&](std::vector<float>& v) {
      for (float& x : v) x = static_cast<float>(rng.uniform(-1, 1));
    };
    for (int episode = 0; buffer.size() + 100 <= stored; ++episode) {
      const int length = 20 + static_cast<int>(rng.below(81));
      const bool terminal = episode % 3 == 0;
      fill(obs);
      for (int k = 0; k < length; ++k) {
        fill(act);
        fill(next);
        buffer.add(obs.data(), act.data(), -1.0f, next.data(), terminal && k + 1 == length ? 0.0f : 1.0f, false,
                   false);
        obs = next;
      }
      buffer.end_episode(terminal, 0.99);
    }
    storage.resize(n, seq_len, od, ad);
    buffer.sample_into(rng, n, seq_len, storage, 0);
    view = storage.view();
    const std::size_t rows = std::size_t{n} * seq_len;
    for (std::size_t k = 0; k < rows; ++k) valid_share += view.valid[k] != 0;
    valid_share /= static_cast<double>(rows);
  }
};

void row(const char* algo, const std::string& what, int od, int ad, double s) {
  std::printf("%-5s %-38s %2d/%-3d %10.4f %10.1f\n", algo, what.c_str(), od, ad, s * 1e3, 1.0 / s);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--quick") quick = true;
    else if (std::string(argv[i]) == "--only" && i + 1 < argc) only = argv[++i];
    else if (std::string(argv[i]) == "--hidden" && i + 1 < argc) only_width = std::stoi(argv[++i]);
  }
  std::printf("# siglab algorithms bench (1 thread, thread CPU time)\n");
  std::printf("%-5s %-38s %-6s %10s %10s\n", "algo", "setting", "obs/act", "ms/update", "updates/s");
  const int dims[][2] = {{2, 2}, {42, 7}};  // Navigation, Lift
  for (const auto& d : dims) {
    const int od = d[0], ad = d[1];
    int64_t t = 0;
    for (const std::vector<int>& hidden : {std::vector<int>{256, 256}, std::vector<int>{64, 64}}) {
      if (only_width > 0 && hidden[0] != only_width) continue;
      const std::string h = std::to_string(hidden[0]) + "/" + std::to_string(hidden[1]);
      algorithms::SacConfig sc = algorithms::SacConfig::defaults();
      sc.hidden = hidden;
      Windows one(256, 1, od, ad);
      if (wanted("sac") || wanted("gqe")) {
        algorithms::Sac sac(sc, od, ad, 1);
        row("sac", "batch 256, hidden " + h, od, ad, seconds_per_call([&] { sac.update(one.view, nullptr, t++); }, 0.5));
        // Acting on one observation, as the trainer does once per env step (and per imagined step).
        std::vector<float> action(static_cast<std::size_t>(ad));
        row("sac", "act on 1 observation, hidden " + h, od, ad,
            seconds_per_call([&] { sac.act(one.obs.data(), 1, false, action.data()); }, 0.2));
      }
      if (wanted("td3")) {
        algorithms::Td3Config tc = algorithms::Td3Config::defaults();
        tc.hidden = hidden;
        algorithms::Td3 td3(tc, od, ad, 1);
        row("td3", "batch 256, hidden " + h, od, ad, seconds_per_call([&] { td3.update(one.view, nullptr, t++); }, 0.5));
      }
      for (uint32_t n : {8u, 16u, 32u}) {
        if (!wanted("gqe")) break;
        algorithms::GqeConfig gc = algorithms::GqeConfig::defaults();
        gc.sac = sc;
        gc.n = n;
        algorithms::Gqe gqe(gc, od, ad, 1);
        Windows w(256, n, od, ad);
        row("gqe", "batch 256 x n " + std::to_string(n) + ", hidden " + h, od, ad,
            seconds_per_call([&] { gqe.update(w.view, nullptr, t++); }, 0.5));
        if (n != 32) continue;
        for (const std::size_t stored : {std::size_t{100000}, std::size_t{5000}}) {
          BufferWindows bw(256, n, od, ad, stored);
          char what[64];
          std::snprintf(what, sizeof what, "n 32, buffer %zuk (%.0f%% valid), %s", stored / 1000,
                        100 * bw.valid_share, h.c_str());
          row("gqe", what, od, ad, seconds_per_call([&] { gqe.update(bw.view, nullptr, t++); }, 0.5));
        }
      }
      if (wanted("oefd")) {
        algorithms::OefdConfig oc = algorithms::OefdConfig::defaults();
        oc.td3.hidden = hidden;
        algorithms::Oefd oefd(oc, od, ad, 1);
        Windows demos(128, 1, od, ad);
        row("oefd", "batch 256 + demos 128, hidden " + h, od, ad,
            seconds_per_call([&] { oefd.update(one.view, &demos.view, t++); }, 0.5));
      }
    }
    for (const uint32_t batch : {1024u, 256u}) {
      if (!wanted("cql")) break;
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
