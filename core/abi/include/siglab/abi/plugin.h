/* siglab plugin ABI: the one symbol a plugin library exports, and its component descriptors.
 *
 * A library exports exactly one function, `siglab_plugin_entry`. The host finds it in the ELF
 * symbol table before loading, calls it once from its main thread, checks the versions and sizes
 * below, and refuses the library with a message naming the file when any check fails. */
#ifndef SIGLAB_ABI_PLUGIN_H
#define SIGLAB_ABI_PLUGIN_H

#include "siglab/abi/algorithm.h"
#include "siglab/abi/env.h"
#include "siglab/abi/generator.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Component kinds. */
#define SIGLAB_KIND_ENV 1
#define SIGLAB_KIND_ALGORITHM 2
#define SIGLAB_KIND_GENERATOR 3

/* One component a library offers. Static data of the library: valid while it is loaded. */
typedef struct siglab_component {
  uint32_t struct_size;            /* sizeof(siglab_component) as the plugin knows it */
  uint32_t abi_version;            /* the plugin's SIGLAB_ABI_VERSION */
  int32_t kind;                    /* SIGLAB_KIND_* */
  uint32_t reserved;               /* 0 */
  const char* name;                /* unique across all loaded plugins: [a-z0-9_-]+ */
  const char* version;             /* the component's own version, "MAJOR.MINOR.PATCH" */
  const char* description;         /* one line for `siglab plugins` */
  const char* config_schema_json;  /* JSON Schema (the subset in docs/plugins.md) of its config */
  const void* api;                 /* siglab_env_api / siglab_algorithm_api /
                                      siglab_generator_api, by kind */
} siglab_component;

/* What siglab_plugin_entry returns. Static data of the library. */
typedef struct siglab_plugin_descriptor {
  uint32_t struct_size;                     /* sizeof(siglab_plugin_descriptor), plugin's view */
  uint32_t abi_version;                     /* the plugin's SIGLAB_ABI_VERSION */
  const char* library_name;                 /* e.g. "siglab-pendulum" */
  const char* library_version;              /* "MAJOR.MINOR.PATCH" */
  uint32_t component_count;                 /* entries in components */
  const siglab_component* const* components; /* (component_count) pointers, never NULL */
} siglab_plugin_descriptor;

#define SIGLAB_PLUGIN_ENTRY_SYMBOL "siglab_plugin_entry"

/* The single exported symbol. host_abi_version is the host's SIGLAB_ABI_VERSION. Return the
 * descriptor even for another major: its struct_size and abi_version come first in every major,
 * and from them the host tells the user which side to upgrade ("upgrade siglab" / "rebuild the
 * plugin"). NULL means the plugin declines this host for its own reasons. */
typedef const siglab_plugin_descriptor* (*siglab_plugin_entry_fn)(uint32_t host_abi_version);

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_PLUGIN_H */
