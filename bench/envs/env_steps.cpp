// Env steps per second for the ODE tasks, through the plugin C table (as the host calls them),
// on the calling thread only. Random policy: uniform actions in [-1,1]; resets are counted in
// the time. Prints one line per task: steps per second of wall time and of the thread's CPU time.
// Pin it to one core for figures: taskset -c 0 build/bin/siglab_bench_envs
//
//   siglab_bench_envs [--steps N | --episodes N] [--seed S] [--policy random|demo] [--config JSON] [task ...]
//   (tasks: navigation extraction push lift door). Episodes use seeds S, S+1, ... (default 1); the
//   random policy's generator is seeded with S too. --episodes N runs until N episodes have ended
//   (success rates over a fixed seed range).
#include "door.hpp"
#include "extraction.hpp"
#include "lift.hpp"
#include "navigation.hpp"
#include "push.hpp"

#include <siglab/sdk/plugin.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

namespace {

// CPU time of the calling thread: on a shared, loaded machine it counts only the time this thread
// ran, so it is steadier than wall time (both are printed).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Figures {
  double steps_per_s;      // wall clock
  double steps_per_cpu_s;  // thread CPU time
  uint64_t steps, episodes, successes;
};

// Runs `steps` steps, or (episodes > 0) until that many episodes have ended.
Figures run(const siglab_env_api* api, uint64_t steps, uint64_t episodes_wanted, uint64_t first_seed, bool demo,
            const char* config) {
  siglab_create_args args{};
  args.struct_size = sizeof args;
  args.abi_version = SIGLAB_ABI_VERSION;
  args.config_json = config;
  char error[256] = "";
  args.error = error;
  args.error_capacity = sizeof error;
  siglab_instance* env = nullptr;
  if (api->create(&args, &env) != SIGLAB_OK) {
    std::fprintf(stderr, "create failed: %s\n", error);
    std::exit(1);
  }
  siglab_env_spec spec{};
  spec.struct_size = sizeof spec;
  api->get_spec(env, &spec);
  std::vector<float> obs(spec.obs_dim), act(spec.act_dim);
  siglab::sdk::Rng rng(12344 + first_seed);  // 12345 at the default seed, as before --seed
  uint64_t episodes = 1, successes = 0, seed = first_seed, i = 0;
  api->reset(env, seed, obs.data(), spec.obs_dim);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  for (; episodes_wanted ? episodes <= episodes_wanted : i < steps; ++i) {
    if (demo) api->demo_act(env, act.data(), spec.act_dim);
    else
      for (float& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    siglab_step_result r{};
    r.struct_size = sizeof r;
    if (api->step(env, act.data(), spec.act_dim, obs.data(), spec.obs_dim, &r) != SIGLAB_OK) {
      std::fprintf(stderr, "step failed: %s\n", api->last_error(env));
      r.terminated = 1;
    }
    if (r.success) ++successes;
    if (r.terminated || r.truncated) {
      if (++episodes <= episodes_wanted || !episodes_wanted) api->reset(env, ++seed, obs.data(), spec.obs_dim);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double c = thread_cpu_seconds() - c0;
  api->destroy(env);
  return {i / s, i / c, i, episodes - 1, successes};
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t steps = 0, episodes = 0, seed = 1;
  bool demo = false;
  const char* config = "{}";
  std::vector<std::string> tasks;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--episodes") && i + 1 < argc) episodes = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--config") && i + 1 < argc) config = argv[++i];
    else if (!std::strcmp(argv[i], "--policy") && i + 1 < argc) demo = !std::strcmp(argv[++i], "demo");
    else tasks.emplace_back(argv[i]);
  }
  if (tasks.empty()) tasks = {"navigation", "extraction", "push", "lift", "door"};
  for (const std::string& t : tasks) {
    const siglab_env_api* api = nullptr;
    uint64_t n = steps;
    if (t == "navigation") api = siglab::sdk::detail::env_table<siglab::envs::Navigation>(), n = n ? n : 2000000;
    else if (t == "extraction") api = siglab::sdk::detail::env_table<siglab::envs::Extraction>(), n = n ? n : 20000;
    else if (t == "push") api = siglab::sdk::detail::env_table<siglab::envs::Push>(), n = n ? n : 20000;
    else if (t == "lift") api = siglab::sdk::detail::env_table<siglab::envs::Lift>(), n = n ? n : 10000;
    else if (t == "door") api = siglab::sdk::detail::env_table<siglab::envs::Door>(), n = n ? n : 10000;
    else {
      std::fprintf(stderr, "unknown task %s\n", t.c_str());
      return 2;
    }
    const Figures f = run(api, n, episodes, seed, demo, config);
    std::printf("%-10s %-6s %10.0f steps/s wall %10.0f steps/s cpu  (%llu steps, %llu episodes ended, %llu successes)\n",
                t.c_str(), demo ? "demo" : "random", f.steps_per_s, f.steps_per_cpu_s, (unsigned long long)f.steps,
                (unsigned long long)f.episodes, (unsigned long long)f.successes);
  }
  return 0;
}
