// Hand-written tables for the thesis's wumpie, in the shape the C++ emitter generates; runs a few steps.
//
//   wumpie = init.(Play|NoPlay)+
//   Play   = percept.Move
//   Move   = forward | turnLeft | turnRight | grab | shoot | climb
//
// State ids are the model's state order (pre-order of the Gaia templates, labels in comments);
// transitions are grouped by source state, in creation order inside a group.
#include <cstdio>
#include <iterator>

#include "kse/runtime/runtime.h"

namespace wumpie {

/// The blackboard: model variables (SPEC §5) and what the framework reads back.
struct Blackboard {
  bool glitter = false, stench = false, breeze = false, bump = false, scream = false;
  bool arrow = true, gold = false, done = false;
  const char* action = "";
  int moves = 0;
};

using Bb = Blackboard;
using kse::rt::Engine;
using kse::rt::Kind;
constexpr kse::rt::StateId kNone = kse::rt::kNoState;
constexpr kse::rt::EventId kEv = kse::rt::kNoEvent;

// Activities (user-owned code in a real build).
void Act_init(Bb& bb, Engine&) { bb.moves = 0; }
void Act_percept(Bb&, Engine&) {}
void Act_forward(Bb& bb, Engine&) { bb.action = "GOFORWARD"; ++bb.moves; }
void Act_turnLeft(Bb& bb, Engine&) { bb.action = "TURNLEFT"; ++bb.moves; }
void Act_turnRight(Bb& bb, Engine&) { bb.action = "TURNRIGHT"; ++bb.moves; }
void Act_grab(Bb& bb, Engine&) { bb.action = "GRAB"; bb.gold = true; ++bb.moves; }
void Act_shoot(Bb& bb, Engine&) { bb.action = "SHOOT"; bb.arrow = false; ++bb.moves; }
void Act_climb(Bb& bb, Engine&) { bb.action = "CLIMB"; bb.done = true; ++bb.moves; }
void Act_NoPlay(Bb& bb, Engine&) { bb.action = ""; }

// Guards and actions: one small function per annotated transition part.
bool G_loop(Bb& bb, const Engine&) { return !bb.done; }             // wumpie.kse.yaml: [!done]
bool G_end(Bb& bb, const Engine&) { return bb.done; }               // [done]
bool G_play(Bb& bb, const Engine&) { return !bb.done; }             // [!done]
bool G_turnLeft(Bb& bb, const Engine&) { return bb.bump || (bb.breeze && !bb.stench); }
bool G_grab(Bb& bb, const Engine&) { return bb.glitter && !bb.gold; }
bool G_shoot(Bb& bb, const Engine&) { return bb.stench && bb.arrow; }
bool G_climb(Bb& bb, const Engine&) { return bb.gold; }

enum : kse::rt::StateId {
  kRoot, kStart, kInit, kLoop, kLoopStart, kPlayOrNoPlay, kPnStart, kPnChoice, kPlay, kPlayStart, kPercept,
  kMove, kMoveStart, kMoveChoice, kForward, kTurnLeft, kTurnRight, kGrab, kShoot, kClimb, kMoveEnd, kPlayEnd,
  kNoPlay, kPnEnd, kLoopEnd, kEnd
};

// clang-format off
constexpr kse::rt::State<Bb> kStates[] = {
  // kind             parent         first child  next sibling  first tr  count  activity        path                                                        label
  {Kind::kOr,        kNone,         kStart,      kNone,         0,       0,     nullptr,        "wumpie"},                                                  // 0
  {Kind::kStart,     kRoot,         kNone,       kInit,         0,       1,     nullptr,        "wumpie/start"},                                            // 0.1
  {Kind::kBasic,     kRoot,         kNone,       kLoop,         1,       1,     &Act_init,      "wumpie/init"},                                             // 0.2
  {Kind::kOr,        kRoot,         kLoopStart,  kEnd,          2,       1,     nullptr,        "wumpie/(Play|NoPlay)+"},                                   // 0.3
  {Kind::kStart,     kLoop,         kNone,       kPlayOrNoPlay, 3,       1,     nullptr,        "wumpie/(Play|NoPlay)+/start"},                             // 0.3.1
  {Kind::kOr,        kLoop,         kPnStart,    kLoopEnd,      4,       2,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)"},                     // 0.3.2
  {Kind::kStart,     kPlayOrNoPlay, kNone,       kPnChoice,     6,       1,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/start"},               // 0.3.2.1
  {Kind::kCondition, kPlayOrNoPlay, kNone,       kPlay,         7,       2,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/condition"},           // 0.3.2.2
  {Kind::kOr,        kPlayOrNoPlay, kPlayStart,  kNoPlay,       9,       1,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play"},                // 0.3.2.3
  {Kind::kStart,     kPlay,         kNone,       kPercept,      10,      1,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/start"},          // 0.3.2.3.1
  {Kind::kBasic,     kPlay,         kNone,       kMove,         11,      1,     &Act_percept,   "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/percept"},        // 0.3.2.3.2
  {Kind::kOr,        kPlay,         kMoveStart,  kPlayEnd,      12,      1,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move"},           // 0.3.2.3.3
  {Kind::kStart,     kMove,         kNone,       kMoveChoice,   13,      1,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/start"},     // 0.3.2.3.3.1
  {Kind::kCondition, kMove,         kNone,       kForward,      14,      6,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/condition"}, // 0.3.2.3.3.2
  {Kind::kBasic,     kMove,         kNone,       kTurnLeft,     20,      1,     &Act_forward,   "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/forward"},   // 0.3.2.3.3.3
  {Kind::kBasic,     kMove,         kNone,       kTurnRight,    21,      1,     &Act_turnLeft,  "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnLeft"},  // 0.3.2.3.3.4
  {Kind::kBasic,     kMove,         kNone,       kGrab,         22,      1,     &Act_turnRight, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnRight"}, // 0.3.2.3.3.5
  {Kind::kBasic,     kMove,         kNone,       kShoot,        23,      1,     &Act_grab,      "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/grab"},      // 0.3.2.3.3.6
  {Kind::kBasic,     kMove,         kNone,       kClimb,        24,      1,     &Act_shoot,     "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/shoot"},     // 0.3.2.3.3.7
  {Kind::kBasic,     kMove,         kNone,       kMoveEnd,      25,      1,     &Act_climb,     "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/climb"},     // 0.3.2.3.3.8
  {Kind::kEnd,       kMove,         kNone,       kNone,         0,       0,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/end"},       // 0.3.2.3.3.9
  {Kind::kEnd,       kPlay,         kNone,       kNone,         0,       0,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/end"},            // 0.3.2.3.4
  {Kind::kBasic,     kPlayOrNoPlay, kNone,       kPnEnd,        26,      1,     &Act_NoPlay,    "wumpie/(Play|NoPlay)+/(Play|NoPlay)/NoPlay"},              // 0.3.2.4
  {Kind::kEnd,       kPlayOrNoPlay, kNone,       kNone,         0,       0,     nullptr,        "wumpie/(Play|NoPlay)+/(Play|NoPlay)/end"},                 // 0.3.2.5
  {Kind::kEnd,       kLoop,         kNone,       kNone,         0,       0,     nullptr,        "wumpie/(Play|NoPlay)+/end"},                               // 0.3.3
  {Kind::kEnd,       kRoot,         kNone,       kNone,         0,       0,     nullptr,        "wumpie/end"},                                              // 0.4
};

constexpr kse::rt::Transition<Bb> kTransitions[] = {
  // source        target          event  guard         action   origin
  {kStart,         kInit,          kEv,   nullptr,      nullptr, "wumpie.live:1 0.1TO0.2"},
  {kInit,          kLoop,          kEv,   nullptr,      nullptr, "wumpie.live:1 0.2TO0.3"},
  {kLoop,          kEnd,           kEv,   nullptr,      nullptr, "wumpie.live:1 0.3TO0.4"},
  {kLoopStart,     kPlayOrNoPlay,  kEv,   nullptr,      nullptr, "wumpie.live:1 0.3.1TO0.3.2"},
  {kPlayOrNoPlay,  kPlayOrNoPlay,  kEv,   &G_loop,      nullptr, "wumpie.kse.yaml:20 0.3.2TO0.3.2"},
  {kPlayOrNoPlay,  kLoopEnd,       kEv,   &G_end,       nullptr, "wumpie.kse.yaml:21 0.3.2TO0.3.3"},
  {kPnStart,       kPnChoice,      kEv,   nullptr,      nullptr, "wumpie.live:1 0.3.2.1TO0.3.2.2"},
  {kPnChoice,      kPlay,          kEv,   &G_play,      nullptr, "wumpie.kse.yaml:22 0.3.2.2TO0.3.2.3"},
  {kPnChoice,      kNoPlay,        kEv,   nullptr,      nullptr, "wumpie.live:1 0.3.2.2TO0.3.2.4"},
  {kPlay,          kPnEnd,         kEv,   nullptr,      nullptr, "wumpie.live:1 0.3.2.3TO0.3.2.5"},
  {kPlayStart,     kPercept,       kEv,   nullptr,      nullptr, "wumpie.live:2 0.3.2.3.1TO0.3.2.3.2"},
  {kPercept,       kMove,          kEv,   nullptr,      nullptr, "wumpie.live:2 0.3.2.3.2TO0.3.2.3.3"},
  {kMove,          kPlayEnd,       kEv,   nullptr,      nullptr, "wumpie.live:2 0.3.2.3.3TO0.3.2.3.4"},
  {kMoveStart,     kMoveChoice,    kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.1TO0.3.2.3.3.2"},
  {kMoveChoice,    kForward,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.2TO0.3.2.3.3.3"},
  {kMoveChoice,    kTurnLeft,      kEv,   &G_turnLeft,  nullptr, "wumpie.kse.yaml:30 0.3.2.3.3.2TO0.3.2.3.3.4"},
  {kMoveChoice,    kTurnRight,     kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.2TO0.3.2.3.3.5"},
  {kMoveChoice,    kGrab,          kEv,   &G_grab,      nullptr, "wumpie.kse.yaml:31 0.3.2.3.3.2TO0.3.2.3.3.6"},
  {kMoveChoice,    kShoot,         kEv,   &G_shoot,     nullptr, "wumpie.kse.yaml:32 0.3.2.3.3.2TO0.3.2.3.3.7"},
  {kMoveChoice,    kClimb,         kEv,   &G_climb,     nullptr, "wumpie.kse.yaml:33 0.3.2.3.3.2TO0.3.2.3.3.8"},
  {kForward,       kMoveEnd,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.3TO0.3.2.3.3.9"},
  {kTurnLeft,      kMoveEnd,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.4TO0.3.2.3.3.9"},
  {kTurnRight,     kMoveEnd,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.5TO0.3.2.3.3.9"},
  {kGrab,          kMoveEnd,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.6TO0.3.2.3.3.9"},
  {kShoot,         kMoveEnd,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.7TO0.3.2.3.3.9"},
  {kClimb,         kMoveEnd,       kEv,   nullptr,      nullptr, "wumpie.live:3 0.3.2.3.3.8TO0.3.2.3.3.9"},
  {kNoPlay,        kPnEnd,         kEv,   nullptr,      nullptr, "wumpie.live:1 0.3.2.4TO0.3.2.5"},
};
// clang-format on

constexpr kse::rt::Chart<Bb> kChart = {
    "wumpie", kStates, static_cast<int>(std::size(kStates)), kTransitions, static_cast<int>(std::size(kTransitions)),
    nullptr,  0,       nullptr,                             0};

}  // namespace wumpie

int main() {
  kse::rt::ManualClock clock;
  wumpie::Blackboard bb;
  kse::rt::Machine<wumpie::Blackboard> agent(wumpie::kChart, bb, clock);
  if (!agent.IsValid()) return 1;
  agent.Start();
  // A scripted cave: glitter on the 3rd move, then grab, then climb.
  for (int cycle = 1; cycle <= 8 && agent.IsRunning(); ++cycle) {
    bb.glitter = bb.moves == 2;
    bb.action = "";
    const kse::rt::StepResult r = agent.Step();
    std::printf("step %d: fired %d, action %-9s | %s\n", cycle, r.fired, bb.action, agent.ConfigurationText().c_str());
    clock.Advance(20);
  }
  std::printf("finished: %s, moves: %d\n", agent.IsFinished() ? "yes" : "no", bb.moves);
  return agent.IsFinished() && bb.gold ? 0 : 1;
}
