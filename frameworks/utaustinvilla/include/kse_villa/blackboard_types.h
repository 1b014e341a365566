// Blackboard types of the utaustinvilla profile: thesis-style percepts read from the base code's world model, and the skill request.
#pragma once

#include "worldmodel/worldmodel.h"  // the base code: WorldModel, VecPosition, SkillType, PM_*, KICK_*

namespace kse::villa {

/// The ball from the world model (metres, degrees positive to the left, seconds).
struct BallPercept {
  bool ballFound = false;      // seen within the last 2 s (the head pans)
  bool everSeen = false;
  double distance = 0;
  double horizontalAngle = 0;  // bearing from the torso's heading
  double relX = 0;             // torso frame: x ahead, y to the left
  double relY = 0;
  double fieldX = 0;           // field frame: own goal at negative x
  double fieldY = 0;
  double timeSinceSeen = 1e9;
  bool selfLocalized = false;  // the field position is trustworthy
};

/// The referee's view; playMode is the base code's PM_* number.
struct GameInfo {
  int playMode = PM_BEFORE_KICK_OFF;
  double gameTime = 0;
  double time = 0;
  int ownScore = 0;
  int opponentScore = 0;
  int unum = 0;
  bool leftSide = true;
  bool beforeKickOff = true;
  bool playing = false;  // the ball may be played (not NaoBehavior::improperPlayMode())
  bool gameOver = false;
};

/// Posture: the world model's fallen flag.
struct InertialSensor {
  bool fallen = false;
};

/// Own pose from the particle filter (metres, degrees).
struct SelfPose {
  bool valid = false;
  double x = 0;
  double y = 0;
  double heading = 0;
};

/// The team mates the world model knows (seen or heard through the base code's say messages).
struct TeamState {
  bool mateClaimed = false;       // a known team mate is nearer the ball than this player
  int matesKnown = 0;
  double mateDistanceToBall = 1e9;  // the nearest team mate's distance to the ball
};

/// What selectSkill() does from now on: set by the activities and functions, executed every call.
struct SkillRequest {
  enum class Kind { kSkill, kWalk, kGoToTarget, kGoToTargetRelative, kKickBall, kSearchBall, kTurnToBall,
                    kTurnToBallOrKick, kWalkToBall, kKickBallToGoal, kSupportBall, kGuardGoal };
  Kind kind = Kind::kSkill;
  SkillType skill = SKILL_STAND;
  VecPosition target;
  double direction = 0;  // degrees
  double rotation = 0;   // degrees
  double speed = 1;      // fraction of the walk's top speed; kSupportBall: the distance
  int kickType = KICK_FORWARD;

  static SkillRequest Skill(SkillType s) {
    SkillRequest r;
    r.skill = s;
    return r;
  }
  static SkillRequest Stand() { return Skill(SKILL_STAND); }
  static SkillRequest Walk(double direction, double rotation, double speed) {
    SkillRequest r = Of(Kind::kWalk);
    r.direction = direction;
    r.rotation = rotation;
    r.speed = speed;
    return r;
  }
  static SkillRequest GoToTarget(const VecPosition& target) {
    SkillRequest r = Of(Kind::kGoToTarget);
    r.target = target;
    return r;
  }
  static SkillRequest GoToTargetRelative(const VecPosition& target, double rotation) {
    SkillRequest r = Of(Kind::kGoToTargetRelative);
    r.target = target;
    r.rotation = rotation;
    return r;
  }
  static SkillRequest KickBall(int kick_type, const VecPosition& target) {
    SkillRequest r = Of(Kind::kKickBall);
    r.kickType = kick_type;
    r.target = target;
    return r;
  }
  static SkillRequest KickBallToGoal(int kick_type) {
    SkillRequest r = Of(Kind::kKickBallToGoal);
    r.kickType = kick_type;
    return r;
  }
  static SkillRequest SupportBall(double distance) {
    SkillRequest r = Of(Kind::kSupportBall);
    r.speed = distance;
    return r;
  }
  /// The same arguments with another kind.
  SkillRequest As(Kind k) const {
    SkillRequest r = *this;
    r.kind = k;
    return r;
  }
  static SkillRequest Of(Kind kind) {
    SkillRequest r;
    r.kind = kind;
    return r;
  }
};

}  // namespace kse::villa
