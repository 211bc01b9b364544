// An env plugin loaded from the build's plugin folder through its C entry point, for tests that
// need real transitions of a task without the trainer.
#pragma once

#include <siglab/abi/plugin.h>

#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace siglab::test {

class PluginEnv {
 public:
  PluginEnv(const std::string& library, const std::string& component, const std::string& config = "{}") {
    const std::string path = std::string(SIGLAB_TEST_PLUGIN_DIR) + "/" + library;
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) throw std::runtime_error(path + ": " + dlerror());
    auto entry = reinterpret_cast<siglab_plugin_entry_fn>(dlsym(handle_, "siglab_plugin_entry"));
    if (!entry) throw std::runtime_error(path + ": no entry point");
    const siglab_plugin_descriptor* d = entry(SIGLAB_ABI_VERSION);
    for (uint32_t i = 0; d && i < d->component_count; ++i)
      if (component == d->components[i]->name) api_ = static_cast<const siglab_env_api*>(d->components[i]->api);
    if (!api_) throw std::runtime_error(path + ": no env " + component);
    host_.struct_size = sizeof host_;
    host_.abi_version = SIGLAB_ABI_VERSION;
    char err[256] = {};
    siglab_create_args a{};
    a.struct_size = sizeof a;
    a.abi_version = SIGLAB_ABI_VERSION;
    a.host = &host_;
    a.config_json = config.c_str();
    a.error = err;
    a.error_capacity = sizeof err;
    if (api_->create(&a, &inst_) != SIGLAB_OK) throw std::runtime_error(err);
    spec_.struct_size = sizeof spec_;
    api_->get_spec(inst_, &spec_);
    low_.assign(spec_.act_low, spec_.act_low + spec_.act_dim);
    high_.assign(spec_.act_high, spec_.act_high + spec_.act_dim);
  }
  ~PluginEnv() {
    if (inst_) api_->destroy(inst_);
    if (handle_) dlclose(handle_);
  }
  PluginEnv(const PluginEnv&) = delete;
  PluginEnv& operator=(const PluginEnv&) = delete;

  uint32_t obs_dim() const { return spec_.obs_dim; }
  uint32_t act_dim() const { return spec_.act_dim; }
  uint32_t horizon() const { return spec_.horizon; }
  void reset(uint64_t seed, float* obs) { check(api_->reset(inst_, seed, obs, spec_.obs_dim)); }
  // act in [-1,1], rescaled to the env's bounds as the host does.
  siglab_step_result step(const float* act, float* next) {
    std::vector<float> u(spec_.act_dim);
    for (uint32_t i = 0; i < spec_.act_dim; ++i) u[i] = low_[i] + (act[i] + 1.0f) * 0.5f * (high_[i] - low_[i]);
    siglab_step_result r{};
    r.struct_size = sizeof r;
    check(api_->step(inst_, u.data(), spec_.act_dim, next, spec_.obs_dim, &r));
    return r;
  }

 private:
  void check(siglab_status s) {
    if (s != SIGLAB_OK) throw std::runtime_error(api_->last_error(inst_));
  }
  void* handle_ = nullptr;
  const siglab_env_api* api_ = nullptr;
  siglab_instance* inst_ = nullptr;
  siglab_host host_{};
  siglab_env_spec spec_{};
  std::vector<float> low_, high_;
};

}  // namespace siglab::test
