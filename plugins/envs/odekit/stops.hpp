// odekit: stops that hold under contact. ODE adds a joint's stop row only once the joint is past
// its stop at the start of a step, so a light part struck at speed v (a lever, a finger pad, a
// wrist link) overshoots by up to v * dt before it is stopped, and the stop's ERP then takes
// several steps to pull it back; contact impulses can likewise spin a joint past its speed limit.
// After each physics step these helpers project the state back onto the limits (post-
// stabilisation): the parts are turned or slid back onto the stop and lose the part of their
// rate that points further out. Within the limits they change nothing.
#pragma once

#include <Eigen/Geometry>
#include <ode/ode.h>

#include <span>

namespace odekit {

// Adds a turn at `rate` [rad/s] about the world line (point, axis) to each body's velocity.
void add_turn_rate(std::span<const dBodyID> bodies, const Eigen::Vector3d& axis, const Eigen::Vector3d& point,
                   double rate);

// Turns each body by `angle` [rad] about the world line (point, axis).
void turn_bodies(std::span<const dBodyID> bodies, const Eigen::Vector3d& axis, const Eigen::Vector3d& point,
                 double angle);

// A hinge between body 0 and body 1 (or the world) past [lo, hi]: body 0 and the bodies it
// carries are turned back onto the stop, and the hinge's rate further out is removed.
// Returns true if it had to act.
bool hold_hinge(dJointID hinge, double lo, double hi, std::span<const dBodyID> carried = {});

// A slider between body 0 and body 1 past [lo, hi]: body 0 is slid back onto the stop, and the
// slider's rate further out is removed. Returns true if it had to act.
bool hold_slider(dJointID slider, double lo, double hi);

}  // namespace odekit
