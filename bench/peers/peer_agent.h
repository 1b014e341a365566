// peer_agent.h: W1's agent data for the peer machines, the fields bench/models/w1/w1_agent.h's moves use.
#pragma once

#include <cstdint>

#include "w1_agent.h"

namespace bench {

/// The blackboard of docs/benchmarks.md's W1 (as ref::W1's, without its state), plus the trace hash.
struct Agent {
  bool stench = false, breeze = false, glitter = false, bump = false, scream = false;
  int x = 0, y = 0, dir = 0;
  bool hasGold = false, hasArrow = true;
  int lastAction = -1;
  int next = 0;
  uint64_t hash = 0;
};

// The guards of Move's choice, in docs/benchmarks.md's order (the first true one is taken; Forward is the else).
inline bool CanGrab(const Agent& a) { return a.glitter && !a.hasGold; }
inline bool CanClimb(const Agent& a) { return a.hasGold && a.x == 0 && a.y == 0; }
inline bool CanShoot(const Agent& a) { return a.stench && a.hasArrow && !a.scream; }
inline bool Bumped(const Agent& a) { return a.bump; }
inline bool Breezy(const Agent& a) { return a.breeze; }

}  // namespace bench
