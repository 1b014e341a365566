// Typed perceptors of one SimSpark server message (docs/frameworks/simspark.md, "Protocol facts").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "simspark/sexp.h"

namespace kse::simspark {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

/// A polar observation relative to the camera: metres, degrees, degrees.
struct Polar {
  double distance = 0, azimuth = 0, elevation = 0;
};

// Grouped by limb, as the server names them (one line each):
// clang-format off
/// The 22 hinge joints of the Nao, in the order the server lists them.
enum class Joint : std::uint8_t {
  kHeadYaw, kHeadPitch,                                                          // hj1 hj2
  kRArm1, kRArm2, kRArm3, kRArm4,                                                // raj1-4
  kLArm1, kLArm2, kLArm3, kLArm4,                                                // laj1-4
  kRLeg1, kRLeg2, kRLeg3, kRLeg4, kRLeg5, kRLeg6,                                // rlj1-6
  kLLeg1, kLLeg2, kLLeg3, kLLeg4, kLLeg5, kLLeg6,                                // llj1-6
};
// clang-format on
constexpr int kJointCount = 22;
/// The perceptor name ("hj1", "raj1", ...) of a joint.
std::string_view JointName(int joint);
/// The effector name ("he1", "rae1", ...) of a joint.
std::string_view EffectorName(int joint);
/// The joint index of a perceptor name, or -1.
int JointFromName(std::string_view name);

enum class PlayMode : std::uint8_t {
  kUnknown,
  kBeforeKickOff,
  kKickOffLeft,
  kKickOffRight,
  kPlayOn,
  kThrowInLeft,
  kThrowInRight,
  kCornerKickLeft,
  kCornerKickRight,
  kGoalKickLeft,
  kGoalKickRight,
  kOffsideLeft,
  kOffsideRight,
  kGameOver,
  kGoalLeft,
  kGoalRight,
  kFreeKickLeft,
  kFreeKickRight,
  kDirectFreeKickLeft,
  kDirectFreeKickRight,
  kPassLeft,
  kPassRight,
};
/// The server's spelling ("BeforeKickOff", "KickOff_Left", ...); "unknown" for kUnknown.
std::string_view PlayModeName(PlayMode mode);
PlayMode PlayModeFromName(std::string_view name);

enum class Side : std::uint8_t { kUnknown, kLeft, kRight };

/// GS: the game state. unum and side appear in one message only (right after init).
struct GameStatePercept {
  bool present = false;
  double game_time = 0;
  PlayMode play_mode = PlayMode::kUnknown;
  int score_left = 0, score_right = 0;
  int unum = 0;                // 0 when this message has none
  Side side = Side::kUnknown;  // kUnknown when this message has none
};

/// FRP: present only while the foot touches the ground.
struct FootPressure {
  bool contact = false;
  Vec3 point;  // c
  Vec3 force;  // f, newtons
};

/// Landmarks with known field positions: four corner flags and four goal posts.
enum class Landmark : std::uint8_t { kF1L, kF2L, kF1R, kF2R, kG1L, kG2L, kG1R, kG2R };
constexpr int kLandmarkCount = 8;
std::string_view LandmarkName(int landmark);

struct SeenLine {
  Polar begin, end;
};

struct SeenPlayer {
  std::string team;
  int id = 0;
  /// Body parts seen ("head", "rlowerarm", "llowerarm", "rfoot", "lfoot").
  struct Part {
    std::string name;
    Polar pos;
  };
  std::vector<Part> parts;
  /// The head if seen, else the mean of the parts seen.
  Polar Centre() const;
};

/// See: only what is in view, every third cycle.
struct VisionPercept {
  bool present = false;
  std::array<bool, kLandmarkCount> landmark_seen{};
  std::array<Polar, kLandmarkCount> landmark{};
  bool ball_seen = false;
  Polar ball;
  std::vector<SeenLine> lines;
  std::vector<SeenPlayer> players;
};

/// hear: (hear TEAM TIME self|DIRECTION TEXT); older servers omit TEAM.
struct HearPercept {
  std::string team;
  double game_time = 0;
  bool self = false;
  double direction = 0;  // degrees, when not self
  std::string message;
};

/// Everything one server message carried. Parse() reuses the vectors' capacity.
struct Perception {
  bool has_time = false;
  double now = 0;  // server time, seconds
  GameStatePercept game_state;
  bool has_gyro = false;
  Vec3 gyro;  // deg/s
  bool has_acc = false;
  Vec3 acc;  // m/s^2
  std::array<bool, kJointCount> joint_seen{};
  std::array<double, kJointCount> joint_deg{};
  FootPressure left_foot, right_foot;
  VisionPercept vision;
  std::vector<HearPercept> hear;

  void Clear();
};

/// Fills `out` from one message. Unknown perceptors are skipped; a malformed known one is an
/// error. Returns false with a message in `error` on bad input; never crashes.
class PerceptionParser {
 public:
  bool Parse(std::string_view message, Perception* out, std::string* error);

 private:
  SexpDocument doc_;
};

}  // namespace kse::simspark
