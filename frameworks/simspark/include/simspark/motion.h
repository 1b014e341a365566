// Skills: joint poses, a joint-speed controller, a closed-loop walk, keyframes and the engine that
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

/// A crouched stance (the walk at rest), the rest pose of every skill.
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

/// Sensor feedback for the walk (what the gait closes its loop on).
struct WalkFeedback {
  bool valid = false;
  double gyro_x = 0, gyro_y = 0;  // deg/s about the torso's x (right) and y (forward) axes
  bool left_contact = false, right_contact = false;  // FRP present
};

/// A closed-loop walk: a central pattern generator over foot positions (sagittal two-link
/// inverse kinematics, lateral sway by hip/ankle roll), with gyro damping on the ankles, a
/// phase that waits for the swing foot's touch-down, and counter-swinging arms.
class WalkGenerator {
 public:
  struct Params {
    double frequency = 2.4;      // gait cycles (two steps) per second
    double step_length = 0.065;  // metres per step at full forward speed
    double step_height = 0.02;   // swing foot lift, metres
    double height = 0.19;        // hip-to-ankle distance while walking, metres (straight: 0.22)
    double sway = 0.02;          // lateral shift of the torso over the supporting foot, metres
    double sway_lead = 0.0;      // phase lead of the sway, radians
    double lean = 6;             // forward lean of the torso, degrees
    double turn_deg = 30;        // hip yaw-pitch opening per step at full turn
    double yaw_comp = 1.0;       // cancels the hip pitch the 45-degree yaw-pitch axis adds (1: fully)
    double turn_frequency = 2.0; // gait cycles per second when turning in place
    double arm_swing = 1.2;      // arm pitch per degree of hip swing
    // Ankle pitch correction, degrees per deg/s of pitch rate. Off by default: at 0.05 it rocked
    // a standing robot at about 10 Hz on rcssserver3d (the correction enters the target, whose
    // rate the joint controller feeds forward), and the walk was faster without it.
    double gyro_pitch = 0.0;
    double gyro_roll = 0.0;      // ankle and hip roll correction, degrees per deg/s of roll rate
    double wait_contact = 1.0;   // 1: hold the phase at the step's end until the foot lands
    double accel = 1.2;          // change of the speed fractions per second
  };
  WalkGenerator() = default;
  explicit WalkGenerator(Params params) : params_(params) {}
  /// Advances by dt towards the commanded fractions (forward, turn in [-1, 1]).
  JointPose Step(double dt, double forward, double turn, const WalkFeedback& feedback = {});
  void Reset();
  double forward() const { return forward_; }
  double turn() const { return turn_; }
  double phase() const { return phase_; }
  const Params& params() const { return params_; }
  void set_params(const Params& params) { params_ = params; }

 private:
  Params params_;
  double phase_ = 0;
  double forward_ = 0, turn_ = 0, amplitude_ = 0;
  double hold_ = 0;  // seconds the phase has waited for a touch-down
};

/// Parses "name=value,name=value" (Params field names) into `params`.
bool ParseWalkParams(const std::string& text, WalkGenerator::Params* params, std::string* error);
/// The parameters as "name=value,..." (for logs).
std::string FormatWalkParams(const WalkGenerator::Params& params);

/// Sagittal leg inverse kinematics: the foot at (x forward, z down) metres from the hip gives
/// hip pitch and knee (degrees, the Nao model's signs); false when out of reach (clamped).
bool LegIk(double x, double z, double* hip_pitch, double* knee);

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
  static constexpr double kNominalSpeed = 0.245;    // m/s (measured on rcssserver3d)
  static constexpr double kNominalTurnRate = 34.0;  // deg/s (measured on rcssserver3d)
  /// Lying this long without a GetUp request starts one anyway (the get-up reflex).
  static constexpr double kReflexSeconds = 1.0;
  /// A get-up starts once the body is at rest (every gyro rate below kStillRate, deg/s), or
  /// kSettleSeconds after the request at the latest.
  static constexpr double kStillRate = 40.0;
  static constexpr double kSettleSeconds = 0.6;

  void Step(const MotionRequest& request, const WorldModel& world, std::string* commands);
  /// The gait's parameters (defaults: tuned on rcssserver3d).
  void set_walk_params(const WalkGenerator::Params& params) { walk_.set_params(params); }

  /// What the engine is doing, for tests and logs.
  enum class Activity { kStand, kWalk, kGetUp };
  Activity activity() const { return activity_; }
  bool target_reached() const { return target_reached_; }
  int get_ups() const { return get_ups_; }

 private:
  void StartGetUp(const WorldModel& world, const JointPose& current);
  static WalkFeedback Feedback(const WorldModel& world);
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
  double lying_for_ = 0;  // seconds fallen without a get-up under way
  double settle_for_ = 0;  // seconds a get-up has waited for the body to come to rest
  // Dead reckoning for WalkTo: odometry pose and the target in its frame.
  double odo_x_ = 0, odo_y_ = 0, odo_theta_ = 0;
  double target_x_ = 0, target_y_ = 0;
  bool target_in_field_ = false;
  double said_at_ = -1e9;
};

/// Appends "(he1 v)(he2 v)..." for the speeds (rad/s).
void AppendJointCommands(const std::array<double, kJointCount>& speeds, std::string* out);

}  // namespace kse::simspark
