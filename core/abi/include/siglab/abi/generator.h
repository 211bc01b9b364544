/* siglab plugin ABI: sample generators (SIG; model-based generators such as MBPO fit too).
 *
 * Per timestep the trainer calls train (the generator samples as much real data as it wants
 * through the sampler), then advise (how much imagined data to use, whether it is ready to
 * switch to reduced interaction), then imagine (the generator rolls the algorithm's policy
 * through its models from real start states and appends as many trajectories as it likes). */
#ifndef SIGLAB_ABI_GENERATOR_H
#define SIGLAB_ABI_GENERATOR_H

#include "siglab/abi/batch.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The generator's advice for the current timestep. Filled up to the caller's struct_size: the host
 * zeroes the whole struct and sets struct_size to its own size before the call, and takes an ABI
 * 1.3 field only from a generator whose table declares minor 3 or later and whose returned
 * struct_size covers the field; otherwise the field reads 0 (the host's default). */
typedef struct siglab_advice {
  uint32_t struct_size;
  uint32_t horizon;      /* imagined trajectory length it will use now (SIG: H_sig) */
  float sample_ratio;    /* share of each policy batch to take from imagined data (SIG: R_sig) */
  uint32_t switch_ready; /* 1 once the generator trusts its model enough to cut interaction */
  double model_loss;     /* the loss it judges itself by (SIG: L_ssg); NaN if none yet */
  double loss_mean;      /* running mean of model_loss (SIG: mu_t) */
  double loss_std;       /* running standard deviation of model_loss (SIG: sigma_t) */
  uint64_t imagined_capacity; /* ABI 1.3: transitions the host's imagined buffer keeps from now on
                                 (the oldest go first); 0 keeps the current capacity */
  uint32_t updates_per_step;  /* ABI 1.3: policy updates per timestep the host runs while this
                                 generator is attached; 0 means the host's default (1) */
} siglab_advice;

typedef struct siglab_generator_api {
  uint32_t struct_size; /* sizeof(siglab_generator_api) as the plugin knows it */
  uint32_t abi_version; /* the plugin's SIGLAB_ABI_VERSION */

  /* Creates an instance for the task args->env_spec (reward levels, terminal levels, horizon). */
  siglab_status (*create)(const siglab_create_args* args, siglab_instance** out);
  void (*destroy)(siglab_instance* self);
  const char* (*last_error)(siglab_instance* self);

  /* Trains the models on real data drawn from `real` (any amount, any number of calls). */
  siglab_status (*train)(siglab_instance* self, const siglab_sampler* real, int64_t timestep);
  /* Fills *advice for this timestep. */
  siglab_status (*advise)(siglab_instance* self, int64_t timestep, siglab_advice* advice);
  /* Generates trajectories: start states from `starts` (the real buffer), actions from `policy`,
   * output through `sink`, one append per trajectory. May append nothing. */
  siglab_status (*imagine)(siglab_instance* self, const siglab_sampler* starts,
                           const siglab_policy* policy, const siglab_transition_sink* sink,
                           int64_t timestep);

  siglab_status (*save_state)(siglab_instance* self, void* buffer, size_t capacity, size_t* needed);
  siglab_status (*load_state)(siglab_instance* self, const void* buffer, size_t size);

  const void* (*get_extension)(siglab_instance* self, const char* id);
} siglab_generator_api;

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_GENERATOR_H */
