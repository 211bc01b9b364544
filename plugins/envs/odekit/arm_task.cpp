#include "odekit/arm_task.hpp"

#include "odekit/world.hpp"

#include <siglab/sdk/config.hpp>

#include <algorithm>

namespace odekit {

ArmTaskConfig read_arm_task_config(const nlohmann::json& config, const char* task) {
  const siglab::sdk::ConfigReader r(config, task, kArmTaskConfigSchema);
  ArmTaskConfig c;
  r.read("horizon", c.horizon);
  r.read("substeps", c.substeps);
  r.read("physics_dt", c.dt);
  r.read("finger_force", c.finger_force);
  return c;
}

panda::Joints sample_start_posture(siglab::sdk::Rng& rng) {
  panda::Joints q;
  for (int i = 0; i < panda::kDof; ++i) q[i] = panda::kStart[i] + rng.normal(0.0, 0.02);
  return q;
}

Vec3 mount_base(const Vec3& tcp) {
  panda::Joints q;
  for (int i = 0; i < panda::kDof; ++i) q[i] = panda::kStart[i];
  const Eigen::Vector3d p = panda::tcp(q).translation();
  return {tcp[0] - p.x(), tcp[1] - p.y(), tcp[2] - p.z()};
}

void apply_arm_action(Arm& arm, std::span<const float> act, const Workspace& ws) {
  const Eigen::Isometry3d now = arm.tcp();
  Eigen::Isometry3d t = arm.target();
  Eigen::Vector3d p = t.translation() + kArmMoveScale * Eigen::Vector3d(act[0], act[1], act[2]);
  for (int i = 0; i < 3; ++i) p[i] = std::clamp(p[i], ws.lo[i], ws.hi[i]);
  const Eigen::Vector3d lead = p - now.translation();
  if (lead.norm() > kMaxLead) p = now.translation() + lead * (kMaxLead / lead.norm());
  const Eigen::Vector3d w = kArmTurnScale * Eigen::Vector3d(act[3], act[4], act[5]);
  Eigen::Quaterniond r(t.linear());
  if (w.norm() > 0) r = Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) * r;
  const Eigen::Quaterniond cur(now.linear());
  if (const double ang = cur.angularDistance(r); ang > kMaxTurnLead) r = cur.slerp(kMaxTurnLead / ang, r);
  t.linear() = r.normalized().toRotationMatrix();
  t.translation() = p;
  arm.set_target(t);
  arm.set_gripper(act[6]);
}

void run_arm_step(World& world, Arm& arm, int substeps, double dt, const std::function<void()>& before_substep,
                  const std::function<void()>& after_substep) {
  for (int k = 0; k < substeps; ++k) {
    arm.drive(dt);
    if (before_substep) before_substep();
    world.step(dt);
    arm.hold_limits();
    if (after_substep) after_substep();
  }
}

void act_toward(const Arm& arm, const Eigen::Vector3d& goal, const Eigen::Quaterniond& orientation, double gripper,
                std::span<float> act, double speed) {
  const Eigen::Isometry3d now = arm.tcp();
  const Eigen::Vector3d d = (goal - now.translation()) / kArmMoveScale;
  const Eigen::AngleAxisd r(orientation.toRotationMatrix() * now.linear().transpose());
  const Eigen::Vector3d w = r.angle() * r.axis() / kArmTurnScale;
  for (int i = 0; i < 3; ++i) {
    act[i] = static_cast<float>(std::clamp(d[i], -speed, speed));
    act[3 + i] = static_cast<float>(std::clamp(w[i], -1.0, 1.0));
  }
  act[6] = static_cast<float>(std::clamp(gripper, -1.0, 1.0));
}

void bound_point(siglab::sdk::EnvSpec& s, uint32_t first, const Workspace& b) {
  for (uint32_t i = 0; i < 3; ++i) s.bound_obs(first + i, 1, float(b.lo[i]), float(b.hi[i]));
}

void bound_difference(siglab::sdk::EnvSpec& s, uint32_t first, const Workspace& a, const Workspace& b) {
  for (uint32_t i = 0; i < 3; ++i) s.bound_obs(first + i, 1, float(a.lo[i] - b.hi[i]), float(a.hi[i] - b.lo[i]));
}

Workspace widened(const Workspace& b, double m) {
  return {{b.lo[0] - m, b.lo[1] - m, b.lo[2] - m}, {b.hi[0] + m, b.hi[1] + m, b.hi[2] + m}};
}

}  // namespace odekit
