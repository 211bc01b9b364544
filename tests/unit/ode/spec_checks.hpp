// Test helper: checks an env's spec against its task's row in docs/tasks.md: dimensions and
// horizon, actions in [-1, 1], the reward levels with their terminal and success flags, and a
// demonstrator (every ODE task has one).
#pragma once

#include <siglab/abi/env.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

namespace siglab::test {

struct TaskSpec {
  uint32_t obs_dim, act_dim, horizon;
  std::vector<float> reward_levels;
  std::vector<uint8_t> level_terminal, level_success;
};

inline void check_task_spec(const siglab_env_spec& s, const TaskSpec& want) {
  CHECK(s.obs_dim == want.obs_dim);
  REQUIRE(s.act_dim == want.act_dim);
  CHECK(s.horizon == want.horizon);
  for (uint32_t i = 0; i < s.act_dim; ++i) {
    CHECK(s.act_low[i] == -1.0f);
    CHECK(s.act_high[i] == 1.0f);
  }
  const uint32_t n = s.reward_level_count;
  REQUIRE(n == want.reward_levels.size());
  CHECK(std::vector<float>(s.reward_levels, s.reward_levels + n) == want.reward_levels);
  CHECK(std::vector<uint8_t>(s.level_terminal, s.level_terminal + n) == want.level_terminal);
  CHECK(std::vector<uint8_t>(s.level_success, s.level_success + n) == want.level_success);
  CHECK(s.has_demonstrator == 1);
}

}  // namespace siglab::test
