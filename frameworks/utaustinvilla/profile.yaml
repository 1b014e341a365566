# The UT Austin Villa profile: a behavior becomes a NaoBehavior of the UT Austin Villa RoboCup 3D base
# code (docs/frameworks/utaustinvilla.md). The generated subclass overrides selectSkill(), which the
# base code calls once per server cycle while the robot stands and the ball may be played: it copies
# the world model into the blackboard, steps the statechart once and executes theSkillRequest, the
# output the activities and functions set, with the base code's own goToTarget, goToTargetRelative,
# getWalk and kickBall. Getting up and the beam at kick-off stay with the base code.
# Names and signatures below follow the base code's public headers (behaviors/naobehavior.h,
# worldmodel/worldmodel.h, math/vecposition.h, headers/headers.h); its sources are not part of kse.
name: utaustinvilla
description: a NaoBehavior for the UT Austin Villa RoboCup 3D base code (selectSkill() steps the statechart)

includes:
  - "kse_villa/blackboard_types.h"

types:
  # The base code's own types.
  WorldModel:
    doc: "the base code's world model (worldmodel/worldmodel.h); read it through the functions below"
  VecPosition:
    doc: "the base code's 3-D vector (math/vecposition.h), field frame with the own goal at negative x; read it with getX/getY/getDistanceTo"
  SkillType:
    doc: "the base code's skill enum (headers/headers.h): SKILL_WALK_OMNI, SKILL_STAND, SKILL_KICK_LEFT_LEG, ..."
  # The thesis-style percepts (the same names as the simspark profile), filled from the world model.
  BallPercept:
    cpp: kse::villa::BallPercept
    members:
      ballFound: bool
      everSeen: bool
      distance: double
      horizontalAngle: double
      relX: double
      relY: double
      fieldX: double
      fieldY: double
      timeSinceSeen: double
      selfLocalized: bool
    doc: "the ball (metres, degrees positive to the left, seconds); ballFound: seen within 2 s (the head pans)"
  GameInfo:
    cpp: kse::villa::GameInfo
    members:
      playMode: int
      gameTime: double
      time: double
      ownScore: int
      opponentScore: int
      unum: int
      leftSide: bool
      beforeKickOff: bool
      playing: bool
      gameOver: bool
    doc: "the referee's view; playMode is the base code's PM_* number; playing: the ball may be played"
  InertialSensor:
    cpp: kse::villa::InertialSensor
    members:
      fallen: bool
    doc: the world model's fallen flag
  SelfPose:
    cpp: kse::villa::SelfPose
    members:
      valid: bool
      x: double
      y: double
      heading: double
    doc: own position (metres) and heading (degrees) from the particle filter
  TeamState:
    cpp: kse::villa::TeamState
    members:
      mateClaimed: bool
      matesKnown: int
      mateDistanceToBall: double
    doc: "the team mates the world model knows; mateClaimed: one of them is nearer the ball (by 0.2 m)"
  SkillRequest:
    cpp: kse::villa::SkillRequest
    doc: what selectSkill() returns from now on (set by the activities and functions)

instances:
  worldModel:
    type: WorldModel
    storage: reference
    doc: "the base code's world model (NaoBehavior::worldModel)"
  me:
    type: VecPosition
    doc: "own position (NaoBehavior::me), written by the glue before every step"
  ball:
    type: VecPosition
    doc: "the ball's position (NaoBehavior::ball), written by the glue before every step"
  theBallPercept:
    type: BallPercept
    doc: the ball, written by the glue before every step
  gameState:
    type: GameInfo
    doc: the game state, written by the glue before every step
  theInertialSensor:
    type: InertialSensor
    doc: fallen or upright, written by the glue before every step
  selfPose:
    type: SelfPose
    doc: own position on the field, written by the glue before every step
  teamState:
    type: TeamState
    doc: the team mates, written by the glue before every step
  theSkillRequest:
    type: SkillRequest
    access: write
    doc: the output, executed by selectSkill() after every step

constants:
  PM_BEFORE_KICK_OFF: {type: int}
  PM_KICK_OFF_LEFT: {type: int}
  PM_KICK_OFF_RIGHT: {type: int}
  PM_PLAY_ON: {type: int}
  PM_GOAL_LEFT: {type: int}
  PM_GOAL_RIGHT: {type: int}
  PM_GAME_OVER: {type: int}
  SIDE_LEFT: {type: int}
  SIDE_RIGHT: {type: int}
  KICK_DRIBBLE: {type: int}
  KICK_FORWARD: {type: int}
  KICK_IK: {type: int}
  HALF_FIELD_X: {type: double}
  HALF_FIELD_Y: {type: double}
  SKILL_WALK_OMNI: {type: SkillType}
  SKILL_STAND: {type: SkillType}
  SKILL_KICK_LEFT_LEG: {type: SkillType}
  SKILL_KICK_RIGHT_LEG: {type: SkillType}
  SKILL_KICK_IK_0_LEFT_LEG: {type: SkillType}
  SKILL_KICK_IK_0_RIGHT_LEG: {type: SkillType}

functions:
  # WorldModel's getters (worldmodel/worldmodel.h).
  getPlayMode: {returns: int, cpp: "bb.worldModel.getPlayMode()", doc: "the play mode, a PM_* number"}
  getTime: {returns: double, cpp: "bb.worldModel.getTime()", doc: "the server's time (s)"}
  getGameTime: {returns: double, cpp: "bb.worldModel.getGameTime()", doc: "the game time (s, 0 at kick-off)"}
  getUNum: {returns: int, cpp: "bb.worldModel.getUNum()", doc: "own uniform number"}
  getSide: {returns: int, cpp: "bb.worldModel.getSide()", doc: "SIDE_LEFT or SIDE_RIGHT"}
  isFallen: {returns: bool, cpp: "bb.worldModel.isFallen()", doc: "lying on the ground"}
  isLocalized: {returns: bool, cpp: "bb.worldModel.isLocalized()", doc: "the field position is trustworthy"}
  getMyAngDeg: {returns: double, cpp: "bb.worldModel.getMyAngDeg()", doc: "own heading (degrees)"}
  getLastBallSightingTime: {returns: double, cpp: "bb.worldModel.getLastBallSightingTime()", doc: "when the ball was last seen (server time)"}
  getScoreLeft: {returns: int, cpp: "bb.worldModel.getScoreLeft()"}
  getScoreRight: {returns: int, cpp: "bb.worldModel.getScoreRight()"}
  getMyPosition: {returns: VecPosition, cpp: "bb.worldModel.getMyPosition()", doc: "own position"}
  getBall: {returns: VecPosition, cpp: "bb.worldModel.getBall()", doc: "the ball's position"}
  getTeammate: {returns: VecPosition, params: [int], cpp: "bb.worldModel.getTeammate(WO_TEAMMATE1 + ($0) - 1)", doc: "team mate N's position (N = its uniform number)"}
  getTeammateLastHeardTime: {returns: double, params: [int], cpp: "bb.worldModel.getTeammateLastHeardTime(($0) - 1)", doc: "when team mate N was last heard (server time)"}
  g2l: {returns: VecPosition, params: [VecPosition], cpp: "bb.worldModel.g2l($0)", doc: "field frame to the torso's frame"}
  l2g: {returns: VecPosition, params: [VecPosition], cpp: "bb.worldModel.l2g($0)", doc: "the torso's frame to the field frame"}
  # VecPosition (math/vecposition.h): the constructor and the getters, with the vector as the first argument.
  VecPosition: {returns: VecPosition, params: [double, double], cpp: "VecPosition($0, $1, 0)", doc: "the point (x, y) on the ground"}
  getX: {returns: double, params: [VecPosition], cpp: "VecPosition($0).getX()"}
  getY: {returns: double, params: [VecPosition], cpp: "VecPosition($0).getY()"}
  getDistanceTo: {returns: double, params: [VecPosition, VecPosition], cpp: "VecPosition($0).getDistanceTo($1)", doc: "getDistanceTo(a, b) is a.getDistanceTo(b)"}
  getMagnitude: {returns: double, params: [VecPosition], cpp: "VecPosition($0).getMagnitude()"}
  getTheta: {returns: double, params: [VecPosition], cpp: "VecPosition($0).getTheta()", doc: "the direction in degrees"}
  # NaoBehavior's skill helpers (behaviors/naobehavior.h) as actions: selectSkill() calls the helper
  # with these arguments every cycle until another request replaces it.
  setSkill: {params: [SkillType], cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Skill($0)", doc: "return this skill (SKILL_STAND, a kick skill)"}
  getWalk: {params: [double, double, double], cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Walk($0, $1, $2)", doc: "getWalk(direction, rotation, speed): walk in a direction (degrees, relative) while turning"}
  goToTarget: {params: [VecPosition], cpp: "bb.theSkillRequest = kse::villa::SkillRequest::GoToTarget($0)", doc: "walk to a field position"}
  goToTargetRelative: {params: [VecPosition, double], cpp: "bb.theSkillRequest = kse::villa::SkillRequest::GoToTargetRelative($0, $1)", doc: "walk toward a point in the torso's frame, turning by the angle (degrees)"}
  kickBall: {params: [int, VecPosition], cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBall($0, $1)", doc: "kickBall(KICK_DRIBBLE|KICK_FORWARD|KICK_IK, target): approach the ball and kick or dribble it toward the target"}

activities:
  # Skills by what they do; the ball-following ones are recomputed every cycle.
  Stand:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Stand();"
    doc: SKILL_STAND
  SearchBall:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Of(kse::villa::SkillRequest::Kind::kSearchBall);"
    doc: "turn in place, counter-clockwise: goToTargetRelative(VecPosition(), 45)"
  TurnToBall:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Of(kse::villa::SkillRequest::Kind::kTurnToBall);"
    doc: "turn in place to face the ball: goToTargetRelative(VecPosition(), bearing)"
  WalkToBall:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Of(kse::villa::SkillRequest::Kind::kWalkToBall);"
    doc: "goToTarget(ball)"
  KickToGoal:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBallToGoal(KICK_FORWARD);"
    doc: "kickBall(KICK_FORWARD, opponent goal centre): approach the ball and kick it"
  DribbleToGoal:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBallToGoal(KICK_DRIBBLE);"
    doc: "kickBall(KICK_DRIBBLE, opponent goal centre)"
  IKKickToGoal:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBallToGoal(KICK_IK);"
    doc: "kickBall(KICK_IK, opponent goal centre): the inverse-kinematics kick"
  ClaimBall:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBallToGoal(KICK_FORWARD);"
    doc: "go for the ball and kick it toward the opponent goal (team mates see this player nearest the ball)"
  SupportBall:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::SupportBall(2.0);"
    doc: keep 2 m behind the ball, on the own goal's side, facing it
  GuardGoal:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Of(kse::villa::SkillRequest::Kind::kGuardGoal);"
    doc: stand 1 m before the own goal, between its centre and the ball
  Hold:
    cpp: "// keeps theSkillRequest: the entering transition's action (goToTarget, kickBall, ...) set it"
    doc: "keep executing the request the entering transition's action set (kickBall, goToTarget, getWalk, setSkill)"
  GetUp:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Stand();"
    doc: "stand; the base code gets up by itself before selectSkill() is called again"
  # The thesis's LogicalAgent states, bound by name.
  Init:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Stand();"
    doc: "LogicalAgent: stand while the game has not started"
  NoPlay:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Stand();"
    doc: "LogicalAgent: stand while the ball may not be played"
  StandUp:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Stand();"
    doc: "LogicalAgent: stand (the base code gets up by itself)"
  ScanBall:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::Of(kse::villa::SkillRequest::Kind::kSearchBall);"
    doc: "LogicalAgent: look for the ball by turning in place"
  Turn:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBallToGoal(KICK_FORWARD).As(kse::villa::SkillRequest::Kind::kTurnToBallOrKick);"
    doc: "LogicalAgent: turn towards the ball; within 1 m keep kickBall(KICK_FORWARD, ...) going, whose positioning turns the robot itself"
  Walk:
    cpp: "bb.theSkillRequest = kse::villa::SkillRequest::KickBallToGoal(KICK_FORWARD);"
    doc: "LogicalAgent: walk to the ball and kick it toward the opponent goal (kickBall(KICK_FORWARD, ...))"

glue:
  entry: "NaoBehavior* <model>::NewVillaBehavior(teamName, uNum, namedParams, rsg) in villa_agent.h, called from main.cc"
  files:
    villa_agent.h: |
      // The factory the base code's main.cc calls for behavior $model$ (generated by kse from the utaustinvilla profile).
      // Include it in main.cc and add one branch to its behavior selection (docs/frameworks/utaustinvilla.md).
      #pragma once

      #include <map>
      #include <string>

      class NaoBehavior;

      namespace $namespace$ {

      /// A NaoBehavior whose selectSkill() steps $model$'s statechart once per call; the caller owns it.
      NaoBehavior* NewVillaBehavior(const std::string& teamName, int uNum,
                                    const std::map<std::string, std::string>& namedParams, const std::string& rsg);

      }  // namespace $namespace$
    villa_agent.cc: |
      // Plugs behavior $model$ into the UT Austin Villa base code (generated by kse from the utaustinvilla profile).
      // The base code calls selectSkill() once per cycle while the robot stands and the ball may be played:
      // the world model goes into the blackboard, the statechart steps once, theSkillRequest becomes the skill.
      // P(sender, receiver, content) messages travel over say/hear: the behavior joins a MessageHub with its
      // uniform number as its role; the team mates' messages heard this cycle are posted before the step, and
      // what it sends goes to the base class's TeamSay after it (said in the base code's say slot).
      #include "villa_agent.h"

      #include "$behavior_header$"
      #include "kse/runtime/message_hub.h"
      #include "kse_villa/statechart_nao_behavior.h"

      namespace $namespace$ {
      namespace {

      class VillaBehavior final : public kse::villa::StatechartNaoBehavior {
       public:
        VillaBehavior(const std::string& team, int unum, const std::map<std::string, std::string>& params,
                      const std::string& rsg_file)
            : StatechartNaoBehavior(team, unum, params, rsg_file), behavior_(*worldModel, clock()) {
          hub_.Join(behavior_.machine(), static_cast<kse::rt::RoleId>(unum));
          hub_.SetRemote(&teamSay());
        }
        ~VillaBehavior() override { hub_.SetRemote(nullptr); }

       protected:
        SkillType selectSkill() override {
          $blackboard$& bb = behavior_.blackboard();
          Sense(bb);
          if (behavior_.getStatechartIsRunning()) {
            teamSay().ReceiveInto(hub_);
            behavior_.Step();
          } else if (!started_) {
            started_ = true;
            behavior_.Start();
          }
          // Messages the step sent: to this process's members (none but the behavior), then to TeamSay.
          hub_.Deliver();
          const SkillType chosen = Execute(bb.theSkillRequest);
          Trace(behavior_.ConfigurationText(), chosen);
          return chosen;
        }

        void beam(double& beamX, double& beamY, double& beamAngle) override {
          if (!BeamFromParams(beamX, beamY, beamAngle)) NaoBehavior::beam(beamX, beamY, beamAngle);
        }

       private:
        kse::rt::MessageHub hub_;  // declared before the behavior: destroyed after it
        $behavior$ behavior_;
        bool started_ = false;
      };

      }  // namespace

      NaoBehavior* NewVillaBehavior(const std::string& team, int unum,
                                    const std::map<std::string, std::string>& params, const std::string& rsg_file) {
        return new VillaBehavior(team, unum, params, rsg_file);
      }

      }  // namespace $namespace$

build:
  include_dirs: [include]

naming:
  reserved: [VillaBehavior, NewVillaBehavior, NaoBehavior, StatechartNaoBehavior]
