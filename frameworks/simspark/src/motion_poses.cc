// Poses and joint control: setting a leg or an arm, the crouched stance, the joint-speed controller, the legs' inverse kinematics.
#include "simspark/motion.h"

#include <cmath>

#include "simspark/angles.h"

namespace kse::simspark {

namespace {

int J(Joint j) { return static_cast<int>(j); }
double& At(JointPose* pose, Joint j) { return (*pose)[static_cast<std::size_t>(J(j))]; }

}  // namespace

void SetLeg(JointPose* pose, BodySide side, double hip_yaw_pitch, double hip_roll,
            double hip_pitch, double knee, double ankle_pitch, double ankle_roll) {
  bool left = side == BodySide::kLeft;
  double mirror = left ? 1.0 : -1.0;
  At(pose, left ? Joint::kLLeg1 : Joint::kRLeg1) = hip_yaw_pitch;
  At(pose, left ? Joint::kLLeg2 : Joint::kRLeg2) = mirror * hip_roll;
  At(pose, left ? Joint::kLLeg3 : Joint::kRLeg3) = hip_pitch;
  At(pose, left ? Joint::kLLeg4 : Joint::kRLeg4) = knee;
  At(pose, left ? Joint::kLLeg5 : Joint::kRLeg5) = ankle_pitch;
  At(pose, left ? Joint::kLLeg6 : Joint::kRLeg6) = mirror * ankle_roll;
}

void SetArm(JointPose* pose, BodySide side, double shoulder_pitch, double shoulder_roll,
            double elbow_yaw, double elbow_roll) {
  bool left = side == BodySide::kLeft;
  double mirror = left ? 1.0 : -1.0;
  At(pose, left ? Joint::kLArm1 : Joint::kRArm1) = shoulder_pitch;
  At(pose, left ? Joint::kLArm2 : Joint::kRArm2) = mirror * shoulder_roll;
  At(pose, left ? Joint::kLArm3 : Joint::kRArm3) = mirror * elbow_yaw;
  At(pose, left ? Joint::kLArm4 : Joint::kRArm4) = mirror * elbow_roll;
}

JointPose StandPose() {
  // The walk at rest: its crouch and lean, so starting and stopping cause no jump.
  return WalkGenerator().Step(0, 0, 0);
}

std::array<double, kJointCount> JointController::Speeds(const JointPose& current,
                                                        const JointPose& target, double dt) {
  if (!primed_) Reset(target);
  std::array<double, kJointCount> speeds{};
  for (std::size_t j = 0; j < speeds.size(); ++j) {
    double rate = dt > 0 ? (target[j] - last_target_[j]) / dt : 0;  // deg/s
    double error = target[j] - current[j];                          // deg
    speeds[j] = Clamp((rate + kGain * error) * kDeg, -kMaxSpeed, kMaxSpeed);
  }
  last_target_ = target;
  return speeds;
}

bool LegIk(double x, double z, double* hip_pitch, double* knee) {
  constexpr double kThigh = 0.12, kShank = 0.10;  // hip to knee, knee to ankle (nao naoleg.rsg)
  double d = std::hypot(x, z);
  bool reachable = d <= kThigh + kShank - 1e-3 && d >= 0.05;
  d = Clamp(d, 0.05, kThigh + kShank - 1e-3);
  double inner = std::acos(Clamp((kThigh * kThigh + kShank * kShank - d * d) /
                                     (2 * kThigh * kShank), -1, 1));
  double beta = std::acos(Clamp((kThigh * kThigh + d * d - kShank * kShank) / (2 * kThigh * d),
                                -1, 1));
  // The knee bends forward of the hip-ankle line: the thigh leans ahead of it by beta.
  *hip_pitch = (std::atan2(x, z) + beta) / kDeg;
  *knee = -(kPi - inner) / kDeg;
  return reachable;
}

}  // namespace kse::simspark
