#include "odekit/scene.hpp"

#include <algorithm>
#include <cstring>

namespace odekit {

siglab_scene_shape box_shape(int32_t role, const Vec3& size, const Vec3& centre, const Quat& q) {
  siglab_scene_shape s{};
  s.kind = SIGLAB_SCENE_BOX;
  s.role = role;
  for (int i = 0; i < 3; ++i) {
    s.size[i] = static_cast<float>(size[i]);
    s.position[i] = static_cast<float>(centre[i]);
  }
  for (int i = 0; i < 4; ++i) s.quaternion[i] = static_cast<float>(q[i]);
  return s;
}

siglab_scene_shape sphere_shape(int32_t role, double radius, const Vec3& centre) {
  siglab_scene_shape s = box_shape(role, {radius, 0, 0}, centre);
  s.kind = SIGLAB_SCENE_SPHERE;
  return s;
}

void collect_scene(const World& world, std::vector<siglab_scene_shape>& out) {
  out.insert(out.end(), world.visuals().begin(), world.visuals().end());
  const int n = dSpaceGetNumGeoms(world.space());
  for (int i = 0; i < n; ++i) {
    dGeomID g = dSpaceGetGeom(world.space(), i);
    const int cls = dGeomGetClass(g);
    if (cls != dBoxClass && cls != dSphereClass) continue;
    const auto* surface = static_cast<const Surface*>(dGeomGetData(g));
    const int32_t role = surface ? surface->role : SIGLAB_SCENE_ROLE_FIXTURE;
    const dReal* p = dGeomGetPosition(g);
    dQuaternion q;
    dGeomGetQuaternion(g, q);
    if (cls == dBoxClass) {
      dVector3 l;
      dGeomBoxGetLengths(g, l);
      out.push_back(box_shape(role, {l[0], l[1], l[2]}, {p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}));
    } else {
      out.push_back(sphere_shape(role, dGeomSphereGetRadius(g), {p[0], p[1], p[2]}));
    }
  }
}

SceneExtension::SceneExtension(Fill fill) : fill_(std::move(fill)) {
  table_.struct_size = sizeof table_;
  table_.shape_size = sizeof(siglab_scene_shape);
  table_.context = this;
  table_.get_shapes = &SceneExtension::get_shapes;
}

const void* SceneExtension::get(const char* id) const {
  return id && std::strcmp(id, SIGLAB_ENV_SCENE_ID) == 0 ? &table_ : nullptr;
}

siglab_status SceneExtension::get_shapes(void* context, siglab_scene_shape* shapes, uint32_t shape_size,
                                         uint32_t capacity, uint32_t* count) {
  if (context == nullptr || count == nullptr) return SIGLAB_E_INVALID_ARGUMENT;
  // The first version's fields end at quaternion; a caller must know at least those.
  if (shapes != nullptr && shape_size < sizeof(siglab_scene_shape)) return SIGLAB_E_INVALID_ARGUMENT;
  auto* self = static_cast<SceneExtension*>(context);
  try {
    self->buffer_.clear();
    self->fill_(self->buffer_);
  } catch (...) {
    return SIGLAB_E_INTERNAL;
  }
  *count = static_cast<uint32_t>(self->buffer_.size());
  if (capacity < self->buffer_.size() || (shapes == nullptr && !self->buffer_.empty())) return SIGLAB_E_BUFFER_TOO_SMALL;
  auto* out = reinterpret_cast<unsigned char*>(shapes);
  for (size_t i = 0; i < self->buffer_.size(); ++i)
    std::memcpy(out + i * shape_size, &self->buffer_[i], sizeof(siglab_scene_shape));
  return SIGLAB_OK;
}

}  // namespace odekit
