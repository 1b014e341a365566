// Skills: poses, joint-speed control, the sinusoidal walk, get-up keyframes and the motion engine.
#include "simspark/motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  JointPose pose{};
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    // Hip + knee + ankle pitch sum to zero: the foot stays parallel to the torso's base.
    SetLeg(&pose, side, 0, 0, 25, -50, 25, 0);
    SetArm(&pose, side, -90, 8, 0, 0);
  }
  return pose;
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

void WalkGenerator::Reset() {
  phase_ = 0;
  forward_ = turn_ = lift_ = 0;
}

JointPose WalkGenerator::Step(double dt, double forward, double turn) {
  forward = Clamp(forward, -1, 1);
  turn = Clamp(turn, -1, 1);
  forward_ = Approach(forward_, forward, params_.accel * dt);
  turn_ = Approach(turn_, turn, params_.accel * 2 * dt);
  bool moving = std::fabs(forward) > 0.02 || std::fabs(turn) > 0.02;
  lift_ = Approach(lift_, moving ? 1.0 : 0.0, 2.0 * dt);
  if (lift_ > 0) phase_ = std::fmod(phase_ + 2 * kPi * params_.frequency * dt, 2 * kPi);

  JointPose pose = StandPose();
  double stride = params_.stride_deg * forward_;
  // A positive hip roll on both legs (axis: the torso's forward y) moves the torso to the right,
  // over the right foot, which is what the left leg's swing (cos > 0) needs.
  double sway = params_.sway_deg * lift_ * std::cos(phase_);
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    bool left = side == BodySide::kLeft;
    double phi = left ? phase_ : phase_ + kPi;
    double swing = std::max(0.0, std::cos(phi)) * lift_;   // this leg is in the air
    double lift = params_.lift_deg * swing;
    double opening = (1 + std::sin(phi)) / 2;             // grows in swing, returns in stance
    bool turning_this_way = left ? turn_ > 0 : turn_ < 0;
    double yaw = turning_this_way ? -params_.turn_deg * std::fabs(turn_) * opening * lift_ : 0;
    double hip = 25 + stride * std::sin(phi) + lift / 2;
    double knee = -50 - lift;
    double ankle = -(hip + knee);  // keep the foot flat
    // Sway is the same roll on both legs (it moves the torso sideways), so undo the mirroring.
    double roll = left ? sway : -sway;
    SetLeg(&pose, side, yaw, roll, hip, knee, ankle, -roll);
    // Arms swing against the legs for balance.
    SetArm(&pose, side, -90 - 0.8 * stride * std::sin(phi), 8, 0, 0);
  }
  return pose;
}

namespace {

JointPose Pose(double arm_pitch, double arm_roll, double hip, double knee, double ankle) {
  JointPose pose{};
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    SetLeg(&pose, side, 0, 0, hip, knee, ankle, 0);
    SetArm(&pose, side, arm_pitch, arm_roll, 0, 0);
  }
  return pose;
}

}  // namespace

std::vector<Keyframe> GetUpFromFront() {
  // Lying on the belly: hands ahead, pull the knees under the hips, push up, crouch, stand.
  return {
      {0.4, Pose(0, 10, 0, 0, 0)},
      {0.5, Pose(-60, 20, 90, -120, 60)},
      {0.5, Pose(-110, 20, 100, -130, 45)},
      {0.7, Pose(-90, 10, 55, -95, 40)},
      {0.6, StandPose()},
  };
}

std::vector<Keyframe> GetUpFromBack() {
  // Lying on the back: hands behind, sit up, feet under the hips, arms forward, crouch, stand.
  return {
      {0.4, Pose(-120, 20, 0, 0, 0)},
      {0.5, Pose(-120, 20, 100, 0, 0)},
      {0.6, Pose(-110, 20, 100, -130, 60)},
      {0.7, Pose(0, 10, 60, -100, 45)},
      {0.6, StandPose()},
  };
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

void MotionEngine::StartGetUp(const WorldModel& world, const JointPose& current) {
  keyframes_.Start(world.posture().fallenBack ? GetUpFromBack() : GetUpFromFront(), current);
  activity_ = Activity::kGetUp;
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
  } else if (request.motion == MotionRequest::kGetUp) {
    if (world.posture().fallen) {
      StartGetUp(world, current);
      target = keyframes_.Step(dt);
    } else {
      target = walk_.Step(dt, 0, 0);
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
        if (target_reached_ && ball.ballFound && std::fabs(ball.horizontalAngle) > 20) {
          turn = ball.horizontalAngle > 0 ? 1 : -1;  // there: face the ball
        }
        break;
      }
      default:
        break;
    }
    target = walk_.Step(dt, forward, turn);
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
