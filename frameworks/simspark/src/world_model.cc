// The world model: folds each message into pose, ball, game and posture estimates.
#include "simspark/world_model.h"

#include <cmath>

#include "simspark/angles.h"

namespace kse::simspark {
namespace {

constexpr double kBallRadius = 0.042;
constexpr double kBallLostAfter = 1.0;  // seconds without seeing it before ballFound drops
constexpr double kPostureFilter = 0.25; // weight of the newest accelerometer sample
constexpr double kG = 9.81;

}  // namespace

Vec3 FieldGeometry::LandmarkPosition(int landmark) const {
  double hx = length / 2, hy = width / 2, gy = goal_width / 2;
  switch (static_cast<Landmark>(landmark)) {
    case Landmark::kF1L: return {-hx, hy, 0};
    case Landmark::kF2L: return {-hx, -hy, 0};
    case Landmark::kF1R: return {hx, hy, 0};
    case Landmark::kF2R: return {hx, -hy, 0};
    case Landmark::kG1L: return {-hx, gy, goal_height};
    case Landmark::kG2L: return {-hx, -gy, goal_height};
    case Landmark::kG1R: return {hx, gy, goal_height};
    case Landmark::kG2R: return {hx, -gy, goal_height};
  }
  return {};
}

double WorldModel::Ground(const Polar& pol, double object_height, double head_pitch_deg) const {
  // The distance along the ground does not depend on the head's tilt; near objects fall back to
  // the elevation, where the camera height's error would dominate.
  double dz = field_.camera_height - object_height;
  if (pol.distance > 1.5 * std::fabs(dz)) {
    return std::sqrt(pol.distance * pol.distance - dz * dz);
  }
  double down = FieldGeometry::kHeadDown * head_pitch_deg;
  return pol.distance * std::cos((pol.elevation - down) * kDeg);
}

bool WorldModel::Localize(const VisionPercept& v, double head_yaw_deg, SelfPose* pose) const {
  double wx[kLandmarkCount], wy[kLandmarkCount], rx[kLandmarkCount], ry[kLandmarkCount];
  int n = 0;
  double mirror = side_ == Side::kRight ? -1.0 : 1.0;  // the right team plays towards -x
  for (int k = 0; k < kLandmarkCount; ++k) {
    if (!v.landmark_seen[static_cast<std::size_t>(k)]) continue;
    Vec3 w = field_.LandmarkPosition(k);
    const Polar& pol = v.landmark[static_cast<std::size_t>(k)];
    double r = Ground(pol, w.z, 0);
    double a = (pol.azimuth + head_yaw_deg) * kDeg;
    wx[n] = mirror * w.x;
    wy[n] = mirror * w.y;
    rx[n] = r * std::cos(a);
    ry[n] = r * std::sin(a);
    ++n;
  }
  if (n < 2) return false;
  // Heading: the world direction of each landmark pair minus its direction seen from the robot,
  // averaged on the circle and weighted by the pair's baseline.
  double sx = 0, sy = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      double world = std::atan2(wy[j] - wy[i], wx[j] - wx[i]);
      double seen = std::atan2(ry[j] - ry[i], rx[j] - rx[i]);
      double weight = std::hypot(wx[j] - wx[i], wy[j] - wy[i]);
      sx += weight * std::cos(world - seen);
      sy += weight * std::sin(world - seen);
    }
  }
  if (sx == 0 && sy == 0) return false;
  double theta = std::atan2(sy, sx);
  double c = std::cos(theta), s = std::sin(theta);
  double px = 0, py = 0;
  for (int i = 0; i < n; ++i) {
    px += wx[i] - (c * rx[i] - s * ry[i]);
    py += wy[i] - (s * rx[i] + c * ry[i]);
  }
  pose->valid = true;
  pose->x = px / n;
  pose->y = py / n;
  pose->heading = Wrap180(theta / kDeg);
  pose->age = 0;
  return true;
}

void WorldModel::UpdateGame(const GameStatePercept& gs) {
  if (gs.unum != 0) game_.unum = gs.unum;
  if (gs.side != Side::kUnknown) side_ = gs.side;
  play_mode_ = gs.play_mode;
  game_.playMode = std::string(PlayModeName(gs.play_mode));
  game_.gameTime = gs.game_time;
  game_.leftSide = side_ != Side::kRight;
  game_.ownScore = game_.leftSide ? gs.score_left : gs.score_right;
  game_.opponentScore = game_.leftSide ? gs.score_right : gs.score_left;
  game_.beforeKickOff = gs.play_mode == PlayMode::kBeforeKickOff;
  game_.gameOver = gs.play_mode == PlayMode::kGameOver;
  game_.playing = !(gs.play_mode == PlayMode::kBeforeKickOff ||
                    gs.play_mode == PlayMode::kGameOver || gs.play_mode == PlayMode::kGoalLeft ||
                    gs.play_mode == PlayMode::kGoalRight || gs.play_mode == PlayMode::kUnknown);
}

void WorldModel::UpdatePosture(const Perception& p) {
  if (p.has_gyro) {
    posture_.gyroX = p.gyro.x;
    posture_.gyroY = p.gyro.y;
    posture_.gyroZ = p.gyro.z;
  }
  if (!p.has_acc) return;
  double norm = std::sqrt(p.acc.x * p.acc.x + p.acc.y * p.acc.y + p.acc.z * p.acc.z);
  if (norm < 0.5 * kG || norm > 2.0 * kG) return;  // free fall before landing, or an impact
  if (!posture_primed_) {
    posture_.accX = p.acc.x;
    posture_.accY = p.acc.y;
    posture_.accZ = p.acc.z;
    posture_primed_ = true;
  } else {
    posture_.accX += kPostureFilter * (p.acc.x - posture_.accX);
    posture_.accY += kPostureFilter * (p.acc.y - posture_.accY);
    posture_.accZ += kPostureFilter * (p.acc.z - posture_.accZ);
  }
  // Upright while gravity is mostly along the torso's z; the torso's y axis points forward, so
  // lying on the belly reads about -g on y and lying on the back about +g.
  bool fallen = posture_.accZ < 0.5 * kG;
  posture_.fallen = fallen;
  posture_.fallenFront = fallen && posture_.accY <= 0;
  posture_.fallenBack = fallen && posture_.accY > 0;
}

void WorldModel::UpdateBall(const Perception& p) {
  const VisionPercept& v = p.vision;
  double head_yaw = p.joint_deg[static_cast<int>(Joint::kHeadYaw)];
  bool seen = false;
  if (v.present) {
    SelfPose pose;
    if (Localize(v, head_yaw, &pose)) {
      self_ = pose;
      self_fixed_at_ = now_;
    }
    if (v.ball_seen) {
      double r = Ground(v.ball, kBallRadius, p.joint_deg[static_cast<int>(Joint::kHeadPitch)]);
      double a = v.ball.azimuth + head_yaw;
      ball_.relX = r * std::cos(a * kDeg);
      ball_.relY = r * std::sin(a * kDeg);
      ball_.everSeen = true;
      ball_seen_at_ = now_;
      seen = true;
    }
  }
  if (self_fixed_at_ >= 0) self_.age = now_ - self_fixed_at_;
  ball_.selfLocalized = self_.valid && self_.age < 5.0;
  if (!ball_.everSeen) return;
  double c = std::cos(self_.heading * kDeg), s = std::sin(self_.heading * kDeg);
  if (seen && self_.valid) {
    // The ball's field position is fixed at the sighting ...
    ball_.fieldX = self_.x + c * ball_.relX - s * ball_.relY;
    ball_.fieldY = self_.y + s * ball_.relX + c * ball_.relY;
    ball_field_known_ = true;
  } else if (!seen && ball_field_known_ && self_.valid) {
    // ... and between sightings the relative position follows the robot's own motion.
    double dx = ball_.fieldX - self_.x, dy = ball_.fieldY - self_.y;
    ball_.relX = c * dx + s * dy;
    ball_.relY = -s * dx + c * dy;
  }
  ball_.distance = std::hypot(ball_.relX, ball_.relY);
  ball_.horizontalAngle = Wrap180(std::atan2(ball_.relY, ball_.relX) / kDeg);
  ball_.timeSinceSeen = now_ - ball_seen_at_;
  ball_.ballFound = ball_.timeSinceSeen <= kBallLostAfter;
}

void WorldModel::UpdateTeam(const Perception& p) {
  for (const HearPercept& h : p.hear) {
    if (h.self || (!h.team.empty() && !team_name_.empty() && h.team != team_name_)) continue;
    team_.lastMessage = h.message;
    team_.lastDirection = h.direction;
    ++team_.heardCount;
    heard_at_ = now_;
    if (h.message == "mine") claimed_at_ = now_;
  }
  if (heard_at_ >= 0) team_.timeSinceHeard = now_ - heard_at_;
  if (claimed_at_ >= 0) team_.timeSinceMateClaimed = now_ - claimed_at_;
  team_.mateClaimed = claimed_at_ >= 0 && team_.timeSinceMateClaimed <= 2.0;
}

void WorldModel::Update(const Perception& p) {
  ++cycles_;
  if (p.has_time) now_ = p.now;
  if (p.game_state.present) UpdateGame(p.game_state);
  for (int j = 0; j < kJointCount; ++j) {
    if (p.joint_seen[static_cast<std::size_t>(j)]) {
      joints_[static_cast<std::size_t>(j)] = p.joint_deg[static_cast<std::size_t>(j)];
    }
  }
  left_contact_ = p.left_foot.contact;
  right_contact_ = p.right_foot.contact;
  UpdatePosture(p);
  UpdateBall(p);
  UpdateTeam(p);
}

}  // namespace kse::simspark
