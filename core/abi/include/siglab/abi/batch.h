/* siglab plugin ABI: batches of transitions and the host callbacks that move them. */
#ifndef SIGLAB_ABI_BATCH_H
#define SIGLAB_ABI_BATCH_H

#include "siglab/abi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A batch of transitions, struct of arrays. Owned by whoever filled it; read-only to the receiver
 * and valid only during the call it was passed to (or until the next sample call, for samplers).
 *
 * With seq_len == 1 (plain transitions) every array holds n rows. With seq_len > 1 (windows of
 * consecutive steps of one stored trajectory, e.g. for lambda-returns) every array holds n*seq_len
 * rows laid out [sample][step][dim]; `valid` says which steps exist (a window never crosses into
 * another episode; after a terminal or the buffer's end the remaining steps are invalid, zeros). */
typedef struct siglab_batch {
  uint32_t struct_size;        /* sizeof(siglab_batch) as the filler knows it */
  uint32_t n;                  /* samples */
  uint32_t seq_len;            /* steps per sample, >= 1 */
  uint32_t obs_dim;            /* observation length */
  uint32_t act_dim;            /* action length */
  const float* obs;            /* (n*seq_len x obs_dim) */
  const float* act;            /* (n*seq_len x act_dim), normalised to [-1,1] */
  const float* reward;         /* (n*seq_len) */
  const float* next_obs;       /* (n*seq_len x obs_dim) */
  const float* mask;           /* (n*seq_len) 0 on a true terminal, else 1 (timeouts are 1) */
  const float* mc_return;      /* (n*seq_len) Monte Carlo return G_t; NaN where unknown (imagined,
                                  or the episode has not ended yet) */
  const uint8_t* is_demo;      /* (n*seq_len) 1 for demonstrator transitions */
  const uint8_t* is_imagined;  /* (n*seq_len) 1 for generator transitions */
  const uint8_t* valid;        /* (n*seq_len) 1 where the step exists; all 1 when seq_len == 1 */
} siglab_batch;

/* Host callback: draws transitions from a host-owned buffer (the real replay buffer, usually).
 * `sample` fills *out with pointers into host memory, valid until the next call of this sampler.
 * Returns SIGLAB_E_BAD_STATE if the buffer holds fewer than one transition. */
typedef struct siglab_sampler {
  uint32_t struct_size;
  void* context;
  siglab_status (*sample)(void* context, uint32_t n, uint32_t seq_len, siglab_batch* out);
  uint64_t (*size)(void* context); /* transitions currently stored */
  /* ABI 1.2: like sample with seq_len 1, but n different transitions (drawn without replacement);
   * min(n, size) of them when the buffer holds fewer. May be NULL (a 1.1 host): callers then fall
   * back to sample. */
  siglab_status (*sample_distinct)(void* context, uint32_t n, siglab_batch* out);
  /* ABI 1.3: n stored transitions in insertion order, first = 0 the oldest still stored; first + n
   * <= size, else SIGLAB_E_INVALID_ARGUMENT (n = 0 too). A generator reads its most recent part with
   * first = size - n (a holdout of recent data). Pointers as for sample. May be NULL (older host). */
  siglab_status (*read)(void* context, uint64_t first, uint32_t n, siglab_batch* out);
  /* ABI 1.3: why the last call of this sampler failed, or NULL (it succeeded, or no call yet). The
   * string stays valid until the next call of this sampler. */
  const char* (*last_error)(void* context);
} siglab_sampler;

/* Host callback: the algorithm's current policy, for generators that roll it out in a model.
 * Acts on n observations (n x obs_dim) and writes n x act_dim actions in [-1,1]. Stochastic
 * (training-mode) actions unless deterministic != 0. */
typedef struct siglab_policy {
  uint32_t struct_size;
  void* context;
  siglab_status (*act)(void* context, const float* obs, uint32_t n, uint32_t obs_dim,
                       int32_t deterministic, float* act_out, uint32_t act_dim);
  /* ABI 1.3: why the last act call failed (the algorithm's own message), or NULL. Valid until the
   * next call of this policy. */
  const char* (*last_error)(void* context);
} siglab_policy;

/* Host callback: receives generated transitions. Each append call is one trajectory in time order
 * (batch->seq_len == 1, batch->n steps); the host stores it as such, so trajectory windows work on
 * imagined data too. Copies the data before returning. */
typedef struct siglab_transition_sink {
  uint32_t struct_size;
  void* context;
  siglab_status (*append)(void* context, const siglab_batch* trajectory);
  /* ABI 1.3: why the last append was refused ("imagined transition 3 of 5 has a non-finite
   * reward"), or NULL. Valid until the next call of this sink. */
  const char* (*last_error)(void* context);
} siglab_transition_sink;

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_BATCH_H */
