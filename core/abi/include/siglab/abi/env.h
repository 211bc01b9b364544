/* siglab plugin ABI: environments. */
#ifndef SIGLAB_ABI_ENV_H
#define SIGLAB_ABI_ENV_H

#include "siglab/abi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The outcome of one env.step. Filled by the env up to the caller's struct_size. */
typedef struct siglab_step_result {
  uint32_t struct_size; /* sizeof as the caller knows it */
  float reward;         /* computed from the state after the step */
  uint8_t terminated;   /* a true end (success, collision): bootstrap mask 0 */
  uint8_t truncated;    /* the horizon was reached: not terminal, mask stays 1 */
  uint8_t success;      /* the task's success condition holds after the step */
  uint8_t reserved;     /* 0 */
} siglab_step_result;

/* An environment component's function table. Every function but create takes the instance first.
 * One thread at a time per instance; instances are independent (own world, own RNG). */
typedef struct siglab_env_api {
  uint32_t struct_size; /* sizeof(siglab_env_api) as the plugin knows it */
  uint32_t abi_version; /* the plugin's SIGLAB_ABI_VERSION */

  /* Creates an instance from args (args->env_spec is NULL). On failure writes args->error and
   * returns an error status; *out is then untouched. */
  siglab_status (*create)(const siglab_create_args* args, siglab_instance** out);
  /* Destroys the instance and everything it owns. NULL is ignored. */
  void (*destroy)(siglab_instance* self);
  /* The message of the last failed call on this instance; valid until the next call. Never NULL. */
  const char* (*last_error)(siglab_instance* self);

  /* Fills *out (up to out->struct_size). The spec does not change during the instance's life. */
  siglab_status (*get_spec)(siglab_instance* self, siglab_env_spec* out);
  /* Starts an episode; every random draw of the episode derives from seed. obs: (obs_dim). */
  siglab_status (*reset)(siglab_instance* self, uint64_t seed, float* obs, uint32_t obs_dim);
  /* Applies act (act_dim, in [act_low, act_high]) and writes next_obs (obs_dim) and *result.
   * An action of the wrong length or with NaN/Inf is refused with SIGLAB_E_INVALID_ARGUMENT and
   * leaves the episode as it was. Stepping after terminated/truncated is SIGLAB_E_BAD_STATE. */
  siglab_status (*step)(siglab_instance* self, const float* act, uint32_t act_dim,
                        float* next_obs, uint32_t obs_dim, siglab_step_result* result);
  /* The scripted demonstrator's action (act_dim, env units) for the current state, or
   * SIGLAB_E_UNSUPPORTED when spec.has_demonstrator is 0. May draw from the episode's RNG. */
  siglab_status (*demo_act)(siglab_instance* self, float* act, uint32_t act_dim);

  /* Opaque state for checkpoints. Two-call idiom: with buffer NULL or capacity too small, writes
   * the size to *needed and returns SIGLAB_E_BUFFER_TOO_SMALL. */
  siglab_status (*save_state)(siglab_instance* self, void* buffer, size_t capacity, size_t* needed);
  siglab_status (*load_state)(siglab_instance* self, const void* buffer, size_t size);

  /* Optional capabilities by string id with a revision ("siglab.env.render/1"), or NULL. */
  const void* (*get_extension)(siglab_instance* self, const char* id);
} siglab_env_api;

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_ENV_H */
