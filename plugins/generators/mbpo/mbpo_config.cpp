#include "mbpo_config.hpp"

#include <siglab/sdk/config.hpp>

namespace siglab::mbpo {

const char* const kMbpoConfigSchema = R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "members": {"type": "integer", "default": 7, "minimum": 1, "maximum": 64, "description": "ensemble members (official: 7)"},
    "elites": {"type": "integer", "default": 5, "minimum": 1, "maximum": 64, "description": "members with the lowest holdout error that make the rollouts (official: 5)"},
    "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 4096}, "maxItems": 16, "default": [200, 200, 200, 200], "description": "hidden widths of each member (SiLU)"},
    "weight_decay": {"type": "array", "items": {"type": "number", "minimum": 0}, "maxItems": 17, "default": [0.000025, 0.00005, 0.000075, 0.000075, 0.0001], "description": "L2 decay of each Linear layer's weights, wd/2 ||W||^2 (one per layer: hidden widths + 1; official constructor.py)"},
    "lr": {"type": "number", "default": 0.001, "minimum": 0, "description": "Adam learning rate of the ensemble"},
    "batch_size": {"type": "integer", "default": 256, "minimum": 1, "maximum": 65536, "description": "rows per member per training step"},
    "bound_penalty": {"type": "number", "default": 0.01, "minimum": 0, "description": "weight of sum(max_logvar) - sum(min_logvar), which keeps the learned log-variance bounds tight"},
    "train_every": {"type": "integer", "default": 250, "minimum": 1, "maximum": 1000000, "description": "retrain the ensemble (and roll out) every k timesteps (official model_train_freq)"},
    "holdout_ratio": {"type": "number", "default": 0.2, "minimum": 0, "maximum": 0.9, "description": "share of the real buffer held out for early stopping and elites"},
    "max_holdout": {"type": "integer", "default": 5000, "minimum": 1, "maximum": 10000000, "description": "cap on held-out rows"},
    "holdout": {"type": "string", "enum": ["random", "recent"], "default": "random", "description": "which rows are held out: random (official) or the most recent"},
    "patience": {"type": "integer", "default": 5, "minimum": 0, "maximum": 10000, "description": "epochs in a row with no member improving before training stops (official max_epochs_since_update)"},
    "improvement": {"type": "number", "default": 0.01, "minimum": 0, "maximum": 1, "description": "relative holdout improvement of a member that resets the patience"},
    "max_epochs": {"type": "integer", "default": 0, "minimum": 0, "maximum": 100000, "description": "cap on epochs per retrain; 0: none (official)"},
    "rollouts_per_step": {"type": "integer", "default": 400, "minimum": 0, "maximum": 100000, "description": "model rollouts per env step: rollouts_per_step x train_every start states after each retrain (official 100k / 250)"},
    "rollout_schedule": {"type": "array", "items": {"type": "integer", "minimum": 0, "maximum": 1000000}, "minItems": 4, "maxItems": 4, "default": [20, 150, 1, 15], "description": "[start_epoch, end_epoch, min_length, max_length]: rollout length min_length up to start_epoch, then linear to max_length at end_epoch (official Hopper)"},
    "epoch_length": {"type": "integer", "default": 1000, "minimum": 1, "maximum": 100000000, "description": "env steps per epoch of the schedule and of retention"},
    "retain_epochs": {"type": "integer", "default": 1, "minimum": 1, "maximum": 1000, "description": "epochs of rollouts the imagined buffer keeps: capacity retain_epochs x rollouts_per_step x epoch_length x rollout length"},
    "deterministic": {"type": "boolean", "default": false, "description": "rollouts take the chosen elite's mean instead of a sample"},
    "max_disagreement": {"type": "number", "default": 0, "minimum": 0, "description": "> 0: a rollout ends before a step whose ensemble disagreement (std of the elites' mean next states, averaged over entries) passes this"},
    "obs_bounds": {"type": "string", "enum": ["clip", "cut"], "default": "clip", "description": "a predicted state outside the observation bounds the task declares is clamped into them (as the tasks clamp their own states) or ends the rollout before that step"},
    "rollout_chunk": {"type": "integer", "default": 4096, "minimum": 1, "maximum": 1000000, "description": "start states rolled out side by side (bounds memory; results do not depend on it beyond float summation order)"},
    "real_ratio": {"type": "number", "default": 0.05, "minimum": 0, "maximum": 1, "description": "share of each policy batch drawn from real data"},
    "updates_per_step": {"type": "integer", "default": 20, "minimum": 1, "maximum": 1000, "description": "policy updates per timestep (official 20)"}
  }
})json";

MbpoConfig MbpoConfig::from_json(const nlohmann::json& j) {
  const sdk::ConfigReader r(j, "mbpo", kMbpoConfigSchema);
  MbpoConfig c;
  r.read("members", c.members);
  r.read("elites", c.elites);
  c.hidden = r.widths("hidden");
  c.weight_decay = r.get<std::vector<float>>("weight_decay");
  r.read("lr", c.lr);
  r.read("batch_size", c.batch_size);
  r.read("bound_penalty", c.bound_penalty);
  r.read("train_every", c.train_every);
  r.read("holdout_ratio", c.holdout_ratio);
  r.read("max_holdout", c.max_holdout);
  c.holdout = r.choice<HoldoutKind>("holdout", {{"random", HoldoutKind::random}, {"recent", HoldoutKind::recent}});
  r.read("patience", c.patience);
  r.read("improvement", c.improvement);
  r.read("max_epochs", c.max_epochs);
  r.read("rollouts_per_step", c.rollouts_per_step);
  const auto schedule = r.get<std::vector<int64_t>>("rollout_schedule");
  r.require(schedule.size() == 4, "rollout_schedule must be [start_epoch, end_epoch, min_length, max_length]");
  std::copy(schedule.begin(), schedule.end(), c.rollout_schedule.begin());
  r.read("epoch_length", c.epoch_length);
  r.read("retain_epochs", c.retain_epochs);
  r.read("deterministic", c.deterministic);
  r.read("max_disagreement", c.max_disagreement);
  c.clip_to_bounds = r.choice<bool>("obs_bounds", {{"clip", true}, {"cut", false}});
  r.read("rollout_chunk", c.rollout_chunk);
  r.read("real_ratio", c.real_ratio);
  r.read("updates_per_step", c.updates_per_step);
  r.require(c.elites <= c.members, "elites must be <= members");
  r.require(c.weight_decay.size() == c.hidden.size() + 1,
            "weight_decay needs one value per Linear layer (" + std::to_string(c.hidden.size() + 1) + " for hidden of " +
                std::to_string(c.hidden.size()) + " widths)");
  for (float wd : c.weight_decay) r.require(wd >= 0, "weight_decay values must be >= 0");
  r.require(c.rollout_schedule[0] <= c.rollout_schedule[1], "rollout_schedule: start_epoch must be <= end_epoch");
  r.require(c.rollout_schedule[2] <= c.rollout_schedule[3], "rollout_schedule: min_length must be <= max_length");
  r.require(c.rollout_schedule[3] <= 10000, "rollout_schedule: max_length must be <= 10000");
  r.require(c.real_ratio >= 0 && c.real_ratio <= 1, "real_ratio must be in [0, 1]");
  return c;
}

}  // namespace siglab::mbpo
