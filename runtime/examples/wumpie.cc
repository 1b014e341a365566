// Hand-written tables for the thesis's wumpie, in the shape the C++ emitter generates; runs a few steps.
//
//   wumpie = init.(Play|NoPlay)+
//   Play   = percept.Move
//   Move   = forward | turnLeft | turnRight | grab | shoot | climb
//
// State ids are the model's state order (pre-order of the Gaia templates, labels in comments);
// transitions are grouped by source state, in creation order inside a group. The step plan
// columns, kCandidates and kLists are what `kse build` prints from its step-plan pass.
#include <cstdio>
#include <iterator>

#include "kse/runtime/runtime.h"

namespace wumpie {

/// The blackboard: model variables (docs/original-kse.md) and what the framework reads back.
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
  // kind            parent         child       next           rows count start  events activity        completion n   ready and    path
  {Kind::kOr,        kNone,         kStart,     kNone,         0,   0,    1,     0,     nullptr,        55,        1,  0,    false, "wumpie"},                                                  // 0
  {Kind::kStart,     kRoot,         kNone,      kInit,         0,   1,    kNone, 0,     nullptr,        0,         0,  1,    false, "wumpie/start"},                                            // 0.1
  {Kind::kBasic,     kRoot,         kNone,      kLoop,         1,   1,    kNone, 0,     &Act_init,      0,         0,  1,    false, "wumpie/init"},                                             // 0.2
  {Kind::kOr,        kRoot,         kLoopStart, kEnd,          2,   1,    4,     0,     nullptr,        56,        1,  0,    false, "wumpie/(Play|NoPlay)+"},                                   // 0.3
  {Kind::kStart,     kLoop,         kNone,      kPlayOrNoPlay, 3,   1,    kNone, 0,     nullptr,        0,         0,  1,    false, "wumpie/(Play|NoPlay)+/start"},                             // 0.3.1
  {Kind::kOr,        kLoop,         kPnStart,   kLoopEnd,      4,   2,    6,     0,     nullptr,        57,        1,  0,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)"},                     // 0.3.2
  {Kind::kStart,     kPlayOrNoPlay, kNone,      kPnChoice,     6,   1,    kNone, 0,     nullptr,        0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/start"},               // 0.3.2.1
  {Kind::kCondition, kPlayOrNoPlay, kNone,      kPlay,         7,   2,    kNone, 0,     nullptr,        0,         -1, 0,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/condition"},           // 0.3.2.2
  {Kind::kOr,        kPlayOrNoPlay, kPlayStart, kNoPlay,       9,   1,    9,     0,     nullptr,        58,        1,  0,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play"},                // 0.3.2.3
  {Kind::kStart,     kPlay,         kNone,      kPercept,      10,  1,    kNone, 0,     nullptr,        0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/start"},          // 0.3.2.3.1
  {Kind::kBasic,     kPlay,         kNone,      kMove,         11,  1,    kNone, 0,     &Act_percept,   0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/percept"},        // 0.3.2.3.2
  {Kind::kOr,        kPlay,         kMoveStart, kPlayEnd,      12,  1,    12,    0,     nullptr,        59,        1,  0,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move"},           // 0.3.2.3.3
  {Kind::kStart,     kMove,         kNone,      kMoveChoice,   13,  1,    kNone, 0,     nullptr,        0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/start"},     // 0.3.2.3.3.1
  {Kind::kCondition, kMove,         kNone,      kForward,      14,  6,    kNone, 0,     nullptr,        0,         -1, 0,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/condition"}, // 0.3.2.3.3.2
  {Kind::kBasic,     kMove,         kNone,      kTurnLeft,     20,  1,    kNone, 0,     &Act_forward,   0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/forward"},   // 0.3.2.3.3.3
  {Kind::kBasic,     kMove,         kNone,      kTurnRight,    21,  1,    kNone, 0,     &Act_turnLeft,  0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnLeft"},  // 0.3.2.3.3.4
  {Kind::kBasic,     kMove,         kNone,      kGrab,         22,  1,    kNone, 0,     &Act_turnRight, 0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnRight"}, // 0.3.2.3.3.5
  {Kind::kBasic,     kMove,         kNone,      kShoot,        23,  1,    kNone, 0,     &Act_grab,      0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/grab"},      // 0.3.2.3.3.6
  {Kind::kBasic,     kMove,         kNone,      kClimb,        24,  1,    kNone, 0,     &Act_shoot,     0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/shoot"},     // 0.3.2.3.3.7
  {Kind::kBasic,     kMove,         kNone,      kMoveEnd,      25,  1,    kNone, 0,     &Act_climb,     0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/climb"},     // 0.3.2.3.3.8
  {Kind::kEnd,       kMove,         kNone,      kNone,         0,   0,    kNone, 0,     nullptr,        0,         -1, 1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/end"},       // 0.3.2.3.3.9
  {Kind::kEnd,       kPlay,         kNone,      kNone,         0,   0,    kNone, 0,     nullptr,        0,         -1, 1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/end"},            // 0.3.2.3.4
  {Kind::kBasic,     kPlayOrNoPlay, kNone,      kPnEnd,        26,  1,    kNone, 0,     &Act_NoPlay,    0,         0,  1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/NoPlay"},              // 0.3.2.4
  {Kind::kEnd,       kPlayOrNoPlay, kNone,      kNone,         0,   0,    kNone, 0,     nullptr,        0,         -1, 1,    false, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/end"},                 // 0.3.2.5
  {Kind::kEnd,       kLoop,         kNone,      kNone,         0,   0,    kNone, 0,     nullptr,        0,         -1, 1,    false, "wumpie/(Play|NoPlay)+/end"},                               // 0.3.3
  {Kind::kEnd,       kRoot,         kNone,      kNone,         0,   0,    kNone, 0,     nullptr,        0,         -1, 0,    false, "wumpie/end"},                                              // 0.4
};

constexpr kse::rt::Transition<Bb> kTransitions[] = {
  // source       target         event guard        action   exit   lists path entry region branches origin
  {kStart,        kInit,         kEv,  nullptr,     nullptr, 1,     0,    1,   1,    0,     false,   "wumpie.live:1 0.1TO0.2"},
  {kInit,         kLoop,         kEv,  nullptr,     nullptr, 2,     2,    1,   2,    kNone, false,   "wumpie.live:1 0.2TO0.3"},
  {kLoop,         kEnd,          kEv,  nullptr,     nullptr, 3,     5,    1,   1,    kNone, false,   "wumpie.live:1 0.3TO0.4"},
  {kLoopStart,    kPlayOrNoPlay, kEv,  nullptr,     nullptr, 4,     7,    1,   2,    kNone, false,   "wumpie.live:1 0.3.1TO0.3.2"},
  {kPlayOrNoPlay, kPlayOrNoPlay, kEv,  &G_loop,     nullptr, 5,     10,   1,   2,    kNone, false,   "wumpie.kse.yaml:20 0.3.2TO0.3.2"},
  {kPlayOrNoPlay, kLoopEnd,      kEv,  &G_end,      nullptr, 5,     13,   1,   1,    kNone, false,   "wumpie.kse.yaml:21 0.3.2TO0.3.3"},
  {kPnStart,      kPnChoice,     kEv,  nullptr,     nullptr, 6,     15,   0,   0,    kNone, true,    "wumpie.live:1 0.3.2.1TO0.3.2.2"},
  {kPnChoice,     kPlay,         kEv,  &G_play,     nullptr, kNone, 15,   1,   2,    kNone, false,   "wumpie.kse.yaml:22 0.3.2.2TO0.3.2.3"},
  {kPnChoice,     kNoPlay,       kEv,  nullptr,     nullptr, kNone, 18,   1,   1,    5,     false,   "wumpie.live:1 0.3.2.2TO0.3.2.4"},
  {kPlay,         kPnEnd,        kEv,  nullptr,     nullptr, 8,     20,   1,   1,    kNone, false,   "wumpie.live:1 0.3.2.3TO0.3.2.5"},
  {kPlayStart,    kPercept,      kEv,  nullptr,     nullptr, 9,     22,   1,   1,    8,     false,   "wumpie.live:2 0.3.2.3.1TO0.3.2.3.2"},
  {kPercept,      kMove,         kEv,  nullptr,     nullptr, 10,    24,   1,   2,    kNone, false,   "wumpie.live:2 0.3.2.3.2TO0.3.2.3.3"},
  {kMove,         kPlayEnd,      kEv,  nullptr,     nullptr, 11,    27,   1,   1,    kNone, false,   "wumpie.live:2 0.3.2.3.3TO0.3.2.3.4"},
  {kMoveStart,    kMoveChoice,   kEv,  nullptr,     nullptr, 12,    29,   0,   0,    kNone, true,    "wumpie.live:3 0.3.2.3.3.1TO0.3.2.3.3.2"},
  {kMoveChoice,   kForward,      kEv,  nullptr,     nullptr, kNone, 29,   1,   1,    11,    false,   "wumpie.live:3 0.3.2.3.3.2TO0.3.2.3.3.3"},
  {kMoveChoice,   kTurnLeft,     kEv,  &G_turnLeft, nullptr, kNone, 31,   1,   1,    11,    false,   "wumpie.kse.yaml:30 0.3.2.3.3.2TO0.3.2.3.3.4"},
  {kMoveChoice,   kTurnRight,    kEv,  nullptr,     nullptr, kNone, 33,   1,   1,    11,    false,   "wumpie.live:3 0.3.2.3.3.2TO0.3.2.3.3.5"},
  {kMoveChoice,   kGrab,         kEv,  &G_grab,     nullptr, kNone, 35,   1,   1,    11,    false,   "wumpie.kse.yaml:31 0.3.2.3.3.2TO0.3.2.3.3.6"},
  {kMoveChoice,   kShoot,        kEv,  &G_shoot,    nullptr, kNone, 37,   1,   1,    11,    false,   "wumpie.kse.yaml:32 0.3.2.3.3.2TO0.3.2.3.3.7"},
  {kMoveChoice,   kClimb,        kEv,  &G_climb,    nullptr, kNone, 39,   1,   1,    11,    false,   "wumpie.kse.yaml:33 0.3.2.3.3.2TO0.3.2.3.3.8"},
  {kForward,      kMoveEnd,      kEv,  nullptr,     nullptr, 14,    41,   1,   1,    kNone, false,   "wumpie.live:3 0.3.2.3.3.3TO0.3.2.3.3.9"},
  {kTurnLeft,     kMoveEnd,      kEv,  nullptr,     nullptr, 15,    43,   1,   1,    kNone, false,   "wumpie.live:3 0.3.2.3.3.4TO0.3.2.3.3.9"},
  {kTurnRight,    kMoveEnd,      kEv,  nullptr,     nullptr, 16,    45,   1,   1,    kNone, false,   "wumpie.live:3 0.3.2.3.3.5TO0.3.2.3.3.9"},
  {kGrab,         kMoveEnd,      kEv,  nullptr,     nullptr, 17,    47,   1,   1,    kNone, false,   "wumpie.live:3 0.3.2.3.3.6TO0.3.2.3.3.9"},
  {kShoot,        kMoveEnd,      kEv,  nullptr,     nullptr, 18,    49,   1,   1,    kNone, false,   "wumpie.live:3 0.3.2.3.3.7TO0.3.2.3.3.9"},
  {kClimb,        kMoveEnd,      kEv,  nullptr,     nullptr, 19,    51,   1,   1,    kNone, false,   "wumpie.live:3 0.3.2.3.3.8TO0.3.2.3.3.9"},
  {kNoPlay,       kPnEnd,        kEv,  nullptr,     nullptr, 22,    53,   1,   1,    kNone, false,   "wumpie.live:1 0.3.2.4TO0.3.2.5"},
};
// Each state's candidates in rule-8 order (guarded first), at its own rows' places.
constexpr kse::rt::TransitionId kCandidates[] = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 17, 18, 19, 14, 16,
    20, 21, 22, 23, 24, 25, 26,
};
// Per transition row its entry path then every state it enters; then the completion tests.
constexpr kse::rt::StateId kLists[] = {
    2, 2, 3, 3, 4, 25, 25, 5, 5, 6, 5, 5, 6, 24, 24, 8, 8, 9, 22, 22,
    23, 23, 10, 10, 11, 11, 12, 21, 21, 14, 14, 15, 15, 16, 16, 17, 17, 18, 18, 19,
    19, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 23, 23, 0, 3, 5, 8, 11,
};
// clang-format on

constexpr kse::rt::Chart<Bb> kChart = {
    "wumpie", kStates, static_cast<int>(std::size(kStates)), kTransitions, static_cast<int>(std::size(kTransitions)),
    nullptr,  0,       nullptr,                             0,
    kCandidates, kLists, static_cast<int>(std::size(kLists))};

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
