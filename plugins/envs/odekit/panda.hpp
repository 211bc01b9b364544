// odekit: the Franka Panda's kinematics (no ODE): modified DH parameters, joint and speed limits,
// forward kinematics of every link frame and the geometric Jacobian of the tool point.
//
// Parameters: Craig's modified DH as published by Franka (frankaemika.github.io/docs,
// "Denavit-Hartenberg parameters"; the same table as Corke's robotics-toolbox Panda model):
// frame i = frame i-1 * RotX(alpha) * TransX(a) * RotZ(q_i) * TransZ(d). The hand is fixed to the
// flange (frame 7 translated 0.107 m along z) turned -pi/4 about z; the tool centre point (TCP,
// between the finger pads) lies 0.1034 m further along the hand's z. All in the base frame [m, rad].
#pragma once

#include <Eigen/Geometry>

#include <array>

namespace odekit::panda {

constexpr int kDof = 7;
using Joints = Eigen::Matrix<double, kDof, 1>;
using Jacobian = Eigen::Matrix<double, 6, kDof>;  // rows: linear (3), angular (3)

struct Dh {
  double a, d, alpha;
};
constexpr std::array<Dh, kDof> kDh{{{0, 0.333, 0},
                                    {0, 0, -EIGEN_PI / 2},
                                    {0, 0.316, EIGEN_PI / 2},
                                    {0.0825, 0, EIGEN_PI / 2},
                                    {-0.0825, 0.384, -EIGEN_PI / 2},
                                    {0, 0, EIGEN_PI / 2},
                                    {0.088, 0, EIGEN_PI / 2}}};
constexpr double kFlange = 0.107;      // flange along frame 7's z
constexpr double kHandYaw = -EIGEN_PI / 4;  // hand about the flange's z
constexpr double kTcp = 0.1034;        // TCP along the hand's z

constexpr std::array<double, kDof> kLower{-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
constexpr std::array<double, kDof> kUpper{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
constexpr std::array<double, kDof> kMaxSpeed{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};  // [rad/s]
// robosuite's start posture: the hand points down in front of the base.
constexpr std::array<double, kDof> kStart{0, EIGEN_PI / 16, 0, -EIGEN_PI / 2 - EIGEN_PI / 3, 0, EIGEN_PI - 0.2,
                                          EIGEN_PI / 4};
constexpr double kFingerTravel = 0.04;  // each finger's opening from the centre line [m]

// Frames 1..7 (index 0..6), the hand (index 7) and the TCP (index 8), relative to the base.
using Frames = std::array<Eigen::Isometry3d, kDof + 2>;
Frames forward(const Joints& q);
// The TCP pose (forward(q)[8]).
Eigen::Isometry3d tcp(const Joints& q);
// Geometric Jacobian of the TCP: [v; w] = J qdot, base frame.
Jacobian jacobian(const Frames& frames);

// Transform from frame i-1 to frame i at joint angle q.
Eigen::Isometry3d link_transform(const Dh& dh, double q);

}  // namespace odekit::panda
