// reference.h: the hand-written enum/switch machines of W1 and W3 (docs/benchmarks.md); W2's are generated
// by gen_ring_reference.sh (one case per state).
#pragma once

#include <cstdint>

#include "w1_agent.h"

namespace ref {

/// W1: Init, then forever Percept . Move; one Step() is one percept -> action cycle.
struct W1 {
  enum State { kInit, kPercept, kMove };
  State state = kInit;
  bool stench = false, breeze = false, glitter = false, bump = false, scream = false;
  int x = 0, y = 0, dir = 0;
  bool hasGold = false, hasArrow = true;
  int lastAction = -1;
  int next = 0;
  uint64_t hash = 0;

  void Step() {
    switch (state) {
      case kInit: state = kPercept; [[fallthrough]];
      case kPercept:
        w1::Percept(*this);
        state = kMove;
        [[fallthrough]];
      case kMove:
        if (glitter && !hasGold) {
          w1::DoGrab(*this, hash);
        } else if (hasGold && x == 0 && y == 0) {
          w1::DoClimb(*this, hash);
        } else if (stench && hasArrow && !scream) {
          w1::DoShoot(*this, hash);
        } else if (bump) {
          w1::DoTurnLeft(*this, hash);
        } else if (breeze) {
          w1::DoTurnRight(*this, hash);
        } else {
          w1::DoForward(*this, hash);
        }
        state = kPercept;
        break;
    }
  }
};

/// W3: four regions, each A --tick--> B --tick--> C --tick--> A.
struct W3 {
  enum State { kA, kB, kC };
  enum Event { kTick };
  State region[4] = {kA, kA, kA, kA};

  void Dispatch(Event e) {
    for (State& s : region) {
      switch (s) {
        case kA:
          if (e == kTick) s = kB;
          break;
        case kB:
          if (e == kTick) s = kC;
          break;
        case kC:
          if (e == kTick) s = kA;
          break;
      }
    }
  }
};

}  // namespace ref
