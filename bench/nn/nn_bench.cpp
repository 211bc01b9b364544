// Speed and memory of one SAC and one TD3 update (batch 256, hidden 256-256) for the task sizes
// of the paper (obs/act 3/1, 27/4, 42/7), plus the pieces the time goes to: each GEMM shape of
// the networks, the element-wise passes, Adam. Prints figures; asserts nothing.
//
//   siglab_nn_bench [--quick]        (the build's plugin configuration: one thread)
//   siglab_nn_bench_omp [--quick]    (the same code with OpenMP: 1 and 2 Eigen threads)
#include <siglab/nn/adam.hpp>
#include <siglab/nn/gemm.hpp>
#include <siglab/nn/matrix.hpp>
#include <siglab/nn/param_ops.hpp>
#include "sac.hpp"
#include "td3.hpp"
#include "per_call.hpp"

#include <Eigen/Core>

#include <sys/resource.h>

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#endif

#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace siglab;

namespace {

bool quick = false;

// This machine is shared (other builds and tests run beside the bench), so wall time alone would
// measure the neighbours. Single-threaded figures use the calling thread's CPU time, which leaves
// out time spent descheduled (not the cache pollution of a busy neighbour); the load average is
// printed with the figures. Multi-threaded rows can only use wall time.
bool use_wall = false;

double now_s() {
  timespec ts{};
  clock_gettime(use_wall ? CLOCK_MONOTONIC : CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Warm calls first, then the mean seconds per call over at least min_s.
double seconds_per_call(const std::function<void()>& f, double min_s = 0.4) {
  if (quick) min_s /= 8;
  return bench::seconds_per_call(f, min_s, use_wall ? CLOCK_MONOTONIC : CLOCK_THREAD_CPUTIME_ID, 5);
}

double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

struct Batch {
  std::vector<float> obs, act, reward, next_obs, mask, mc;
  std::vector<uint8_t> flags;
  siglab_batch view{};
  Batch(uint32_t n, uint32_t od, uint32_t ad) {
    sdk::Rng rng(1);
    auto fill = [&](std::vector<float>& v, std::size_t k) {
      v.resize(k);
      for (float& x : v) x = static_cast<float>(rng.uniform(-1, 1));
    };
    fill(obs, std::size_t{n} * od);
    fill(act, std::size_t{n} * ad);
    fill(reward, n);
    fill(next_obs, std::size_t{n} * od);
    mask.assign(n, 1.0f);
    mc.assign(n, -10.0f);
    flags.assign(n, 0);
    view = siglab_batch{sizeof(siglab_batch), n, 1, od, ad, obs.data(), act.data(), reward.data(),
                        next_obs.data(), mask.data(), mc.data(), flags.data(), flags.data(), flags.data()};
  }
};

// FLOPs of one update, counted from the layer shapes (2 per multiply-add; bias, activations and
// Adam excluded: they are O(parameters + activations), listed separately).
struct Flops {
  double sac, td3;
};
Flops count_flops(int od, int ad, int n, int h) {
  const double B = n;
  auto mlp = [&](double in, double out) { return 2.0 * B * (in * h + double(h) * h + double(h) * out); };
  // forward: all layers; backward with parameter gradients: dW for all layers + dX for all but the
  // first; input-only backward: dX for all layers.
  auto bwd_params = [&](double in, double out) { return mlp(in, out) + 2.0 * B * (double(h) * h + double(h) * out); };
  auto bwd_input = [&](double in, double out) { return mlp(in, out); };
  const double q_in = od + ad;
  const double actor_sac = mlp(od, 2 * ad), critic = mlp(q_in, 1);
  // SAC: target (actor fwd + 2 target critic fwd), critic (2 fwd + 2 bwd), actor (actor fwd,
  // 2 critic fwd, 2 critic input bwd, actor bwd).
  const double sac = actor_sac + 2 * critic + 2 * critic + 2 * bwd_params(q_in, 1) + actor_sac + 2 * critic +
                     2 * bwd_input(q_in, 1) + bwd_params(od, 2 * ad);
  const double actor_td3 = mlp(od, ad);
  // TD3: target (target actor fwd + 2 target critic fwd), critic (2 fwd + 2 bwd), and every 2nd
  // update the actor (actor fwd, critic1 fwd, critic1 input bwd, actor bwd).
  const double td3 = actor_td3 + 2 * critic + 2 * critic + 2 * bwd_params(q_in, 1) +
                     0.5 * (actor_td3 + critic + bwd_input(q_in, 1) + bwd_params(od, ad));
  return {sac, td3};
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The core's FP32 FMA peak, measured: 12 independent FMA chains of the widest vector the build
// targets (enough to cover the latency), so the loop is throughput-bound. Zen 4 executes a 512-bit
// FMA as two 256-bit halves on its two FMA pipes: 32 FLOP/cycle, not the 64 of a core with two
// 512-bit FMA units. An AVX2 core (Zen 3, Haswell to Alder Lake) peaks at 32 with two 256-bit pipes.
template <int kLanes, class V, class Set1, class Fma>
double fma_chains(Set1 set1, Fma fma) {
  // Twelve named chains, not an array: GCC keeps an array of vectors in memory across the asm
  // barrier, and the loop then measures loads and stores.
  const V b = set1(0.999999f), c = set1(1e-7f);
  V a0 = set1(1.0f), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0, a8 = a0, a9 = a0, a10 = a0,
    a11 = a0;
  const long n = quick ? 5000000 : 40000000;
  const double t0 = now_s();
  for (long i = 0; i < n; ++i) {
    a0 = fma(a0, b, c); a1 = fma(a1, b, c); a2 = fma(a2, b, c); a3 = fma(a3, b, c);
    a4 = fma(a4, b, c); a5 = fma(a5, b, c); a6 = fma(a6, b, c); a7 = fma(a7, b, c);
    a8 = fma(a8, b, c); a9 = fma(a9, b, c); a10 = fma(a10, b, c); a11 = fma(a11, b, c);
    asm volatile("" : "+v"(a0), "+v"(a1), "+v"(a2), "+v"(a3), "+v"(a4), "+v"(a5), "+v"(a6), "+v"(a7),
                 "+v"(a8), "+v"(a9), "+v"(a10), "+v"(a11));
  }
  const double t = now_s() - t0;
  volatile float sink = a0[0] + a11[0];
  (void)sink;
  return static_cast<double>(n) * 12 * 2 * kLanes / t / 1e9;
}

double fma_peak_gflops() {
#if defined(__AVX512F__)
  return fma_chains<16, __m512>([](float x) { return _mm512_set1_ps(x); },
                                [](__m512 a, __m512 b, __m512 c) { return _mm512_fmadd_ps(a, b, c); });
#elif defined(__AVX2__) && defined(__FMA__)
  return fma_chains<8, __m256>([](float x) { return _mm256_set1_ps(x); },
                               [](__m256 a, __m256 b, __m256 c) { return _mm256_fmadd_ps(a, b, c); });
#else
  return 0.0;  // a portable build: no FMA to measure
#endif
}

void gemm_table() {
  std::printf("\n## GEMM shapes of one 256-256 network layer at batch 256 unless named (1 thread)\n");
  std::printf("%-34s %8s %8s %10s\n", "product (M x K x N)", "ld", "us", "GFLOP/s");
  struct Shape { const char* name; int m, k, n; int kind; };  // kind 0: W*X, 1: G*X^T, 2: W^T*G
  const Shape shapes[] = {{"hidden fwd  W(256x256) X", 256, 256, 256, 0},
                          {"hidden fwd  W x (batch 1: acting)", 256, 256, 1, 0},
                          {"hidden fwd  W X (batch 10)", 256, 256, 10, 0},
                          {"hidden dW   G X^T", 256, 256, 256, 1},
                          {"hidden dX   W^T G", 256, 256, 256, 2},
                          {"input fwd   W(256x4) X  (3/1)", 256, 4, 256, 0},
                          {"input fwd   W(256x49) X (42/7)", 256, 49, 256, 0},
                          {"input dW    G X^T (42/7)", 256, 49, 256, 1},
                          {"output fwd  W(1x256) X", 1, 256, 256, 0},
                          {"output dX   W^T G (1 row)", 256, 1, 256, 2},
                          {"64-wide fwd W(64x64) X", 64, 64, 256, 0},
                          {"64-wide dW  G X^T", 64, 64, 256, 1},
                          {"64-wide dX  W^T G", 64, 64, 256, 2}};
  for (const Shape& s : shapes) {
    for (bool padded : {false, true}) {
      // Page-aligned, separately allocated operands: the placement a naive allocator gives.
      auto ld_of = [&](int rows) { return padded ? nn::padded_ld(rows) : rows; };
      const int lda = ld_of(s.kind == 2 ? s.k : s.m);
      const int ldb = ld_of(s.kind == 1 ? s.n : s.k);
      const int ldc = ld_of(s.m);
      const std::size_t cols = 512;
      std::vector<float*> bufs;
      auto alloc = [&](int ld) {
        float* p = static_cast<float*>(std::aligned_alloc(4096, ((std::size_t(ld) * cols * 4) + 4095) / 4096 * 4096));
        std::memset(p, 0, std::size_t(ld) * cols * 4);
        bufs.push_back(p);
        return p;
      };
      float *A = alloc(lda), *Bm = alloc(ldb), *C = alloc(ldc);
      std::function<void()> f;
      if (s.kind == 0)
        f = [&] { nn::map_of(C, s.m, s.n, ldc).noalias() = nn::map_of((const float*)A, s.m, s.k, lda) * nn::map_of((const float*)Bm, s.k, s.n, ldb); };
      else if (s.kind == 1)
        f = [&] { nn::map_of(C, s.m, s.k, ldc).noalias() = nn::map_of((const float*)A, s.m, s.n, lda) * nn::map_of((const float*)Bm, s.k, s.n, ldb).transpose(); };
      else
        f = [&] { nn::map_of(C, s.m, s.n, ldc).noalias() = nn::map_of((const float*)A, s.k, s.m, lda).transpose() * nn::map_of((const float*)Bm, s.k, s.n, ldb); };
      const double t = seconds_per_call(f, 0.15);
      const double flops = 2.0 * s.m * s.k * s.n;
      std::printf("%-34s %8s %8.1f %10.1f\n", s.name, padded ? "padded" : "dense", t * 1e6, flops / t / 1e9);
      // The layers' own kernel (nn/gemm.hpp) where it takes the shape: forward, weight and input gradient.
      // Each returns whether the kernel took the shape (it declines others without writing).
      std::function<bool()> k;
      if (s.kind == 0)
        k = [&] { return nn::gemm_nn(nn::map_of((const float*)A, s.m, s.k, lda), nn::map_of((const float*)Bm, s.k, s.n, ldb), nn::map_of(C, s.m, s.n, ldc), false); };
      else if (s.kind == 1)
        k = [&] { return nn::gemm_nt(nn::map_of((const float*)A, s.m, s.n, lda), nn::map_of((const float*)Bm, s.k, s.n, ldb), nn::map_of(C, s.m, s.k, ldc), false); };
      else
        k = [&] { return nn::gemm_tn(nn::map_of((const float*)A, s.k, s.m, lda), nn::map_of((const float*)Bm, s.k, s.n, ldb), nn::map_of(C, s.m, s.n, ldc)); };
      if (padded && k && k()) {
        const double tk = seconds_per_call([&] { k(); }, 0.15);
        std::printf("%-34s %8s %8.1f %10.1f\n", s.name, "kernel", tk * 1e6, flops / tk / 1e9);
      }
      for (float* p : bufs) std::free(p);
    }
  }
}

void elementwise_table() {
  std::printf("\n## Element-wise passes and Adam (1 thread)\n");
  const int n = 256, h = 256;
  nn::Tensor y(h, n), g(h, n);
  y.map().setRandom();
  g.map().setRandom();
  Eigen::VectorXf b = Eigen::VectorXf::Random(h);
  const Eigen::Map<const Eigen::VectorXf> bm(b.data(), h);
  const double t_bias = seconds_per_call([&] { nn::add_bias_activate(y.map(), bm, nn::Activation::relu); }, 0.1);
  const double t_der = seconds_per_call([&] { nn::times_derivative(g.map(), y.cmap(), nn::Activation::relu); }, 0.1);
  const double t_db = seconds_per_call([&] { b = g.cmap().rowwise().sum(); }, 0.1);
  std::printf("bias + ReLU over 256x256            %8.1f us\n", t_bias * 1e6);
  std::printf("ReLU derivative mask over 256x256   %8.1f us\n", t_der * 1e6);
  std::printf("bias gradient (row sums) 256x256    %8.1f us\n", t_db * 1e6);
  for (std::size_t size : {std::size_t{68353}, std::size_t{3 * 68353}}) {
    std::vector<float> p(size, 0.1f), gr(size, 0.01f), tgt(size, 0.0f);
    nn::Adam adam(size, {});
    const double t_adam = seconds_per_call([&] { adam.step(p, gr); }, 0.1);
    const double t_soft = seconds_per_call([&] { nn::soft_update(tgt, p, 0.005f); }, 0.1);
    std::printf("Adam step over %7zu floats         %8.1f us\n", size, t_adam * 1e6);
    std::printf("soft update over %7zu floats       %8.1f us\n", size, t_soft * 1e6);
  }
}

void algorithm_table(const std::vector<int>& threads) {
  std::printf("\n## One update at batch 256, hidden 256-256\n");
  std::printf("%-5s %-7s %7s %10s %10s %12s %10s\n", "algo", "obs/act", "threads", "ms/update", "updates/s", "GFLOP/update", "GFLOP/s");
  const int dims[][2] = {{3, 1}, {27, 4}, {42, 7}};
  for (int nt : threads) {
    Eigen::setNbThreads(nt);
    use_wall = nt > 1;
    for (const auto& d : dims) {
      Batch b(256, d[0], d[1]);
      const Flops fl = count_flops(d[0], d[1], 256, 256);
      algorithms::Sac sac(algorithms::SacConfig::defaults(), d[0], d[1], 1);
      int64_t t = 0;
      const double ts = seconds_per_call([&] { sac.update(b.view, nullptr, t++); }, 1.0);
      std::printf("%-5s %2d/%-3d %7d %10.3f %10.1f %12.3f %10.1f\n", "sac", d[0], d[1], Eigen::nbThreads(), ts * 1e3,
                  1.0 / ts, fl.sac / 1e9, fl.sac / ts / 1e9);
      algorithms::Td3 td3(algorithms::Td3Config::defaults(), d[0], d[1], 1);
      const double tt = seconds_per_call([&] { td3.update(b.view, nullptr, t++); }, 1.0);
      std::printf("%-5s %2d/%-3d %7d %10.3f %10.1f %12.3f %10.1f\n", "td3", d[0], d[1], Eigen::nbThreads(), tt * 1e3,
                  1.0 / tt, fl.td3 / 1e9, fl.td3 / tt / 1e9);
    }
  }
}

void sac_phases() {
  std::printf("\n## Where one SAC update goes (obs/act 3/1 and 42/7, hidden 256-256 and 64-64, 1 thread)\n");
  Eigen::setNbThreads(1);
  for (const int width : {256, 64}) {
    for (const auto& d : {std::array<int, 2>{3, 1}, std::array<int, 2>{42, 7}}) {
      Batch b(256, d[0], d[1]);
      algorithms::SacConfig config = algorithms::SacConfig::defaults();
      config.hidden = {width, width};
      algorithms::Sac sac(config, d[0], d[1], 1);
      sac.compute_target(b.view);
      const double t_target = seconds_per_call([&] { sac.compute_target(b.view); }, 0.3);
      const double t_critic = seconds_per_call([&] { sac.critic_loss(b.view); }, 0.3);
      const double t_actor = seconds_per_call([&] { sac.actor_loss(b.view); }, 0.3);
      nn::Adam a1(sac.critic(0).net().params().size(), {});
      const double t_adam = seconds_per_call([&] { a1.step(sac.critic(0).net().params(), sac.critic(0).net().grads()); }, 0.3);
      const double t_soft = seconds_per_call([&] {
        nn::soft_update(sac.target_critic(0).net().params(), sac.critic(0).net().params(), 0.005f);
      }, 0.3);
      int64_t t = 0;
      const double t_all = seconds_per_call([&] { sac.update(b.view, nullptr, t++); }, 0.5);
      std::printf("%d-%d, obs/act %d/%d: target %.3f ms, critic fwd+bwd %.3f ms, actor fwd+bwd %.3f ms, "
                  "3 x Adam %.3f ms, 2 x soft update %.3f ms; sum %.3f ms, whole update %.3f ms\n",
                  width, width, d[0], d[1], t_target * 1e3, t_critic * 1e3, t_actor * 1e3, 3 * t_adam * 1e3, 2 * t_soft * 1e3,
                  (t_target + t_critic + t_actor + 3 * t_adam + 2 * t_soft) * 1e3, t_all * 1e3);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--quick") quick = true;
#ifdef SIGLAB_BENCH_OPENMP
  const std::vector<int> threads{1, 2};
  std::printf("# siglab nn bench (OpenMP build: Eigen threads 1 and 2)\n");
#else
  const std::vector<int> threads{1};
  std::printf("# siglab nn bench (plugin build: Eigen single-threaded)\n");
#endif
  std::printf("load average (1 min) at start %.2f; 1-thread times are thread CPU time, 2-thread rows wall time\n",
              load_average());
  Eigen::setNbThreads(1);
  std::printf("FP32 FMA peak of one core, measured: %.1f GFLOP/s\n", fma_peak_gflops());
  gemm_table();
  elementwise_table();
  sac_phases();
  algorithm_table(threads);
  std::printf("\npeak RSS %.1f MiB; load average (1 min) at the end %.2f\n", peak_rss_mib(), load_average());
  return 0;
}
