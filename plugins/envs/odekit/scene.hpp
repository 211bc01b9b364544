// odekit: the scene extension (siglab/abi/scene.h) for the ODE tasks: the boxes and spheres of a
// world's space with their roles, plus whatever the task adds (Navigation's point and goal).
#pragma once

#include "odekit/bodies.hpp"

#include <siglab/abi/scene.h>

#include <functional>
#include <vector>

namespace odekit {

siglab_scene_shape box_shape(int32_t role, const Vec3& size, const Vec3& centre, const Quat& q = {1, 0, 0, 0});
siglab_scene_shape sphere_shape(int32_t role, double radius, const Vec3& centre);

// Appends world's visuals, then every box and sphere geom of its space (world pose, including
// geom offsets), to out. Planes and other classes are skipped.
void collect_scene(const World& world, std::vector<siglab_scene_shape>& out);

// An env's siglab_env_scene table. The env owns one as a member and returns get(id) from its
// Component::extension override. Not copyable or movable: the table points back at it.
class SceneExtension {
 public:
  using Fill = std::function<void(std::vector<siglab_scene_shape>&)>;
  explicit SceneExtension(Fill fill);
  SceneExtension(const SceneExtension&) = delete;
  SceneExtension& operator=(const SceneExtension&) = delete;

  // &table when id is SIGLAB_ENV_SCENE_ID, else nullptr.
  const void* get(const char* id) const;

 private:
  static siglab_status get_shapes(void* context, siglab_scene_shape* shapes, uint32_t shape_size,
                                  uint32_t capacity, uint32_t* count);
  Fill fill_;
  siglab_env_scene table_;
  std::vector<siglab_scene_shape> buffer_;
};

}  // namespace odekit
