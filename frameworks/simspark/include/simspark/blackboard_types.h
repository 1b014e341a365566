// The types a generated behavior sees on its blackboard (profile instances) and writes as output.
// Members are camelCase on purpose: they are the model-facing vocabulary of the thesis profile
// (theBallPercept.ballFound, horizontalAngle), which .kse.yaml expressions spell.
#pragma once

#include <atomic>
#include <string>

namespace kse::simspark {

/// theBallPercept: where the ball is, from the world model.
struct BallPercept {
  bool ballFound = false;        // seen within the last second
  bool everSeen = false;
  double distance = 0;           // metres on the ground, from the torso
  double horizontalAngle = 0;    // degrees, positive to the left of the torso's heading
  double relX = 0, relY = 0;     // metres, torso frame (x ahead, y left)
  double fieldX = 0, fieldY = 0; // metres, own goal at negative x (valid when selfLocalized)
  double timeSinceSeen = 1e9;    // seconds of server time
  bool selfLocalized = false;
};

/// gameState (SimsparkGameInfo in the thesis): the referee's view.
struct GameInfo {
  std::string playMode = "unknown";  // the server's spelling: BeforeKickOff, PlayOn, ...
  double gameTime = 0;
  int ownScore = 0, opponentScore = 0;
  int unum = 0;
  bool leftSide = true;
  bool beforeKickOff = true;
  bool playing = false;   // any mode in which the ball may be played
  bool gameOver = false;
};

/// myInertialSens: posture from the accelerometer and gyro.
struct InertialSensor {
  bool fallen = false;
  bool fallenFront = false;  // lying on the belly
  bool fallenBack = false;
  double accX = 0, accY = 0, accZ = 0;  // low-pass filtered, m/s^2, torso frame
  double gyroX = 0, gyroY = 0, gyroZ = 0;
};

/// selfPose: own position and heading on the field, own goal at negative x.
struct SelfPose {
  bool valid = false;
  double x = 0, y = 0;
  double heading = 0;   // degrees, 0 = towards the opponent goal, counter-clockwise
  double age = 1e9;     // seconds since the last fix from landmarks
};

/// teamState: what the team mates said lately (through say/hear).
struct TeamState {
  std::string lastMessage;        // the last text heard from a team mate
  double lastDirection = 0;       // degrees, where it came from
  double timeSinceHeard = 1e9;    // seconds since any team mate spoke
  double timeSinceMateClaimed = 1e9;  // seconds since a team mate said "mine"
  bool mateClaimed = false;       // a team mate said "mine" within the last two seconds
  int heardCount = 0;             // messages heard from team mates so far
};

/// theMotionRequest: the output. The motion engine executes the last request every cycle.
struct MotionRequest {
  enum Motion : int {
    kStand = 0,
    kWalk,        // forward in [-1, 1] of full speed, turn in [-1, 1] (positive: left)
    kTurn,        // in place; turn > 0 left, < 0 right
    kWalkTo,      // a target relative to where the robot was when requested
    kWalkToBall,  // follows the ball percept every cycle
    kTurnToBall,  // turns in place until the ball is ahead
    kSearchBall,  // turns in place (left) until the ball is seen
    kWalkToField, // walks to (targetX, targetY) on the field (needs selfPose)
    kSupportBall, // keeps `forward` metres behind the ball, on the own goal's side
    kGuardGoal,   // stands before the own goal, between its centre and the ball
    kGetUp,       // from the front or the back, whichever the posture says
    kBeam,        // place the robot (only before kick-off)
  };
  Motion motion = kStand;
  double forward = 0, turn = 0;
  double targetX = 0, targetY = 0;
  double beamX = 0, beamY = 0, beamDeg = 0;
  std::string say;  // sent through the say effector when the request is made (when not empty)
  double sayPeriod = 0;  // > 0: said again every sayPeriod seconds while the request stands
  int serial = 0;   // bumped by the helpers below, so a repeated request restarts WalkTo

  static MotionRequest Stand() { return Make(kStand); }
  static MotionRequest Walk(double forward, double turn) {
    MotionRequest r = Make(kWalk);
    r.forward = forward;
    r.turn = turn;
    return r;
  }
  static MotionRequest Turn(double direction) {
    MotionRequest r = Make(kTurn);
    r.turn = direction;
    return r;
  }
  static MotionRequest WalkTo(double x, double y) {
    MotionRequest r = Make(kWalkTo);
    r.targetX = x;
    r.targetY = y;
    return r;
  }
  static MotionRequest WalkToBall() { return Make(kWalkToBall); }
  static MotionRequest TurnToBall() { return Make(kTurnToBall); }
  static MotionRequest SearchBall() { return Make(kSearchBall); }
  static MotionRequest WalkToField(double x, double y) {
    MotionRequest r = Make(kWalkToField);
    r.targetX = x;
    r.targetY = y;
    return r;
  }
  static MotionRequest SupportBall(double behind) {
    MotionRequest r = Make(kSupportBall);
    r.forward = behind;
    return r;
  }
  static MotionRequest GuardGoal() { return Make(kGuardGoal); }
  /// This request, announcing `text` to the team every `period` seconds.
  MotionRequest Saying(const std::string& text, double period) const {
    MotionRequest r = *this;
    r.say = text;
    r.sayPeriod = period;
    return r;
  }
  static MotionRequest GetUp() { return Make(kGetUp); }
  static MotionRequest Beam(double x, double y, double deg) {
    MotionRequest r = Make(kBeam);
    r.beamX = x;
    r.beamY = y;
    r.beamDeg = deg;
    return r;
  }

 private:
  static MotionRequest Make(Motion m) {
    static std::atomic<int> serial_counter{0};
    MotionRequest r;
    r.motion = m;
    r.serial = ++serial_counter;
    return r;
  }
};

}  // namespace kse::simspark
