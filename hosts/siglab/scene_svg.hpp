// Draws snapshots of an env's scene (the siglab.env.scene/1 extension) as one SVG: for each
// snapshot a view from above (x right, y up) and from the side (x right, z up).
#pragma once

#include <siglab/abi/scene.h>

#include <array>
#include <string>
#include <vector>

namespace siglab::cli {

struct SceneSnapshot {
  int step = 0;
  double return_so_far = 0.0;
  bool success = false;
  std::vector<siglab_scene_shape> shapes;
  std::vector<std::array<float, 3>> trail;  // the robot's centre at every step up to this one
};

// The mean position of the robot-role shapes (the trail point of a snapshot).
std::array<float, 3> robot_centre(const std::vector<siglab_scene_shape>& shapes);

// title: one line above the drawing (task, policy, seed, outcome).
std::string scene_svg(const std::string& title, const std::vector<SceneSnapshot>& snapshots);

}  // namespace siglab::cli
