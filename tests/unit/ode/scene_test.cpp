// The scene extension (siglab/abi/scene.h) of the ODE tasks, read through the C table.
#include "env_harness.hpp"
#include "extraction.hpp"
#include "navigation.hpp"
#include "push.hpp"

#include <siglab/abi/scene.h>

#include <catch2/catch.hpp>

using siglab::test::CEnv;

namespace {

std::vector<siglab_scene_shape> shapes_of(const CEnv& env) {
  const auto* scene =
      static_cast<const siglab_env_scene*>(env.api()->get_extension(env.handle(), SIGLAB_ENV_SCENE_ID));
  REQUIRE(scene != nullptr);
  REQUIRE(scene->struct_size >= sizeof(siglab_env_scene));
  REQUIRE(scene->shape_size == sizeof(siglab_scene_shape));
  uint32_t count = 0;
  const siglab_status first = scene->get_shapes(scene->context, nullptr, sizeof(siglab_scene_shape), 0, &count);
  CHECK(first == (count > 0 ? SIGLAB_E_BUFFER_TOO_SMALL : SIGLAB_OK));
  std::vector<siglab_scene_shape> shapes(count);
  REQUIRE(scene->get_shapes(scene->context, shapes.data(), sizeof(siglab_scene_shape), count, &count) == SIGLAB_OK);
  return shapes;
}

int count_role(const std::vector<siglab_scene_shape>& shapes, int32_t role) {
  int n = 0;
  for (const auto& s : shapes) n += s.role == role ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("scene: an unknown extension id gives NULL", "[ode][scene]") {
  CEnv env(siglab::sdk::detail::env_table<siglab::envs::Push>());
  CHECK(env.api()->get_extension(env.handle(), "siglab.env.render/1") == nullptr);
  CHECK(env.api()->get_extension(env.handle(), nullptr) == nullptr);
  CHECK(shapes_of(env).empty());  // before the first reset there is no world yet
}

TEST_CASE("scene: extraction lists table, walls, fingers and blocks where the observation has them",
          "[ode][scene]") {
  CEnv env(siglab::sdk::detail::env_table<siglab::envs::Extraction>());
  REQUIRE(env.reset(4) == SIGLAB_OK);
  std::fill(env.act.begin(), env.act.end(), 0.5f);
  REQUIRE(env.step() == SIGLAB_OK);
  const auto shapes = shapes_of(env);
  CHECK(count_role(shapes, SIGLAB_SCENE_ROLE_FIXTURE) == 5);  // table slab + 4 walls
  CHECK(count_role(shapes, SIGLAB_SCENE_ROLE_ROBOT) == 2);    // fingers
  CHECK(count_role(shapes, SIGLAB_SCENE_ROLE_OBJECT) == 2);
  REQUIRE(count_role(shapes, SIGLAB_SCENE_ROLE_TARGET) == 1);
  for (const auto& s : shapes) {
    CHECK(s.kind == SIGLAB_SCENE_BOX);
    if (s.role != SIGLAB_SCENE_ROLE_TARGET) continue;
    for (int i = 0; i < 3; ++i) CHECK(s.position[i] == env.obs[13 + i]);  // red block: second
    for (int i = 0; i < 4; ++i) CHECK(s.quaternion[i] == env.obs[16 + i]);
    CHECK(s.size[2] == Approx(0.24));
  }
}

TEST_CASE("scene: navigation lists its walls, the goal and the point", "[ode][scene]") {
  CEnv env(siglab::sdk::detail::env_table<siglab::envs::Navigation>());
  REQUIRE(env.reset(4) == SIGLAB_OK);
  const auto shapes = shapes_of(env);
  CHECK(count_role(shapes, SIGLAB_SCENE_ROLE_FIXTURE) == 2);
  CHECK(count_role(shapes, SIGLAB_SCENE_ROLE_GOAL) == 1);
  REQUIRE(count_role(shapes, SIGLAB_SCENE_ROLE_ROBOT) == 1);
  for (const auto& s : shapes) {
    if (s.role != SIGLAB_SCENE_ROLE_ROBOT) continue;
    CHECK(s.kind == SIGLAB_SCENE_SPHERE);
    CHECK(s.position[0] == Approx(env.obs[0] * 180.0));
    CHECK(s.position[1] == Approx(env.obs[1] * 150.0));
  }
}
