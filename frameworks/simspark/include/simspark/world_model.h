// The world model: self-localisation from seen landmarks, the ball, the game state and posture.
#pragma once

#include <string>
#include <utility>

#include "simspark/blackboard_types.h"
#include "simspark/perception.h"

namespace kse::simspark {

/// Field geometry (rcssserver3d 0.7.x defaults: 30 m x 20 m, goals 2.1 m wide, posts 0.8 m).
struct FieldGeometry {
  double length = 30, width = 20, goal_width = 2.1, goal_height = 0.8;
  double camera_height = 0.55;  // the Nao's camera above the ground while standing
  /// Sign of hj2 that tilts the head down: the Nao model's head pitch axis is the torso's +x
  /// (x right, y forward, z up), so a positive angle turns the camera up.
  static constexpr double kHeadDown = -1.0;
  /// The absolute position (left team's frame) of a landmark; z is its height.
  Vec3 LandmarkPosition(int landmark) const;
};

class WorldModel {
 public:
  explicit WorldModel(FieldGeometry field = FieldGeometry()) : field_(field) {}

  /// Folds one message in. State the server sends only once (unum, side) is kept.
  void Update(const Perception& p);

  double now() const { return now_; }
  int cycles() const { return cycles_; }
  const GameInfo& game() const { return game_; }
  const BallPercept& ball() const { return ball_; }
  const SelfPose& self() const { return self_; }
  const InertialSensor& posture() const { return posture_; }
  const TeamState& team() const { return team_; }
  /// Our team's name, to tell team mates' messages from the opponents'.
  void set_team_name(std::string name) { team_name_ = std::move(name); }
  PlayMode play_mode() const { return play_mode_; }
  Side side() const { return side_; }
  const FieldGeometry& field() const { return field_; }
  /// Joint angles of the last message, degrees.
  const std::array<double, kJointCount>& joints() const { return joints_; }
  /// Whether a foot touched the ground in the last message (its FRP was present).
  bool left_foot_contact() const { return left_contact_; }
  bool right_foot_contact() const { return right_contact_; }

  /// Estimates pose from the landmarks of one See (exposed for tests). False with < 2 landmarks.
  bool Localize(const VisionPercept& v, double head_yaw_deg, SelfPose* pose) const;

 private:
  void UpdateGame(const GameStatePercept& gs);
  void UpdatePosture(const Perception& p);
  void UpdateBall(const Perception& p);
  void UpdateTeam(const Perception& p);
  double Ground(const Polar& pol, double object_height, double head_pitch_deg) const;

  FieldGeometry field_;
  double now_ = 0;
  int cycles_ = 0;
  PlayMode play_mode_ = PlayMode::kUnknown;
  Side side_ = Side::kUnknown;
  double ball_seen_at_ = -1;
  bool ball_field_known_ = false;
  GameInfo game_;
  BallPercept ball_;
  SelfPose self_;
  double self_fixed_at_ = -1;
  InertialSensor posture_;
  TeamState team_;
  std::string team_name_;
  double heard_at_ = -1, claimed_at_ = -1;
  bool posture_primed_ = false;
  std::array<double, kJointCount> joints_{};
  bool left_contact_ = false, right_contact_ = false;
};

}  // namespace kse::simspark
