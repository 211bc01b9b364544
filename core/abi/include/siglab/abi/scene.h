/* siglab plugin ABI: the scene extension of an environment, for drawing.
 *
 * id: SIGLAB_ENV_SCENE_ID ("siglab.env.scene/1"), looked up with env.get_extension(self, id).
 * A physical env that offers it returns a pointer to a siglab_env_scene that the instance owns:
 * valid until the instance is destroyed, called from the thread using the instance, never
 * concurrently with the instance's other calls. It lists the simple shapes of the current state
 * (after the last reset or step): boxes and spheres with a role, size, position and orientation,
 * in the env's world frame and units (metres for the ODE tasks, z up). Shapes are for drawing
 * only; they say nothing the observation does not already say to a learner.
 */
#ifndef SIGLAB_ABI_SCENE_H
#define SIGLAB_ABI_SCENE_H

#include "siglab/abi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SIGLAB_ENV_SCENE_ID "siglab.env.scene/1"

/* Shape kinds (siglab_scene_shape.kind). */
#define SIGLAB_SCENE_BOX 1    /* size = full edge lengths along the shape's own x, y, z */
#define SIGLAB_SCENE_SPHERE 2 /* size[0] = radius; size[1], size[2] = 0 */

/* Roles (siglab_scene_shape.role): what a shape is to the task, so a viewer can colour it. */
#define SIGLAB_SCENE_ROLE_FIXTURE 0 /* static: table, walls, obstacles */
#define SIGLAB_SCENE_ROLE_ROBOT 1   /* the agent's body: palm, fingers, a point mass */
#define SIGLAB_SCENE_ROLE_OBJECT 2  /* a free object */
#define SIGLAB_SCENE_ROLE_TARGET 3  /* the free object the task is about (Extraction's red block) */
#define SIGLAB_SCENE_ROLE_GOAL 4    /* a goal region, not a body */

/* One shape. Plain data; the caller owns the array it passes. May grow at the end: the plugin
 * writes each element with the stride the caller gives (shape_size) and no further. */
typedef struct siglab_scene_shape {
  int32_t kind;        /* SIGLAB_SCENE_* */
  int32_t role;        /* SIGLAB_SCENE_ROLE_* */
  float size[3];       /* (3) see the kind [env length units] */
  float position[3];   /* (3) centre in the world frame */
  float quaternion[4]; /* (4) orientation (w, x, y, z), unit length */
} siglab_scene_shape;

typedef struct siglab_env_scene {
  uint32_t struct_size; /* sizeof(siglab_env_scene) as the plugin knows it */
  uint32_t shape_size;  /* sizeof(siglab_scene_shape) as the plugin knows it */
  void* context;        /* the plugin's; pass it back to the functions below */
  /* Writes the current shapes to shapes[0 .. *count) with element stride shape_size (the
   * caller's sizeof(siglab_scene_shape); at least the size of the first version). Two-call idiom:
   * always writes the count to *count; with capacity below it (shapes may then be NULL) returns
   * SIGLAB_E_BUFFER_TOO_SMALL and writes no shape. Before the first reset the count may be 0. */
  siglab_status (*get_shapes)(void* context, siglab_scene_shape* shapes, uint32_t shape_size, uint32_t capacity,
                              uint32_t* count);
} siglab_env_scene;

#ifdef __cplusplus
}
#endif

#endif /* SIGLAB_ABI_SCENE_H */
