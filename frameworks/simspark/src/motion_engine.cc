// The motion engine: a MotionRequest to hinge-joint effector commands each cycle (walk, turn, get up, say).
#include "simspark/motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "simspark/angles.h"

namespace kse::simspark {

namespace {

constexpr double kDefaultDt = 0.02;

}  // namespace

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
  target[static_cast<std::size_t>(Joint::kHeadPitch)] = near ? FieldGeometry::kHeadDown * 35 : 0;
  AppendJointCommands(controller_.Speeds(current, target, dt), commands);
  bool repeat = request.sayPeriod > 0 && world.now() - said_at_ >= request.sayPeriod;
  if (!request.say.empty() && (fresh || repeat)) {
    commands->append("(say ").append(request.say).append(")");
    said_at_ = world.now();
  }
}

}  // namespace kse::simspark
