# The SimSpark profile: a behavior becomes a RoboCup 3D agent for rcssserver3d (docs/frameworks/simspark.md).
# The perceptors and the world model are read-only blackboard instances, as in the thesis profile
# (theBallPercept, gameState, ...); the skills are base activities that set theMotionRequest, the
# output the framework's motion engine executes every 20 ms cycle; the glue is the host's behavior.
name: simspark
description: a RoboCup 3D soccer agent for rcssserver3d (SimSpark), with kse's own agent framework

includes:
  - "simspark/blackboard_types.h"

types:
  BallPercept:
    cpp: kse::simspark::BallPercept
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
    doc: the ball from the world model (metres, degrees positive to the left, seconds)
  GameInfo:
    cpp: kse::simspark::GameInfo
    members:
      playMode: string
      gameTime: double
      ownScore: int
      opponentScore: int
      unum: int
      leftSide: bool
      beforeKickOff: bool
      playing: bool
      gameOver: bool
    doc: the referee's view (SimsparkGameInfo in the thesis); playMode as the server spells it
  InertialSensor:
    cpp: kse::simspark::InertialSensor
    members:
      fallen: bool
      fallenFront: bool
      fallenBack: bool
      accX: double
      accY: double
      accZ: double
      gyroX: double
      gyroY: double
      gyroZ: double
    doc: posture from the torso's accelerometer and gyro
  SelfPose:
    cpp: kse::simspark::SelfPose
    members:
      valid: bool
      x: double
      y: double
      heading: double
      age: double
    doc: own position (metres, own goal at negative x) and heading (degrees) from the seen landmarks
  TeamState:
    cpp: kse::simspark::TeamState
    members:
      lastMessage: string
      lastDirection: double
      timeSinceHeard: double
      timeSinceMateClaimed: double
      mateClaimed: bool
      heardCount: int
    doc: what the team mates said lately; "mine" claims the ball for two seconds
  MotionRequest:
    cpp: kse::simspark::MotionRequest
    members:
      forward: double
      turn: double
      targetX: double
      targetY: double
      say: string
    doc: what the motion engine does from now on (set by the skill activities)

instances:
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
    doc: the team mates' messages, written by the glue before every step
  theMotionRequest:
    type: MotionRequest
    access: write
    doc: the output, read by the glue after every step

functions:
  say:
    params: [string]
    cpp: "bb.theMotionRequest.say = $0"
    doc: "say a message to the other players (at most 20 printable characters, no spaces or parentheses)"

events:
  mine: {doc: "a team mate said \"mine\": it goes for the ball (posted for every team mate message, by its text)"}
  help: {doc: "a team mate said \"help\""}

activities:
  # Skills by what they do.
  Stand:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::Stand();"
    doc: stand still in the crouched rest pose
  WalkForward:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::Walk(1.0, 0.0);"
    doc: walk straight ahead at full speed
  TurnLeft:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::Turn(1.0);"
    doc: turn in place, counter-clockwise
  TurnRight:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::Turn(-1.0);"
    doc: turn in place, clockwise
  SearchBall:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::SearchBall();"
    doc: turn in place until the ball is seen
  TurnToBall:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::TurnToBall();"
    doc: turn in place until the ball is straight ahead
  WalkToBall:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::WalkToBall();"
    doc: walk to the ball, steering towards it every cycle, and stop at it
  GetUp:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::GetUp();"
    doc: get up from the front or the back, whichever the posture says
  ClaimBall:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::WalkToBall().Saying(\"mine\", 1.0);"
    doc: walk to the ball, telling the team "mine" every second
  SupportBall:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::SupportBall(2.0);"
    doc: keep 2 m behind the ball, on the own goal's side, facing it
  GuardGoal:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::GuardGoal();"
    doc: stand 1 m before the own goal, between its centre and the ball
  Hold:
    cpp: "static_cast<void>(bb);"
    doc: keep theMotionRequest as it is (for states that only note a message or wait; as utaustinvilla's Hold)
  # The thesis's LogicalAgent states, bound by name.
  Init:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::Stand();"
    doc: "LogicalAgent: stand while the game has not started"
  NoPlay:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::Stand();"
    doc: "LogicalAgent: stand while the game is not on (before kick-off, after a goal, game over)"
  StandUp:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::GetUp();"
    doc: "LogicalAgent: get up when fallen"
  ScanBall:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::SearchBall();"
    doc: "LogicalAgent: look for the ball by turning in place"
  Turn:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::TurnToBall();"
    doc: "LogicalAgent: turn towards the ball"
  Walk:
    cpp: "bb.theMotionRequest = kse::simspark::MotionRequest::WalkToBall();"
    doc: "LogicalAgent: walk to the ball and take possession"

glue:
  entry: "std::unique_ptr<kse::simspark::AgentBehavior> kse::simspark::MakeAgentBehavior() in simspark_glue.cc"
  files:
    simspark_glue.cc: |
      // Plugs behavior $model$ into kse's SimSpark agent host (generated by kse from the simspark profile).
      // Before every step the world model is copied into the blackboard; after it, theMotionRequest
      // goes to the motion engine. Timers run on the server's simulated clock. P(sender, receiver,
      // content) messages travel between the players over say/hear: the behavior joins a MessageHub
      // with its role (--role, default the unum), the team mates' messages are posted before each
      // step, and what it sends goes to the team radio after it.
      #include <cstdint>
      #include <memory>
      #include <utility>

      #include "$behavior_header$"
      #include "kse/runtime/clock.h"
      #include "kse/runtime/message_hub.h"
      #include "simspark/agent.h"
      #include "simspark/hub_link.h"

      namespace $namespace$ {
      namespace {

      class ServerClock final : public kse::rt::Clock {
       public:
        std::int64_t NowMs() const override { return now_ms_; }
        void Set(double seconds) { now_ms_ = static_cast<std::int64_t>(seconds * 1000.0 + 0.5); }

       private:
        std::int64_t now_ms_ = 0;
      };

      // The thesis's model variables, fed when the model declares them (and ignored when not):
      // Feed_x(bb, v, 0) assigns bb.x = v if the blackboard has a member x that takes v.
      #define KSE_SIMSPARK_FEED(name)                                                          \
        template <typename B, typename V>                                                      \
        auto Feed_##name(B& bb, const V& v, int) -> decltype(void(bb.name = v)) { bb.name = v; } \
        template <typename B, typename V>                                                      \
        void Feed_##name(B&, const V&, long) {}
      KSE_SIMSPARK_FEED(ballFound)
      KSE_SIMSPARK_FEED(horizontalAngle)
      KSE_SIMSPARK_FEED(fallen)
      KSE_SIMSPARK_FEED(playing)
      KSE_SIMSPARK_FEED(gameOver)
      KSE_SIMSPARK_FEED(myInertialSens)
      #undef KSE_SIMSPARK_FEED

      class GeneratedAgentBehavior final : public kse::simspark::AgentBehavior {
       public:
        GeneratedAgentBehavior() : behavior_(&clock_) {}
        void Start(kse::simspark::AgentContext& context) override {
          Sense(context);
          hub_.Join(behavior_.machine(), static_cast<kse::rt::RoleId>(context.radio.role()));
          link_.Attach(&context.radio);
          hub_.SetRemote(&link_);
          behavior_.Start();
          context.motion = behavior_.blackboard().theMotionRequest;
        }
        void Step(kse::simspark::AgentContext& context) override {
          Sense(context);
          // Other team mate messages (not P messages) become events of the same name (unknown ones are ignored).
          if (context.world.team().heardCount != heard_) {
            heard_ = context.world.team().heardCount;
            behavior_.PostEvent(context.world.team().lastMessage);
          }
          // The team mates' P messages heard this cycle, as the events of the same name.
          link_.ReceiveInto(hub_);
          behavior_.Step();
          // Messages the step sent: to this process's members (none but the behavior), then the radio.
          hub_.Deliver();
          context.motion = behavior_.blackboard().theMotionRequest;
        }
        void Stop() override {
          behavior_.Stop();
          hub_.SetRemote(nullptr);
        }

       private:
        void Sense(const kse::simspark::AgentContext& context) {
          clock_.Set(context.world.now());
          $blackboard$& bb = behavior_.blackboard();
          bb.theBallPercept = context.world.ball();
          bb.gameState = context.world.game();
          bb.theInertialSensor = context.world.posture();
          bb.selfPose = context.world.self();
          bb.teamState = context.world.team();
          Feed_ballFound(bb, bb.theBallPercept.ballFound, 0);
          // The thesis measured the bearing in radians (`horizontalAngle<0.1`).
          Feed_horizontalAngle(bb, bb.theBallPercept.horizontalAngle * 3.14159265358979323846 / 180.0, 0);
          Feed_fallen(bb, bb.theInertialSensor.fallen, 0);
          Feed_playing(bb, bb.gameState.playing, 0);
          Feed_gameOver(bb, bb.gameState.gameOver, 0);
          Feed_myInertialSens(bb, bb.theInertialSensor, 0);
        }

        ServerClock clock_;
        kse::simspark::HubLink link_;  // declared before the hub and the behavior: destroyed after them
        kse::rt::MessageHub hub_;
        $behavior$ behavior_;
        int heard_ = 0;
      };

      }  // namespace
      }  // namespace $namespace$

      std::unique_ptr<kse::simspark::AgentBehavior> kse::simspark::MakeAgentBehavior() {
        return std::make_unique<$namespace$::GeneratedAgentBehavior>();
      }

build:
  include_dirs: [include]
  sources:
    - src/sexp.cc
    - src/perception.cc
    - src/framing.cc
    - src/connection.cc
    - src/world_model.cc
    - src/motion_engine.cc
    - src/motion_keyframes.cc
    - src/motion_poses.cc
    - src/motion_walk.cc
    - src/agent.cc
    - src/team_messages.cc
  host:
    name: simspark_agent
    sources: [host/agent_main.cc]

naming:
  reserved: [ServerClock, GeneratedAgentBehavior, MakeAgentBehavior]
