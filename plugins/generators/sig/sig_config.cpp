#include "sig_config.hpp"

#include <siglab/sdk/types.hpp>

#include <set>
#include <string>

namespace siglab::sig {

const char* const kSigConfigSchema = R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "hidden": {"type": "array", "default": [256, 256], "description": "hidden widths of SIM, AVM and RIM (ReLU): three Linear layers in -> 256 -> 256 -> out"},
    "sim_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of SIM f(s,a)"},
    "avm_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of AVM g(s,s')"},
    "rim_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of RIM h(s')"},
    "batch_size": {"type": "integer", "default": 256, "minimum": 1, "description": "real transitions per SSG update (one update per timestep)"},
    "avm": {"type": "boolean", "default": true, "description": "false: the w/o AVM ablation (L_SA = L_S)"},
    "standardize_delta": {"type": "boolean", "default": true, "description": "SIM's net predicts s' - s in units of its running mean/std (a fixed affine map inside f; the losses are unchanged)"},
    "std_floor": {"type": "number", "default": 0.001, "minimum": 0, "description": "smallest std the running input standardiser divides by"},
    "eps0": {"type": "number", "default": 0.01, "minimum": 0, "description": "reward filter half-width around each reward level (eq. 8)"},
    "uncertain": {"type": "string", "enum": ["discard", "truncate"], "default": "discard", "description": "an uncertain reward drops the whole imagined trajectory (paper) or keeps the steps before it"},
    "r_max": {"type": "number", "default": 0.125, "minimum": 0, "maximum": 1, "description": "largest imagined share of a policy batch (table 1)"},
    "eps": {"type": "number", "default": 0.5, "minimum": 0, "description": "switch threshold on mu_t (table 1)"},
    "tau": {"type": "number", "default": 0.2, "minimum": 0, "description": "switch threshold on sigma_t (table 1)"},
    "k_consecutive": {"type": "integer", "default": 1000, "minimum": 1, "description": "K: timesteps mu < eps and sigma < tau must hold in a row (eq. 14)"},
    "loss_window": {"type": "integer", "default": 0, "minimum": 0, "description": "0: mu_t, sigma_t over all timesteps (eq. 13); N: over the last N"},
    "horizon": {"type": "integer", "default": 0, "minimum": 0, "description": "h_env of eq. 11; 0 takes the task's horizon"},
    "imagine_batch": {"type": "integer", "default": 1, "minimum": 1, "description": "B: B trajectories every B timesteps (1: one per timestep, the paper)"}
  }
})json";

namespace {

[[noreturn]] void bad_config(const std::string& what) {
  throw sdk::Error(SIGLAB_E_BAD_CONFIG, "sig config: " + what);
}

template <class T>
T read(const nlohmann::json& j, const char* key, T fallback) {
  if (!j.contains(key)) return fallback;
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    bad_config(std::string(key) + " has the wrong type");
  }
}

}  // namespace

SigConfig SigConfig::from_json(const nlohmann::json& j) {
  if (!j.is_object()) bad_config("not an object");
  static const std::set<std::string> known = {
      "hidden", "sim_lr", "avm_lr", "rim_lr", "batch_size", "avm", "std_floor", "standardize_delta", "eps0", "uncertain",
      "r_max", "eps", "tau", "k_consecutive", "loss_window", "horizon", "imagine_batch"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) bad_config("unknown key \"" + key + "\"");
  SigConfig c;
  c.hidden = read(j, "hidden", c.hidden);
  if (c.hidden.empty()) bad_config("hidden needs at least one layer");
  for (int h : c.hidden)
    if (h <= 0 || h > 65536) bad_config("hidden widths must be in 1..65536");
  c.sim_lr = read(j, "sim_lr", c.sim_lr);
  c.avm_lr = read(j, "avm_lr", c.avm_lr);
  c.rim_lr = read(j, "rim_lr", c.rim_lr);
  c.batch_size = read(j, "batch_size", c.batch_size);
  c.use_avm = read(j, "avm", c.use_avm);
  c.std_floor = read(j, "std_floor", c.std_floor);
  c.standardize_delta = read(j, "standardize_delta", c.standardize_delta);
  c.eps0 = read(j, "eps0", c.eps0);
  const std::string u = read<std::string>(j, "uncertain", "discard");
  if (u == "discard") c.uncertain = UncertainPolicy::discard;
  else if (u == "truncate") c.uncertain = UncertainPolicy::truncate;
  else bad_config("uncertain must be \"discard\" or \"truncate\"");
  c.r_max = read(j, "r_max", c.r_max);
  c.eps = read(j, "eps", c.eps);
  c.tau = read(j, "tau", c.tau);
  c.k_consecutive = read(j, "k_consecutive", c.k_consecutive);
  c.loss_window = read(j, "loss_window", c.loss_window);
  c.horizon = read(j, "horizon", c.horizon);
  c.imagine_batch = read(j, "imagine_batch", c.imagine_batch);
  if (!(c.sim_lr >= 0 && c.avm_lr >= 0 && c.rim_lr >= 0)) bad_config("learning rates must be >= 0");
  if (c.batch_size == 0) bad_config("batch_size must be >= 1");
  if (!(c.std_floor >= 0)) bad_config("std_floor must be >= 0");
  if (!(c.eps0 >= 0)) bad_config("eps0 must be >= 0");
  if (!(c.r_max >= 0 && c.r_max <= 1)) bad_config("r_max must be in [0, 1]");
  if (!(c.eps >= 0 && c.tau >= 0)) bad_config("eps and tau must be >= 0");
  if (c.k_consecutive < 1) bad_config("k_consecutive must be >= 1");
  if (c.loss_window < 0 || c.horizon < 0) bad_config("loss_window and horizon must be >= 0");
  if (c.imagine_batch == 0) bad_config("imagine_batch must be >= 1");
  return c;
}

}  // namespace siglab::sig
