/* siglab plugin ABI: what every plugin kind shares.
 *
 * Rules that hold for every header under siglab/abi/ (see docs/architecture.md):
 * - Plain C11. Fixed-width integers, pointers and function pointers only. No C++ types, no bool,
 *   no enums inside structs, no exceptions or longjmp across a call.
 * - Every struct that may grow starts with `struct_size` (bytes, set by whoever fills it) and, for
 *   tables, `abi_version`. Fields are only ever appended; a reader checks `struct_size` before it
 *   touches a field that a later minor version added.
 * - Buffers are caller-owned float32 arrays with explicit dimensions, row-major for batches.
 * - Strings are UTF-8 and NUL-terminated. A string a plugin returns stays owned by the plugin: until
 *   the instance is destroyed (instance strings, `last_error`) or for the life of the library
 *   (descriptor strings).
 * - Errors are a siglab_status plus a message: `last_error(instance)` for calls on an instance,
 *   the `error` buffer of siglab_create_args for create calls.
 * - Threads: an instance is used by one thread at a time; different instances may be used from
 *   different threads concurrently. The entry point is called from the host's main thread only.
 */
#ifndef SIGLAB_ABI_COMMON_H
#define SIGLAB_ABI_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ABI version: major breaks (the host refuses a different major), minor appends fields/functions.
 * Encoded as (major << 16) | minor in every abi_version field. */
#define SIGLAB_ABI_VERSION_MAJOR 1u
#define SIGLAB_ABI_VERSION_MINOR 3u
#define SIGLAB_ABI_VERSION ((SIGLAB_ABI_VERSION_MAJOR << 16) | SIGLAB_ABI_VERSION_MINOR)
#define SIGLAB_ABI_MAJOR(v) ((uint32_t)(v) >> 16)
#define SIGLAB_ABI_MINOR(v) ((uint32_t)(v)&0xffffu)

#if defined(_WIN32)
#define SIGLAB_EXPORT __declspec(dllexport)
#else
#define SIGLAB_EXPORT __attribute__((visibility("default")))
#endif

/* Status of every call. 0 is success; negative values are errors. */
typedef int32_t siglab_status;
#define SIGLAB_OK 0
#define SIGLAB_E_INVALID_ARGUMENT (-1) /* a pointer, dimension or value the call cannot take */
#define SIGLAB_E_BAD_CONFIG (-2)       /* the config JSON is well formed but not acceptable */
#define SIGLAB_E_BAD_STATE (-3)        /* call out of order (step before reset, ...) */
#define SIGLAB_E_BUFFER_TOO_SMALL (-4) /* two-call idiom: *needed says how much to pass */
#define SIGLAB_E_UNSUPPORTED (-5)      /* optional capability not offered (demonstrator, ...) */
#define SIGLAB_E_NUMERIC (-6)          /* NaN/Inf met or produced (diverged loss, bad action) */
#define SIGLAB_E_INTERNAL (-7)         /* anything else, e.g. a C++ exception caught at the edge */

/* Log levels for siglab_host.log. */
#define SIGLAB_LOG_DEBUG 0
#define SIGLAB_LOG_INFO 1
#define SIGLAB_LOG_WARNING 2
#define SIGLAB_LOG_ERROR 3

/* An opaque plugin instance. Each kind's table creates and destroys its own. */
typedef struct siglab_instance siglab_instance;

/* Services the host offers every instance. Host-owned; outlives every instance created with it.
 * Callable only from the thread currently using the instance. */
typedef struct siglab_host {
  uint32_t struct_size; /* sizeof(siglab_host) as the host knows it */
  uint32_t abi_version; /* the host's SIGLAB_ABI_VERSION */
  void* context;        /* host data, passed back to every function below */
  /* Writes a line to the run's log (stderr and, for WARNING and above, the database events). */
  void (*log)(void* context, int32_t level, const char* message);
  /* Reports one scalar at the current timestep, e.g. "loss/critic". The host averages all values of
   * a key reported within a log period and stores the mean. Key: [a-z0-9_/.], at most 63 bytes. */
  void (*report_scalar)(void* context, const char* key, double value);
  /* Optional host capabilities by string id with a revision ("siglab.host.xyz/1"), or NULL. */
  const void* (*get_extension)(void* context, const char* id);
  /* Records an event at the current timestep (events table): kind [a-z0-9_], payload a JSON
   * object or NULL. For rare facts (a generator's l0, a schedule change), not per-step data. */
  void (*report_event)(void* context, const char* kind, const char* payload_json);
  /* ABI 1.3: environment steps taken so far in this run (differs from the timestep once interaction
   * is reduced), restored with the run on a resume; -1 while the host has no run to count. NULL in
   * older hosts. */
  int64_t (*env_steps)(void* context);
} siglab_host;

/* What the environment says about itself. Filled by env.get_spec; the algorithm and generator
 * receive the same struct in siglab_create_args. Pointer fields are owned by the env instance and
 * valid until it is destroyed (the host copies them before handing them on). */
typedef struct siglab_env_spec {
  uint32_t struct_size;          /* sizeof as the caller knows it; the callee writes no further */
  uint32_t obs_dim;              /* observation length */
  uint32_t act_dim;              /* action length */
  uint32_t horizon;              /* steps until an episode is truncated (not terminated) */
  const float* act_low;          /* (act_dim) lower action bounds of env.step, in env units */
  const float* act_high;         /* (act_dim) upper action bounds */
  uint32_t reward_level_count;   /* 0 = continuous reward; else the rewards are discrete levels */
  uint32_t has_demonstrator;     /* 1 if env.demo_act gives a scripted expert action */
  const float* reward_levels;    /* (reward_level_count) each reward value the task can give */
  const uint8_t* level_terminal; /* (reward_level_count) 1 if that level ends the episode */
  const uint8_t* level_success;  /* (reward_level_count) 1 if that level is the task's success */
  double control_dt;             /* seconds of simulated time per env.step; 0 if not physical */
  /* ABI 1.1 */
  uint32_t demo_episodes;        /* the task's default count of demonstrator episodes for
                                    algorithms that want demos (0: none declared; the host then
                                    takes 20); trainer.demo_episodes overrides it */
  /* ABI 1.2 */
  const float* obs_low;          /* (obs_dim) smallest value each observation entry can take, or
                                    NULL: no bounds declared. -INFINITY / INFINITY for an entry
                                    without one. Generators keep imagined states inside them. */
  const float* obs_high;         /* (obs_dim) largest value, or NULL (both or neither) */
} siglab_env_spec;

/* Arguments of every create call. Caller-owned; valid during the call only (copy what you keep). */
typedef struct siglab_create_args {
  uint32_t struct_size;            /* sizeof(siglab_create_args) as the host knows it */
  uint32_t abi_version;            /* the host's SIGLAB_ABI_VERSION */
  const siglab_host* host;         /* services; outlive the instance */
  const char* config_json;         /* the component's config: validated against its schema, with
                                      defaults filled, as a JSON object */
  uint64_t seed;                   /* the instance's own seed; all its randomness derives from it */
  const siglab_env_spec* env_spec; /* the task's spec for algorithms and generators; NULL for envs */
  char* error;                     /* on failure, the plugin writes a NUL-terminated reason here */
  size_t error_capacity;           /* bytes available in error */
} siglab_create_args;

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_COMMON_H */
