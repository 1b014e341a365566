// The closed-loop walk (WalkGenerator) and its parameters' text form.
#include "simspark/motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "simspark/angles.h"

namespace kse::simspark {

namespace {

double Approach(double value, double target, double step) {
  if (value < target) return std::min(target, value + step);
  return std::max(target, value - step);
}

}  // namespace

void WalkGenerator::Reset() {
  phase_ = 0;
  forward_ = turn_ = amplitude_ = 0;
  hold_ = 0;
}

JointPose WalkGenerator::Step(double dt, double forward, double turn,
                              const WalkFeedback& feedback) {
  const Params& p = params_;
  forward = Clamp(forward, -1, 1);
  turn = Clamp(turn, -1, 1);
  forward_ = Approach(forward_, forward, p.accel * dt);
  turn_ = Approach(turn_, turn, p.accel * 2 * dt);
  bool moving = std::fabs(forward) > 0.02 || std::fabs(turn) > 0.02;
  // The stepping amplitude ramps up before the robot moves and down (at the end of a step)
  // before it stops, so it never starts or ends a step with a foot in the air.
  double target_amp = moving ? 1.0 : 0.0;
  amplitude_ = Approach(amplitude_, target_amp, 2.5 * dt);
  if (amplitude_ > 0 || std::fabs(std::sin(phase_)) > 0.05) {
    // Turning in place steps slower than walking; the phase stays continuous.
    double speed = std::min(1.0, std::fabs(forward_) / 0.5);
    double frequency = p.turn_frequency + (p.frequency - p.turn_frequency) * speed;
    double next = phase_ + 2 * kPi * frequency * dt;
    // Wait (a bounded time) at the end of a swing until the swinging foot touches down.
    bool left_landing = phase_ < kPi && next >= kPi;
    bool right_landing = next >= 2 * kPi;
    bool airborne = feedback.valid && ((left_landing && !feedback.left_contact) ||
                                       (right_landing && !feedback.right_contact));
    if (p.wait_contact > 0 && airborne && hold_ < 0.1 * p.wait_contact) {
      hold_ += dt;
    } else {
      hold_ = 0;
      phase_ = std::fmod(next, 2 * kPi);
    }
  }

  JointPose pose{};
  double step = p.step_length * forward_;
  // The torso moves over the supporting foot: right during the left swing (phase in [0, pi)).
  double sway = p.sway * amplitude_ * std::sin(phase_ + p.sway_lead);
  double gyro_pitch = feedback.valid ? feedback.gyro_x : 0;
  double gyro_roll = feedback.valid ? feedback.gyro_y : 0;
  double hip_swing_total = 0;
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    bool left = side == BodySide::kLeft;
    double phi = left ? phase_ : std::fmod(phase_ + kPi, 2 * kPi);
    bool swinging = phi < kPi;
    // Foot x: forward along a half cosine in swing, back linearly in stance (the torso then
    // moves at a constant speed over the supporting foot).
    double x = swinging ? -step / 2 * std::cos(phi) : step / 2 - step * (phi - kPi) / kPi;
    double lift = swinging ? p.step_height * amplitude_ * std::sin(phi) : 0;
    double hip = 0, knee = 0;
    LegIk(x, p.height - lift, &hip, &knee);
    double ankle = -(hip + knee) + p.gyro_pitch * gyro_pitch;
    hip += p.lean;
    // Sway: both feet move to the other side of the torso (outward for one leg, inward for the
    // other); SetLeg mirrors rolls, so a positive value is outward for either leg.
    double roll = std::atan2(left ? sway : -sway, p.height) / kDeg;
    double roll_fb = p.gyro_roll * gyro_roll;
    // Turning: the leg on the turn side opens in its swing and closes in its stance.
    bool turning_this_way = left ? turn_ > 0 : turn_ < 0;
    double opening = swinging ? (1 - std::cos(phi)) / 2 : (1 + std::cos(phi - kPi)) / 2;
    double yaw = turning_this_way ? -p.turn_deg * std::fabs(turn_) * opening * amplitude_ : 0;
    // The yaw-pitch axis is (-0.71, 0, +-0.71): turning it by yaw also pitches the thigh by
    // -0.71 yaw, which the hip pitch takes back.
    hip += p.yaw_comp * 0.7071 * yaw;
    SetLeg(&pose, side, yaw, roll + (left ? roll_fb : -roll_fb), hip, knee, ankle,
           -roll + (left ? -roll_fb : roll_fb));
    hip_swing_total += left ? hip : -hip;
  }
  // Arms counter-swing the legs: the left arm goes forward with the right leg.
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    double s = side == BodySide::kLeft ? -hip_swing_total : hip_swing_total;
    SetArm(&pose, side, -90 + p.arm_swing * s / 2, 8, 0, 0);
  }
  return pose;
}

namespace {

struct ParamField {
  const char* name;
  double WalkGenerator::Params::*field;
};
constexpr ParamField kParamFields[] = {
    {"frequency", &WalkGenerator::Params::frequency},
    {"step_length", &WalkGenerator::Params::step_length},
    {"step_height", &WalkGenerator::Params::step_height},
    {"height", &WalkGenerator::Params::height},
    {"sway", &WalkGenerator::Params::sway},
    {"sway_lead", &WalkGenerator::Params::sway_lead},
    {"lean", &WalkGenerator::Params::lean},
    {"turn_deg", &WalkGenerator::Params::turn_deg},
    {"yaw_comp", &WalkGenerator::Params::yaw_comp},
    {"turn_frequency", &WalkGenerator::Params::turn_frequency},
    {"arm_swing", &WalkGenerator::Params::arm_swing},
    {"gyro_pitch", &WalkGenerator::Params::gyro_pitch},
    {"gyro_roll", &WalkGenerator::Params::gyro_roll},
    {"wait_contact", &WalkGenerator::Params::wait_contact},
    {"accel", &WalkGenerator::Params::accel},
};

}  // namespace

bool ParseWalkParams(const std::string& text, WalkGenerator::Params* params, std::string* error) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    start = end + 1;
    std::size_t eq = item.find('=');
    std::string name = item.substr(0, eq);
    const ParamField* found = nullptr;
    for (const ParamField& f : kParamFields) {
      if (name == f.name) found = &f;
    }
    if (found == nullptr || eq == std::string::npos) {
      std::string names;
      for (const ParamField& f : kParamFields) names += std::string(names.empty() ? "" : " ") + f.name;
      *error = "bad walk parameter '" + item + "': expected name=value, the name one of " + names;
      return false;
    }
    char* stop = nullptr;
    std::string value = item.substr(eq + 1);
    double v = std::strtod(value.c_str(), &stop);
    if (value.empty() || *stop != '\0' || !std::isfinite(v)) {
      *error = "bad walk parameter value '" + item + "': expected a number";
      return false;
    }
    params->*(found->field) = v;
  }
  return true;
}

std::string FormatWalkParams(const WalkGenerator::Params& params) {
  std::string out;
  char buffer[64];
  for (const ParamField& f : kParamFields) {
    std::snprintf(buffer, sizeof buffer, "%s%s=%g", out.empty() ? "" : ",", f.name,
                  params.*(f.field));
    out += buffer;
  }
  return out;
}

}  // namespace kse::simspark
