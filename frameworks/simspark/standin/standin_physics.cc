// The stand-in's physics: joints move at their speeds within limits, a swinging leg steps the torso, a robot pushes the
// ball.
#include "standin/standin_world.h"

#include <algorithm>
#include <cmath>

#include "simspark/angles.h"

namespace kse::simspark {
namespace {

constexpr double kLegLength = 0.2;  // hip to ankle, metres: stride = leg length x hip angle
// The share of the ideal stride the real server's Nao makes good (its feet slip): the default gait
// walks about 0.245 m/s on rcssserver3d (0.226 on the NaoTH fork, 0.264 on 0.7.1: seven straight
// walks, docs/frameworks/simspark-real-server.md) against 0.33 m/s from the stride alone.
constexpr double kStrideEfficiency = 0.75;
// Likewise for turning: the default gait turns 33-35 deg/s there, against 42 deg/s from the
// yaw-pitch joint alone.
constexpr double kTurnEfficiency = 0.81;
constexpr double kYawAxisFactor = 0.7;  // the hip yaw-pitch joint is tilted 45 degrees
constexpr double kRobotRadius = 0.12;

struct Limits {
  double lo, hi;
};
Limits JointLimits(int j) {
  switch (static_cast<Joint>(j)) {
    case Joint::kHeadYaw: return {-120, 120};
    case Joint::kHeadPitch: return {-45, 45};
    case Joint::kLLeg1:
    case Joint::kRLeg1: return {-90, 1};
    case Joint::kLLeg2:
    case Joint::kRLeg2: return {-45, 45};
    case Joint::kLLeg3:
    case Joint::kRLeg3: return {-25, 100};
    case Joint::kLLeg4:
    case Joint::kRLeg4: return {-130, 1};
    case Joint::kLLeg5:
    case Joint::kRLeg5: return {-45, 75};
    case Joint::kLLeg6:
    case Joint::kRLeg6: return {-45, 45};
    default: return {-120, 120};
  }
}

}  // namespace

void StandinServer::Impl::Move(StandinAgent& a) {
  auto joint = [&](Joint j) -> double& { return a.joint[static_cast<std::size_t>(j)]; };
  double old_hip_l = joint(Joint::kLLeg3), old_hip_r = joint(Joint::kRLeg3);
  double old_yaw_l = joint(Joint::kLLeg1), old_yaw_r = joint(Joint::kRLeg1);
  for (int j = 0; j < kJointCount; ++j) {
    Limits lim = JointLimits(j);
    double& angle = a.joint[static_cast<std::size_t>(j)];
    angle = std::clamp(angle + a.speed[static_cast<std::size_t>(j)] / kDeg * kDt, lim.lo, lim.hi);
  }
  a.gyro_z = 0;
  double knee_l = joint(Joint::kLLeg4), knee_r = joint(Joint::kRLeg4);
  a.left_contact = knee_l >= knee_r - 3;
  a.right_contact = knee_r >= knee_l - 3;
  if (a.fallen) {
    // Up again once the legs have been pulled under the hips and the robot rises from there.
    bool squat = joint(Joint::kLLeg3) > 80 && joint(Joint::kRLeg3) > 80 && joint(Joint::kLLeg4) < -100 &&
                 joint(Joint::kRLeg4) < -100;
    a.squatted |= squat;
    if (a.squatted && joint(Joint::kLLeg3) < 60 && joint(Joint::kRLeg3) < 60) {
      a.fallen = false;
      a.squatted = false;
      ++a.get_ups;
    }
    return;
  }
  if (!a.initialised || a.left_contact == a.right_contact) return;  // double support: no step
  // The supporting foot stays put: the torso moves by the leg's swing over it.
  bool left = a.left_contact;
  // The thigh's pitch: the hip pitch plus the pitch part (-0.71 x) of the tilted yaw-pitch joint.
  double hip_delta = left ? joint(Joint::kLLeg3) - old_hip_l : joint(Joint::kRLeg3) - old_hip_r;
  double yaw_delta = left ? joint(Joint::kLLeg1) - old_yaw_l : joint(Joint::kRLeg1) - old_yaw_r;
  double pitch_delta = hip_delta - kYawAxisFactor * yaw_delta;
  double forward = -kStrideEfficiency * kLegLength * pitch_delta * kDeg;
  double foot_yaw_delta = left ? -(joint(Joint::kLLeg1) - old_yaw_l) : (joint(Joint::kRLeg1) - old_yaw_r);
  double turn = -kTurnEfficiency * kYawAxisFactor * foot_yaw_delta;
  a.theta = Wrap180(a.theta + turn);
  a.gyro_z = turn / kDt;
  a.x += forward * std::cos(a.theta * kDeg);
  a.y += forward * std::sin(a.theta * kDeg);
  a.x = std::clamp(a.x, -field.length / 2 - 1, field.length / 2 + 1);
  a.y = std::clamp(a.y, -field.width / 2 - 1, field.width / 2 + 1);
  // Walking into the ball pushes it ahead.
  double dx = ball_x - a.x, dy = ball_y - a.y;
  if (std::hypot(dx, dy) < kRobotRadius + kBallRadius && forward > 0) {
    ball_x = a.x + (kRobotRadius + kBallRadius + 0.01) * std::cos(a.theta * kDeg);
    ball_y = a.y + (kRobotRadius + kBallRadius + 0.01) * std::sin(a.theta * kDeg);
    ball_touched = true;
  }
}

}  // namespace kse::simspark
