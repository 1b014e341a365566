// Skills: joint poses, a joint-speed controller, an open-loop walk, keyframes and the engine that
// turns a MotionRequest into hinge-joint effector commands each cycle.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "simspark/blackboard_types.h"
#include "simspark/perception.h"
#include "simspark/world_model.h"

namespace kse::simspark {

/// Target angles of the 22 joints, degrees, in Joint order.
using JointPose = std::array<double, kJointCount>;

enum class BodySide { kLeft, kRight };

/// Sets one leg; roll angles are given for the left leg and mirrored for the right.
void SetLeg(JointPose* pose, BodySide side, double hip_yaw_pitch, double hip_roll, double hip_pitch,
            double knee, double ankle_pitch, double ankle_roll);
/// Sets one arm; roll and yaw are given for the left arm and mirrored for the right.
void SetArm(JointPose* pose, BodySide side, double shoulder_pitch, double shoulder_roll,
            double elbow_yaw, double elbow_roll);

/// A slightly crouched stance, the rest pose of every skill.
JointPose StandPose();

/// Converts target angles into joint speeds (the effectors set rad/s, which persist).
/// A proportional term on the angle error plus the target's own rate, clamped.
class JointController {
 public:
  static constexpr double kGain = 8.0;       // 1/s
  static constexpr double kMaxSpeed = 6.0;   // rad/s
  void Reset(const JointPose& current) { last_target_ = current; primed_ = true; }
  std::array<double, kJointCount> Speeds(const JointPose& current, const JointPose& target,
                                         double dt);

 private:
  JointPose last_target_{};
  bool primed_ = false;
};

/// A sinusoidal open-loop gait (central pattern generator). Untuned against real physics.
class WalkGenerator {
 public:
  struct Params {
    double frequency = 1.4;      // steps of both legs per second
    double stride_deg = 14;      // hip pitch amplitude at full forward speed
    double lift_deg = 22;        // extra knee bend of the swinging leg
    double sway_deg = 4;         // hip and ankle roll towards the supporting leg
    double turn_deg = 22;        // hip yaw-pitch opening at full turn
    double accel = 1.5;          // change of the speed fractions per second
  };
  WalkGenerator() = default;
  explicit WalkGenerator(Params params) : params_(params) {}
  /// Advances by dt towards the commanded fractions (forward, turn in [-1, 1]).
  JointPose Step(double dt, double forward, double turn);
  void Reset();
  double forward() const { return forward_; }
  double turn() const { return turn_; }
  double phase() const { return phase_; }
  const Params& params() const { return params_; }

 private:
  Params params_;
  double phase_ = 0;
  double forward_ = 0, turn_ = 0, lift_ = 0;
};

/// A timed list of poses, linearly interpolated.
struct Keyframe {
  double seconds;  // time to move from the previous pose to this one
  JointPose pose;
};
std::vector<Keyframe> GetUpFromFront();
std::vector<Keyframe> GetUpFromBack();

class KeyframePlayer {
 public:
  void Start(std::vector<Keyframe> frames, const JointPose& from);
  /// The pose after dt more seconds.
  JointPose Step(double dt);
  bool done() const { return index_ >= frames_.size(); }

 private:
  std::vector<Keyframe> frames_;
  JointPose from_{};
  std::size_t index_ = 0;
  double t_ = 0;
};

/// Executes MotionRequests: one call per server cycle appends the effector commands.
class MotionEngine {
 public:
  /// Nominal speeds of the gait at full command, used for dead reckoning in WalkTo.
  static constexpr double kNominalSpeed = 0.25;     // m/s
  static constexpr double kNominalTurnRate = 30.0;  // deg/s

  void Step(const MotionRequest& request, const WorldModel& world, std::string* commands);

  /// What the engine is doing, for tests and logs.
  enum class Activity { kStand, kWalk, kGetUp };
  Activity activity() const { return activity_; }
  bool target_reached() const { return target_reached_; }
  int get_ups() const { return get_ups_; }

 private:
  void StartGetUp(const WorldModel& world, const JointPose& current);
  void WalkTowards(double rel_x, double rel_y, double stop_distance, double* forward,
                   double* turn);

  JointController controller_;
  WalkGenerator walk_;
  KeyframePlayer keyframes_;
  Activity activity_ = Activity::kStand;
  int last_serial_ = -1;
  int beamed_serial_ = -1;
  double last_now_ = -1;
  bool target_reached_ = false;
  int get_ups_ = 0;
  // Dead reckoning for WalkTo: odometry pose and the target in its frame.
  double odo_x_ = 0, odo_y_ = 0, odo_theta_ = 0;
  double target_x_ = 0, target_y_ = 0;
  bool target_in_field_ = false;
  double said_at_ = -1e9;
};

/// Appends "(he1 v)(he2 v)..." for the speeds (rad/s).
void AppendJointCommands(const std::array<double, kJointCount>& speeds, std::string* out);

}  // namespace kse::simspark
