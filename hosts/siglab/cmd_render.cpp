// siglab render: one episode of an env drawn as SVG, from above and from the side at several
// steps, so a person can see that the task is what it claims.
#include "cli_common.hpp"
#include "commands.hpp"
#include "scene_svg.hpp"

#include <siglab/run/demonstrations.hpp>
#include <siglab/run/json_schema.hpp>

#include <siglab/sdk/random.hpp>

#include <fstream>
#include <iostream>
#include <memory>

namespace siglab::cli {
namespace {

struct Options {
  std::string env, policy = "demo", out;
  std::vector<std::string> sets, plugin_dirs;
  uint64_t seed = 1;
  int frames = 5;
};

std::vector<siglab_scene_shape> shapes_of(const siglab_env_scene& scene) {
  uint32_t count = 0;
  scene.get_shapes(scene.context, nullptr, sizeof(siglab_scene_shape), 0, &count);
  std::vector<siglab_scene_shape> shapes(count);
  if (count > 0 &&
      scene.get_shapes(scene.context, shapes.data(), sizeof(siglab_scene_shape), count, &count) != SIGLAB_OK)
    throw std::runtime_error("the env's scene extension failed to list its shapes");
  shapes.resize(count);
  return shapes;
}

int run_render(const Options& o) {
  std::unique_ptr<plugin::EnvInstance> env;
  const siglab_env_scene* scene = nullptr;
  try {
    if (o.policy != "demo" && o.policy != "random")
      throw run::ConfigError("--policy: '" + o.policy + "' is not one of demo, random");
    env = make_env(load_registry(o.plugin_dirs), o.env, o.sets, o.seed);
    scene = static_cast<const siglab_env_scene*>(env->extension(SIGLAB_ENV_SCENE_ID));
    if (scene == nullptr) throw run::ConfigError("env '" + o.env + "' does not offer " SIGLAB_ENV_SCENE_ID " (nothing to draw)");
    if (o.policy == "demo" && !env->spec().has_demonstrator)
      throw run::ConfigError("env '" + o.env + "' has no scripted demonstrator: use --policy random");
  } catch (const std::exception& e) {
    std::cerr << "siglab render: " << e.what() << "\n";
    return kExitUsage;
  }

  const sdk::EnvSpec& spec = env->spec();
  sdk::Rng rng(o.seed);
  std::vector<float> obs(spec.obs_dim), act(spec.act_dim), unit(spec.act_dim);
  std::vector<SceneSnapshot> all;
  bool success = false;
  try {
    env->reset(rng.derive(0), obs.data());
    all.push_back({0, 0.0, false, shapes_of(*scene), {}});
    all.back().trail.push_back(robot_centre(all.back().shapes));
    double ret = 0.0;
    for (uint32_t t = 1; t <= spec.horizon; ++t) {
      if (o.policy == "demo") {
        env->demo_act(act.data());
      } else {
        for (auto& u : unit) u = float(rng.uniform(-1.0, 1.0));
        run::to_env_units(spec, unit.data(), act.data());
      }
      const siglab_step_result r = env->step(act.data(), obs.data());
      ret += r.reward;
      success = success || r.success;
      all.push_back({int(t), ret, success, shapes_of(*scene), all.back().trail});
      all.back().trail.push_back(robot_centre(all.back().shapes));
      if (r.terminated || r.truncated) break;
    }
  } catch (const std::exception& e) {
    std::cerr << "siglab render: " << e.what() << "\n";
    return kExitRunFailed;
  }
  // Evenly spaced snapshots, always the first and the last.
  std::vector<SceneSnapshot> picked;
  const int frames = std::max(2, std::min<int>(o.frames, int(all.size())));
  for (int i = 0; i < frames; ++i) picked.push_back(all[size_t(i) * (all.size() - 1) / size_t(frames - 1)]);
  const std::string title = o.env + ", policy " + o.policy + ", seed " + std::to_string(o.seed) + ": " +
                            std::to_string(all.size() - 1) + " steps, " + (success ? "success" : "no success");
  try {
    refuse_overwrite("--out", o.out);
  } catch (const std::exception& e) {
    std::cerr << "siglab render: " << e.what() << "\n";
    return kExitUsage;
  }
  std::ofstream out(o.out);
  if (!out) {
    std::cerr << "siglab render: " << o.out << ": cannot write\n";
    return kExitUsage;
  }
  out << scene_svg(title, picked);
  std::cout << "wrote " << o.out << " (" << title << ")\n";
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Draw one episode of an env as SVG (from above and the side, several steps)");
  auto o = std::make_shared<Options>();
  cmd->add_option("--env", o->env, "Env component name, e.g. extraction")->required();
  cmd->add_option("--policy", o->policy, "demo (the scripted demonstrator) or random")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the episode")->capture_default_str();
  cmd->add_option("--frames", o->frames, "Snapshots to draw")->capture_default_str()->check(CLI::Range(2, 20));
  cmd->add_option("--set", o->sets, "Env config key=value; repeatable");
  cmd->add_option("--out", o->out, "Output SVG file")->required();
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  return {cmd, [o] { return run_render(*o); }};
}

}  // namespace siglab::cli
