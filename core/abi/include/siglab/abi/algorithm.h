/* siglab plugin ABI: learning algorithms. The host owns every replay buffer and passes batches. */
#ifndef SIGLAB_ABI_ALGORITHM_H
#define SIGLAB_ABI_ALGORITHM_H

#include "siglab/abi/batch.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the algorithm wants from the trainer. Filled up to the caller's struct_size. */
typedef struct siglab_algorithm_info {
  uint32_t struct_size;
  uint32_t batch_size;       /* transitions per update */
  uint32_t seq_len;          /* 1 for plain transitions; n for n-step/lambda-return windows */
  uint32_t wants_demos;      /* 1: the trainer fills the buffer with demonstrations first */
  uint32_t demo_batch_size;  /* >0: each update also gets this many demo-only transitions */
  uint32_t pretrain_updates; /* updates on demonstrations alone before the online loop */
  uint32_t mc_returns;       /* 1: batches must carry Monte Carlo returns (MCAC) */
  uint32_t reserved;         /* 0 */
} siglab_algorithm_info;

typedef struct siglab_algorithm_api {
  uint32_t struct_size; /* sizeof(siglab_algorithm_api) as the plugin knows it */
  uint32_t abi_version; /* the plugin's SIGLAB_ABI_VERSION */

  /* Creates an instance for the task args->env_spec (dims; actions are always [-1,1] here). */
  siglab_status (*create)(const siglab_create_args* args, siglab_instance** out);
  void (*destroy)(siglab_instance* self);
  const char* (*last_error)(siglab_instance* self);

  siglab_status (*get_info)(siglab_instance* self, siglab_algorithm_info* out);
  /* Actions for n observations (n x obs_dim) into act (n x act_dim), each in [-1,1]: a sample of the
   * exploration policy, or the evaluation policy when deterministic != 0. */
  siglab_status (*act)(siglab_instance* self, const float* obs, uint32_t n, uint32_t obs_dim,
                       int32_t deterministic, float* act, uint32_t act_dim);
  /* One gradient update. batch: info.batch_size samples (real and imagined mixed by the host);
   * demos: info.demo_batch_size demo transitions, or NULL when that is 0. timestep: the trainer's t.
   * Losses and statistics go through host->report_scalar. A diverged update returns
   * SIGLAB_E_NUMERIC. */
  siglab_status (*update)(siglab_instance* self, const siglab_batch* batch, const siglab_batch* demos,
                          int64_t timestep);

  /* Opaque state (networks, optimisers, RNG) for checkpoints; two-call idiom as siglab_env_api. */
  siglab_status (*save_state)(siglab_instance* self, void* buffer, size_t capacity, size_t* needed);
  siglab_status (*load_state)(siglab_instance* self, const void* buffer, size_t size);

  const void* (*get_extension)(siglab_instance* self, const char* id);
} siglab_algorithm_api;

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_ALGORITHM_H */
