// Skills: poses, joint-speed control, the sinusoidal walk, get-up keyframes and the motion engine.
#include "simspark/motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>

#include "simspark/angles.h"

namespace kse::simspark {
namespace {

constexpr double kDefaultDt = 0.02;

int J(Joint j) { return static_cast<int>(j); }
double& At(JointPose* pose, Joint j) { return (*pose)[static_cast<std::size_t>(J(j))]; }

double Approach(double value, double target, double step) {
  if (value < target) return std::min(target, value + step);
  return std::max(target, value - step);
}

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
namespace {

// One get-up keyframe: both legs and both arms. Roll and yaw angles are given for the left side
// and mirrored for the right (as SetLeg and SetArm do), so a sequence may be asymmetric only by
// giving the right side its own angles.
struct Leg {
  double hip_yaw_pitch, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll;
};
struct Arm {
  double shoulder_pitch, shoulder_roll, elbow_yaw, elbow_roll;
};
struct GetUpFrame {
  double seconds;
  Leg left_leg, right_leg;
  Arm left_arm, right_arm;
};

GetUpFrame Both(double seconds, Leg leg, Arm arm) { return {seconds, leg, leg, arm, arm}; }

JointPose FramePose(const GetUpFrame& f) {
  JointPose pose{};
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    bool left = side == BodySide::kLeft;
    const Leg& l = left ? f.left_leg : f.right_leg;
    const Arm& a = left ? f.left_arm : f.right_arm;
    SetLeg(&pose, side, l.hip_yaw_pitch, l.hip_roll, l.hip_pitch, l.knee, l.ankle_pitch,
           l.ankle_roll);
    SetArm(&pose, side, a.shoulder_pitch, a.shoulder_roll, a.elbow_yaw, a.elbow_roll);
  }
  return pose;
}

// The frames, then the stand pose (the walk at rest) over `stand_seconds`.
std::vector<Keyframe> Sequence(std::initializer_list<GetUpFrame> frames, double stand_seconds) {
  std::vector<Keyframe> out;
  for (const GetUpFrame& f : frames) out.push_back({f.seconds, FramePose(f)});
  out.push_back({stand_seconds, StandPose()});
  return out;
}

}  // namespace

std::vector<Keyframe> GetUpFromFront() {
  // Lying on the belly. Found by a hill-climbing search on rcssserver3d 0.7.1 (official Nao
  // model) from a continuous fitness (torso height and weight on the feet): pike the hips up
  // with the arms back along the body, snap the knees under the hips while the arms swing out,
  // open the hip yaw-pitch (it adds hip flexion beyond the hip pitch's 100-degree limit), so the
  // hips can sit back between the heels; then the ankles flex fully to put the feet flat under
  // the hips, and from that squat the robot rises. It stood up after 14 of 15 front falls on
  // official 0.7.1 and 6 of 6 on NaoTH 0.7.3 (docs/frameworks/simspark-real-server.md). The
  // angles are the search's own: a candidate rounded to whole degrees failed 2 times in 3.
  // Legs: {hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch, ankle roll};
  // arms: {shoulder pitch, shoulder roll, elbow yaw, elbow roll}.
  return Sequence(
      {
          Both(0.504, {-13.8, -12.7, 80, -18.8, -34.8, 12}, {-120, 1.7, -67, -85.7}),  // pike
          Both(0.1, {-29.6, 5.6, 83.7, -110.9, -31.5, -2}, {29.9, 45, 16.6, -34.7}),  // knees in
          Both(0.402, {-30.7, -24.7, 94.3, -102, -0.7, -12.8}, {-22, 53.2, -105.8, -14}),  // back
          Both(0.1, {-30, 1.1, 92, -95.2, 75, 12}, {-37, 52.2, -108.2, -12.7}),  // feet flat
          Both(0.545, {-29, -14, 99.1, -124.6, 67, 4.3}, {28.6, -0.9, -6.6, -11.1}),  // squat
      },
      0.8);
}

std::vector<Keyframe> GetUpFromBack() {
  // Lying on the back: a "frog" squat. A plain sit-up and tuck tips the robot back over (the hip
  // pitch stops at 100 degrees with the feet in front of the hips). Instead the hip yaw-pitch
  // opens to -67..-82 degrees and the hips roll out 45 degrees, so the legs spread wide and the
  // tilted joints add hip flexion; the arms, down behind the back, prop the torso up while the
  // knees tuck and the ankles flex fully, which puts the feet beside the hips instead of in front
  // of them; then the arms swing forward, the legs close under the hips and the robot rises from
  // that squat. Found by a hill-climbing search on rcssserver3d 0.7.1 (official Nao model) from
  // the same continuous fitness as GetUpFromFront, seeded by hand with this frog shape
  // (docs/frameworks/simspark-real-server.md, "Getting up"). It stood up after 13 of 13 back
  // falls on official 0.7.1 and 3 of 3 on NaoTH 0.7.3. The angles are the search's own.
  // Legs: {hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch, ankle roll};
  // arms: {shoulder pitch, shoulder roll, elbow yaw, elbow roll}.
  return Sequence(
      {
          Both(0.741, {1, -13.1, -22.5, 1, -20.5, 0.1}, {-120, 26, 45.3, -4.5}),  // arms behind
          Both(1.022, {-66.7, 43.4, 100, -54.8, -29.4, 13.9}, {-120, -0.1, 59, 1}),  // sit, spread
          Both(0.701, {-75.2, 44.5, 100, -95.6, 38.6, -2.6}, {-92.9, 55.1, -55.7, -25.6}),  // tuck
          Both(0.371, {-82.2, 45, 71.3, -130, 75, 1.1}, {7.1, 56.6, 88.7, -50.8}),  // frog squat
          Both(0.541, {-14.4, -14.9, 100, -103.5, 47.4, 12}, {-5, 4.5, 97.5, 0.5}),  // legs in
      },
      0.8);
}

void KeyframePlayer::Start(std::vector<Keyframe> frames, const JointPose& from) {
  frames_ = std::move(frames);
  from_ = from;
  index_ = 0;
  t_ = 0;
}

JointPose KeyframePlayer::Step(double dt) {
  if (done()) return frames_.empty() ? from_ : frames_.back().pose;
  t_ += dt;
  while (index_ < frames_.size() && t_ >= frames_[index_].seconds) {
    t_ -= frames_[index_].seconds;
    from_ = frames_[index_].pose;
    ++index_;
  }
  if (done()) return from_;
  const Keyframe& k = frames_[index_];
  double a = k.seconds > 0 ? t_ / k.seconds : 1;
  JointPose pose{};
  for (std::size_t j = 0; j < pose.size(); ++j) pose[j] = from_[j] + a * (k.pose[j] - from_[j]);
  return pose;
}

void AppendJointCommands(const std::array<double, kJointCount>& speeds, std::string* out) {
  char buffer[32];
  for (int j = 0; j < kJointCount; ++j) {
    std::string_view name = EffectorName(j);
    int n = std::snprintf(buffer, sizeof buffer, " %.4f)", speeds[static_cast<std::size_t>(j)]);
    out->push_back('(');
    out->append(name);
    out->append(buffer, static_cast<std::size_t>(n));
  }
}

WalkFeedback MotionEngine::Feedback(const WorldModel& world) {
  WalkFeedback f;
  f.valid = true;
  f.gyro_x = world.posture().gyroX;
  f.gyro_y = world.posture().gyroY;
  f.left_contact = world.left_foot_contact();
  f.right_contact = world.right_foot_contact();
  return f;
}

void MotionEngine::StartGetUp(const WorldModel& world, const JointPose& current) {
  keyframes_.Start(world.posture().fallenBack ? GetUpFromBack() : GetUpFromFront(), current);
  activity_ = Activity::kGetUp;
  settle_for_ = 0;
  ++get_ups_;
}

void MotionEngine::WalkTowards(double rel_x, double rel_y, double stop_distance, double* forward,
                               double* turn) {
  double distance = std::hypot(rel_x, rel_y);
  double angle = std::atan2(rel_y, rel_x) / kDeg;
  *forward = 0;
  *turn = 0;
  if (distance < stop_distance) {
    target_reached_ = true;
    return;
  }
  target_reached_ = false;
  if (std::fabs(angle) > 25) {
    *turn = angle > 0 ? 1 : -1;  // turn in place first
    return;
  }
  *forward = Clamp(distance / 0.5, 0.3, 1.0);
  *turn = Clamp(angle / 30, -1, 1);
}

void MotionEngine::Step(const MotionRequest& request, const WorldModel& world,
                        std::string* commands) {
  double dt = last_now_ >= 0 ? Clamp(world.now() - last_now_, 0.0, 0.1) : kDefaultDt;
  if (dt == 0) dt = kDefaultDt;
  last_now_ = world.now();
  const JointPose& current = world.joints();
  lying_for_ = world.posture().fallen && activity_ != Activity::kGetUp ? lying_for_ + dt : 0;

  bool fresh = request.serial != last_serial_;
  last_serial_ = request.serial;

  if (request.motion == MotionRequest::kBeam && request.serial != beamed_serial_ &&
      (world.game().beforeKickOff || world.play_mode() == PlayMode::kGoalLeft ||
       world.play_mode() == PlayMode::kGoalRight)) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(beam %.2f %.2f %.1f)", request.beamX, request.beamY,
                  request.beamDeg);
    commands->append(buffer);
    beamed_serial_ = request.serial;
  }

  // Odometry from what the gait was told (the stand-in and a good walk roughly agree).
  double step_speed = walk_.forward() * kNominalSpeed * dt;
  odo_theta_ += walk_.turn() * kNominalTurnRate * dt;
  odo_x_ += std::cos(odo_theta_ * kDeg) * step_speed;
  odo_y_ += std::sin(odo_theta_ * kDeg) * step_speed;

  // WalkTo follows the target in field coordinates while the robot can localise, else by dead
  // reckoning from what the gait was told.
  const SelfPose& self = world.self();
  bool localised = self.valid && self.age < 1.0;
  if (fresh && request.motion == MotionRequest::kWalkTo) {
    target_in_field_ = localised;
    double x0 = localised ? self.x : odo_x_, y0 = localised ? self.y : odo_y_;
    double th = (localised ? self.heading : odo_theta_) * kDeg;
    target_x_ = x0 + std::cos(th) * request.targetX - std::sin(th) * request.targetY;
    target_y_ = y0 + std::sin(th) * request.targetX + std::cos(th) * request.targetY;
    target_reached_ = false;
  }

  JointPose target;
  if (activity_ == Activity::kGetUp) {
    target = keyframes_.Step(dt);
    if (keyframes_.done()) {
      activity_ = Activity::kStand;
      walk_.Reset();
    }
  } else if (request.motion == MotionRequest::kGetUp || lying_for_ > kReflexSeconds) {
    // A behavior that never asks (or is stuck in another state) still gets up, after a while.
    // The get-up waits until the body has come to rest (at most kSettleSeconds): started while
    // the robot was still falling, a front get-up failed its first attempt in 4 of 6 falls on
    // rcssserver3d (1 in 6 with the wait): it then begins from a posture it was not made for.
    const InertialSensor& s = world.posture();
    settle_for_ = s.fallen ? settle_for_ + dt : 0;
    bool still = std::max({std::fabs(s.gyroX), std::fabs(s.gyroY), std::fabs(s.gyroZ)}) <
                 kStillRate;
    if (s.fallen && (still || settle_for_ >= kSettleSeconds)) {
      StartGetUp(world, current);
      target = keyframes_.Step(dt);
    } else {
      target = walk_.Step(dt, 0, 0, Feedback(world));  // settling, or not fallen after all
    }
  } else {
    double forward = 0, turn = 0;
    const BallPercept& ball = world.ball();
    switch (request.motion) {
      case MotionRequest::kWalk:
        forward = request.forward;
        turn = request.turn;
        break;
      case MotionRequest::kTurn:
        turn = request.turn > 0 ? 1 : request.turn < 0 ? -1 : 0;
        break;
      case MotionRequest::kWalkTo: {
        bool field = target_in_field_ && self.valid;
        double th = (field ? self.heading : odo_theta_) * kDeg;
        double dx = target_x_ - (field ? self.x : odo_x_);
        double dy = target_y_ - (field ? self.y : odo_y_);
        double c = std::cos(th), s = std::sin(th);
        WalkTowards(c * dx + s * dy, -s * dx + c * dy, 0.15, &forward, &turn);
        break;
      }
      case MotionRequest::kWalkToBall:
        if (ball.ballFound) {
          WalkTowards(ball.relX, ball.relY, 0.22, &forward, &turn);
        } else {
          turn = 1;
        }
        break;
      case MotionRequest::kTurnToBall:
        if (ball.ballFound && std::fabs(Wrap180(ball.horizontalAngle)) > 4) {
          turn = ball.horizontalAngle > 0 ? 1 : -1;
        } else if (!ball.ballFound) {
          turn = 1;
        }
        break;
      case MotionRequest::kSearchBall:
        turn = ball.ballFound ? 0 : 1;
        break;
      case MotionRequest::kWalkToField:
      case MotionRequest::kSupportBall:
      case MotionRequest::kGuardGoal: {
        double tx = request.targetX, ty = request.targetY;
        if (request.motion != MotionRequest::kWalkToField) {
          if (!ball.everSeen || !self.valid) {
            turn = 1;  // look for the ball (and landmarks) first; then use its last position
            break;
          }
          double goal_x = -world.field().length / 2;
          if (request.motion == MotionRequest::kSupportBall) {
            // On the line from the ball to the own goal's centre, `forward` metres from the ball.
            double dx = goal_x - ball.fieldX, dy = -ball.fieldY, d = std::hypot(dx, dy);
            double behind = std::max(0.5, request.forward);
            tx = d > behind ? ball.fieldX + dx / d * behind : goal_x + 0.5;
            ty = d > behind ? ball.fieldY + dy / d * behind : 0;
          } else {
            tx = goal_x + 1.0;
            ty = Clamp(ball.fieldY * 0.3, -world.field().goal_width / 2, world.field().goal_width / 2);
          }
        }
        if (!self.valid) {
          turn = 1;
          break;
        }
        double th = self.heading * kDeg, dx = tx - self.x, dy = ty - self.y;
        double c = std::cos(th), s = std::sin(th);
        WalkTowards(c * dx + s * dy, -s * dx + c * dy, 0.3, &forward, &turn);
        if (target_reached_ && !ball.ballFound) {
          turn = 1;  // there, but the ball is out of sight (behind): turn until it is seen
        } else if (target_reached_ && std::fabs(ball.horizontalAngle) > 20) {
          turn = ball.horizontalAngle > 0 ? 1 : -1;  // there: face the ball
        }
        break;
      }
      default:
        break;
    }
    target = walk_.Step(dt, forward, turn, Feedback(world));
    activity_ = std::fabs(walk_.forward()) + std::fabs(walk_.turn()) > 0.02 ? Activity::kWalk
                                                                            : Activity::kStand;
  }
  // Look down at a near ball, so it stays in view up to the feet.
  const BallPercept& ball = world.ball();
  bool near = ball.ballFound && ball.distance < 1.2 && activity_ != Activity::kGetUp;
  target[static_cast<std::size_t>(J(Joint::kHeadPitch))] = near ? FieldGeometry::kHeadDown * 35 : 0;
  AppendJointCommands(controller_.Speeds(current, target, dt), commands);
  bool repeat = request.sayPeriod > 0 && world.now() - said_at_ >= request.sayPeriod;
  if (!request.say.empty() && (fresh || repeat)) {
    commands->append("(say ").append(request.say).append(")");
    said_at_ = world.now();
  }
}

}  // namespace kse::simspark
