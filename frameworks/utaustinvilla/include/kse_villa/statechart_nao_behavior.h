// The base class of generated utaustinvilla behaviors: a NaoBehavior that fills the blackboard from the world model and executes skill requests.
// Header-only on purpose: every generated behavior library compiles it, so two behaviors can share one agent binary.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "behaviors/naobehavior.h"  // the base code
#include "kse/runtime/clock.h"
#include "kse_villa/blackboard_types.h"
#include "kse_villa/team_say.h"

namespace kse::villa {

// The thesis's model variables, fed when the model declares them (and ignored when not):
// Feed_x(bb, v, 0) assigns bb.x = v if the blackboard has a member x that takes v.
#define KSE_VILLA_FEED(name)                                                               \
  template <typename B, typename V>                                                        \
  auto Feed_##name(B& bb, const V& v, int) -> decltype(void(bb.name = v)) { bb.name = v; } \
  template <typename B, typename V>                                                        \
  void Feed_##name(B&, const V&, long) {}
KSE_VILLA_FEED(ballFound)
KSE_VILLA_FEED(horizontalAngle)
KSE_VILLA_FEED(fallen)
KSE_VILLA_FEED(playing)
KSE_VILLA_FEED(gameOver)
KSE_VILLA_FEED(myInertialSens)
#undef KSE_VILLA_FEED

/// NaoBehavior plus what every generated behavior needs; the generated subclass overrides selectSkill() and beam().
class StatechartNaoBehavior : public NaoBehavior {
 public:
  StatechartNaoBehavior(const std::string& team, int unum, const std::map<std::string, std::string>& params,
                        const std::string& rsg_file)
      : NaoBehavior(team, unum, params, rsg_file), team_(team), trace_(std::getenv("KSE_VILLA_TRACE") != nullptr) {}

  /// One server cycle: the team mates' kse messages out of the hear perceptions, the base code's Think()
  /// (selectSkill() included), the say command for what the behavior sent, then fall counting
  /// (selectSkill() is not called while fallen).
  std::string Think(const std::string& message) override {
    say_.Hear(message, team_);
    std::string action = say_.Say(NaoBehavior::Think(message), worldModel->getTime(), worldModel->getUNum(), NUM_AGENTS);
    const bool fallen = worldModel->isFallen();
    if (fallen && !was_fallen_) {
      ++falls_;
      if (trace_) std::fprintf(stderr, "kse-villa fall %d t=%.2f gt=%.2f\n", falls_, worldModel->getTime(), worldModel->getGameTime());
    }
    was_fallen_ = fallen;
    const int mode = worldModel->getPlayMode();
    if (trace_ && mode != traced_mode_) {
      std::fprintf(stderr, "kse-villa pm %d->%d t=%.2f gt=%.2f ball=%.2f,%.2f\n", traced_mode_, mode, worldModel->getTime(),
                   worldModel->getGameTime(), worldModel->getBall().getX(), worldModel->getBall().getY());
    }
    traced_mode_ = mode;
    return action;
  }

  /// The say/hear bridge: the generated glue makes it the remote of the behavior's MessageHub.
  TeamSay& teamSay() { return say_; }
  const TeamSay& teamSay() const { return say_; }

 protected:
  /// The behavior's timers run on the server's simulated clock.
  kse::rt::Clock* clock() { return &clock_; }

  /// Copies the world model into the blackboard's instances (and the thesis variables a model declares).
  template <typename B>
  void Sense(B& bb) {
    const double now = worldModel->getTime();
    clock_.Set(static_cast<std::int64_t>(now * 1000.0 + 0.5));
    bb.me = me;
    bb.ball = ball;

    BallPercept& b = bb.theBallPercept;
    b.timeSinceSeen = now - worldModel->getLastBallSightingTime();
    b.everSeen = worldModel->getLastBallSightingTime() > 0;
    // The base code pans the head: the ball leaves the view for about a second at a time.
    b.ballFound = b.everSeen && b.timeSinceSeen < 2.0;
    getTargetDistanceAndAngle(ball, b.distance, b.horizontalAngle);
    const VecPosition rel = worldModel->g2l(ball);
    b.relX = rel.getX();
    b.relY = rel.getY();
    b.fieldX = ball.getX();
    b.fieldY = ball.getY();
    b.selfLocalized = worldModel->isLocalized();

    GameInfo& g = bb.gameState;
    g.playMode = worldModel->getPlayMode();
    g.gameTime = worldModel->getGameTime();
    g.time = now;
    g.unum = worldModel->getUNum();
    g.leftSide = worldModel->getSide() == SIDE_LEFT;
    g.ownScore = g.leftSide ? worldModel->getScoreLeft() : worldModel->getScoreRight();
    g.opponentScore = g.leftSide ? worldModel->getScoreRight() : worldModel->getScoreLeft();
    g.beforeKickOff = g.playMode == PM_BEFORE_KICK_OFF;
    g.gameOver = g.playMode == PM_GAME_OVER;
    g.playing = !improperPlayMode();

    bb.theInertialSensor.fallen = worldModel->isFallen();
    bb.selfPose.valid = worldModel->isLocalized();
    bb.selfPose.x = me.getX();
    bb.selfPose.y = me.getY();
    bb.selfPose.heading = worldModel->getMyAngDeg();
    bb.teamState = Team(b.distance);

    Feed_ballFound(bb, b.ballFound, 0);
    // The thesis measured the bearing in radians (`horizontalAngle<0.1`).
    Feed_horizontalAngle(bb, b.horizontalAngle * 3.14159265358979323846 / 180.0, 0);
    Feed_fallen(bb, bb.theInertialSensor.fallen, 0);
    Feed_playing(bb, g.playing, 0);
    Feed_gameOver(bb, g.gameOver, 0);
    Feed_myInertialSens(bb, bb.theInertialSensor, 0);
  }

  /// The skill for this cycle; requests that follow the ball are recomputed every call.
  SkillType Execute(const SkillRequest& r) {
    using K = SkillRequest::Kind;
    switch (r.kind) {
      case K::kSkill: return r.skill;
      case K::kWalk: return getWalk(r.direction, r.rotation, r.speed);
      case K::kGoToTarget: return goToTarget(r.target);
      case K::kGoToTargetRelative: return goToTargetRelative(r.target, r.rotation);
      case K::kKickBall: return kickBall(r.kickType, r.target);
      case K::kSearchBall: return goToTargetRelative(VecPosition(0, 0, 0), 45);
      case K::kTurnToBall: return TurnTo(ball);
      // Within 1 m kickBall() positions and turns the robot itself; turning in place there undoes it.
      case K::kTurnToBallOrKick:
        return VecPosition(me).getDistanceTo(ball) <= 1.0 ? kickBall(r.kickType, VecPosition(HALF_FIELD_X, 0, 0)) : TurnTo(ball);
      case K::kWalkToBall: return goToTarget(ball);
      case K::kKickBallToGoal: return kickBall(r.kickType, VecPosition(HALF_FIELD_X, 0, 0));
      case K::kSupportBall: return HoldAndFaceBall(Toward(ball, VecPosition(-HALF_FIELD_X, 0, 0), r.speed));
      case K::kGuardGoal: return HoldAndFaceBall(Toward(VecPosition(-HALF_FIELD_X, 0, 0), ball, 1.0));
    }
    return SKILL_STAND;
  }

  /// beam() from the params files' kse_beam_x, kse_beam_y, kse_beam_angle; false when they are absent.
  bool BeamFromParams(double& x, double& y, double& angle) const {
    const auto px = namedParams.find("kse_beam_x");
    const auto py = namedParams.find("kse_beam_y");
    if (px == namedParams.end() || py == namedParams.end()) return false;
    const auto pa = namedParams.find("kse_beam_angle");
    x = std::atof(px->second.c_str());
    y = std::atof(py->second.c_str());
    angle = pa == namedParams.end() ? 0.0 : std::atof(pa->second.c_str());
    return true;
  }

  /// With KSE_VILLA_TRACE set: one stderr line per selectSkill() call.
  void Trace(const std::string& configuration, SkillType chosen) const {
    if (!trace_) return;
    std::fprintf(stderr, "kse-villa t=%.2f gt=%.2f pm=%d me=%.2f,%.2f ball=%.2f,%.2f seen=%.2f skill=%d falls=%d [%s]\n",
                 worldModel->getTime(), worldModel->getGameTime(), worldModel->getPlayMode(), me.getX(), me.getY(),
                 ball.getX(), ball.getY(), worldModel->getTime() - worldModel->getLastBallSightingTime(),
                 static_cast<int>(chosen), falls_, configuration.c_str());
  }

  int falls() const { return falls_; }

 private:
  /// The point `distance` metres from `from` toward `to`.
  static VecPosition Toward(const VecPosition& from, const VecPosition& to, double distance) {
    VecPosition d = to - from;
    d.setZ(0);
    if (d.getMagnitude() < 1e-6) return from;
    return from + d.normalize() * distance;
  }

  SkillType TurnTo(const VecPosition& target) {
    double distance = 0;
    double angle = 0;
    getTargetDistanceAndAngle(target, distance, angle);
    return goToTargetRelative(VecPosition(0, 0, 0), angle);
  }

  SkillType HoldAndFaceBall(const VecPosition& spot) {
    VecPosition here = me;
    if (here.getDistanceTo(spot) > 0.3) return goToTarget(spot);
    return TurnTo(ball);
  }

  TeamState Team(double my_distance) {
    TeamState t;
    for (int i = WO_TEAMMATE1; i < WO_TEAMMATE1 + NUM_AGENTS; ++i) {
      if (i - WO_TEAMMATE1 + 1 == worldModel->getUNum()) continue;
      WorldObject* mate = worldModel->getWorldObject(i);
      if (!mate->validPosition) continue;
      VecPosition at = mate->pos;
      at.setZ(0);
      ++t.matesKnown;
      const double d = at.getDistanceTo(ball);
      if (d < t.mateDistanceToBall) t.mateDistanceToBall = d;
    }
    t.mateClaimed = t.mateDistanceToBall + 0.2 < my_distance;
    return t;
  }

  kse::rt::ManualClock clock_;
  std::string team_;
  TeamSay say_;  // outlives the glue's hub (a base is destroyed after the derived class's members)
  bool trace_ = false;
  bool was_fallen_ = false;
  int falls_ = 0;
  int traced_mode_ = -1;
};

}  // namespace kse::villa
