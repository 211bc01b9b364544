#include "sig_config.hpp"

#include <siglab/sdk/config.hpp>

namespace siglab::sig {

const char* const kSigConfigSchema = R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 4096}, "maxItems": 16, "default": [256, 256], "description": "hidden widths of SIM, AVM and RIM (ReLU): three Linear layers in -> 256 -> 256 -> out"},
    "sim_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of SIM f(s,a)"},
    "avm_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of AVM g(s,s')"},
    "rim_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of RIM h(s')"},
    "batch_size": {"type": "integer", "default": 256, "minimum": 1, "maximum": 65536, "description": "real transitions per SSG update"},
    "train_every": {"type": "integer", "default": 1, "minimum": 1, "maximum": 1000000, "description": "one SSG update every k timesteps (1: every timestep, the paper); SII sees one loss per update, so k_consecutive and loss_window then count updates, and the held-out counts are per update"},
    "avm": {"type": "boolean", "default": true, "description": "false: the w/o AVM ablation (L_SA = L_S)"},
    "standardize_delta": {"type": "boolean", "default": true, "description": "SIM's net predicts s' - s in units of its running mean/std (a fixed affine map inside f; the losses are unchanged)"},
    "std_floor": {"type": "number", "default": 0.001, "minimum": 0, "description": "smallest std the running input standardiser divides by"},
    "rim": {"type": "string", "enum": ["levels", "l1"], "default": "levels", "description": "RIM: a classifier over the task's reward levels (class-weighted cross-entropy, sees rare goal and collision steps), or l1, the paper's regression (on sparse tasks it fits the median level and never labels a rare one)"},
    "rim_weights": {"type": "string", "enum": ["balanced", "sqrt", "none"], "default": "balanced", "description": "levels: class weights of RIM's cross-entropy from the label counts so far: balanced total / (levels seen x count), its square root, or none"},
    "rim_confidence": {"type": "number", "default": 0.9, "minimum": 0, "maximum": 1, "description": "levels: an imagined step is labelled only when its most probable level has at least this probability; otherwise it is uncertain"},
    "eps0": {"type": "number", "default": 0.01, "minimum": 0, "description": "l1: reward filter half-width around each reward level (eq. 8)"},
    "holdout": {"type": "number", "default": 0.1, "minimum": 0, "maximum": 0.5, "description": "share of real transitions (by a hash of their contents) SSG never trains on; RIM's recall and precision per level are measured on them"},
    "obs_bounds": {"type": "string", "enum": ["clip", "cut", "off"], "default": "clip", "description": "an imagined state outside the env's declared observation bounds is clamped into them, ends its trajectory there, or is left as it is"},
    "uncertain": {"type": "string", "enum": ["discard", "truncate"], "default": "discard", "description": "an uncertain reward drops the whole imagined trajectory (paper) or keeps the steps before it"},
    "r_max": {"type": "number", "default": 0.125, "minimum": 0, "maximum": 1, "description": "largest imagined share of a policy batch (table 1)"},
    "eps": {"type": "number", "default": 0.5, "minimum": 0, "description": "switch threshold on mu_t (table 1)"},
    "tau": {"type": "number", "default": 0.2, "minimum": 0, "description": "switch threshold on sigma_t (table 1)"},
    "k_consecutive": {"type": "integer", "default": 1000, "minimum": 1, "maximum": 100000000, "description": "K: timesteps mu < eps and sigma < tau must hold in a row (eq. 14)"},
    "loss_window": {"type": "integer", "default": 0, "minimum": 0, "maximum": 100000000, "description": "0: mu_t, sigma_t over all timesteps (eq. 13); N: over the last N"},
    "schedule_loss": {"type": "string", "enum": ["l_ssg", "without_l_a"], "default": "l_ssg", "description": "the loss SII's schedules and switch read: L_ssg = L_S + L_A + L_R (the paper), or L_S + L_R, AVM still training with SIM (the same as l_ssg without AVM)"},
    "horizon": {"type": "integer", "default": 0, "minimum": 0, "maximum": 100000, "description": "h_env of eq. 11; 0 takes the task's horizon"},
    "imagine_batch": {"type": "integer", "default": 1, "minimum": 1, "maximum": 100000, "description": "B: B trajectories every B timesteps (1: one per timestep, the paper)"}
  }
})json";

SigConfig SigConfig::from_json(const nlohmann::json& j) {
  const sdk::ConfigReader r(j, "sig", kSigConfigSchema);
  SigConfig c;
  c.hidden = r.widths("hidden");
  r.read("sim_lr", c.sim_lr);
  r.read("avm_lr", c.avm_lr);
  r.read("rim_lr", c.rim_lr);
  r.read("batch_size", c.batch_size);
  r.read("train_every", c.train_every);
  r.read("avm", c.use_avm);
  r.read("std_floor", c.std_floor);
  r.read("standardize_delta", c.standardize_delta);
  c.rim = r.choice<RimKind>("rim", {{"levels", RimKind::levels}, {"l1", RimKind::l1}});
  c.rim_weights = r.choice<RimWeights>("rim_weights",
                           {{"balanced", RimWeights::balanced}, {"sqrt", RimWeights::sqrt}, {"none", RimWeights::none}});
  r.read("rim_confidence", c.rim_confidence);
  r.read("eps0", c.eps0);
  r.read("holdout", c.holdout);
  c.obs_bounds = r.choice<BoundsPolicy>("obs_bounds",
                          {{"clip", BoundsPolicy::clip}, {"cut", BoundsPolicy::cut}, {"off", BoundsPolicy::off}});
  c.uncertain = r.choice<UncertainPolicy>("uncertain",
                         {{"discard", UncertainPolicy::discard}, {"truncate", UncertainPolicy::truncate}});
  r.read("r_max", c.r_max);
  r.read("eps", c.eps);
  r.read("tau", c.tau);
  r.read("k_consecutive", c.k_consecutive);
  r.read("loss_window", c.loss_window);
  r.read("horizon", c.horizon);
  c.schedule_loss = r.choice<ScheduleLoss>("schedule_loss",
                             {{"l_ssg", ScheduleLoss::l_ssg}, {"without_l_a", ScheduleLoss::without_l_a}});
  r.read("imagine_batch", c.imagine_batch);
  r.require(c.sim_lr >= 0 && c.avm_lr >= 0 && c.rim_lr >= 0, "learning rates must be >= 0");
  r.require(c.batch_size >= 1, "batch_size must be >= 1");
  r.require(c.train_every >= 1, "train_every must be >= 1");
  r.require(c.std_floor >= 0, "std_floor must be >= 0");
  r.require(c.eps0 >= 0, "eps0 must be >= 0");
  r.require(c.rim_confidence >= 0 && c.rim_confidence <= 1, "rim_confidence must be in [0, 1]");
  r.require(c.holdout >= 0 && c.holdout <= 0.5f, "holdout must be in [0, 0.5]");
  r.require(c.r_max >= 0 && c.r_max <= 1, "r_max must be in [0, 1]");
  r.require(c.eps >= 0 && c.tau >= 0, "eps and tau must be >= 0");
  r.require(c.k_consecutive >= 1, "k_consecutive must be >= 1");
  r.require(c.loss_window >= 0 && c.horizon >= 0, "loss_window and horizon must be >= 0");
  r.require(c.imagine_batch >= 1, "imagine_batch must be >= 1");
  return c;
}

}  // namespace siglab::sig
