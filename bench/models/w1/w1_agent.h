// w1_agent.h: W1's data and moves (docs/benchmarks.md), templates over the blackboard so that the generated
// machine and the switch reference run the very same statements.
#pragma once

#include <cstdint>

namespace w1 {

/// The 4096 percept bytes: xorshift64* seeded 0x2545F4914F6CDD1D, bit0 stench (1/4), bit1 breeze
/// (1/4), bit2 glitter (1/8), bit3 bump (1/8), bit4 scream (1/16).
struct Percepts {
  uint8_t bytes[4096];
  Percepts() {
    uint64_t s = 0x2545F4914F6CDD1DULL;
    for (uint8_t& b : bytes) {
      s ^= s >> 12;
      s ^= s << 25;
      s ^= s >> 27;
      const uint64_t r = s * 0x2545F4914F6CDD1DULL;
      // Independent draws from disjoint bit fields of one random word.
      b = static_cast<uint8_t>(((r >> 8 & 3) == 0 ? 1 : 0) | ((r >> 16 & 3) == 0 ? 2 : 0) |
                               ((r >> 24 & 7) == 0 ? 4 : 0) | ((r >> 32 & 7) == 0 ? 8 : 0) |
                               ((r >> 40 & 15) == 0 ? 16 : 0));
    }
  }
};
inline const Percepts kPercepts;

/// The trace hash of the generated machine (the reference keeps its own).
inline uint64_t hash = 0;
/// Moves made (every Fold): how the benchmark sees a cycle end, however many steps it took.
inline uint64_t moves = 0;
inline void Fold(uint64_t& h, int last_action) {
  h = h * 31 + static_cast<uint64_t>(last_action + 1);
  ++moves;
}

template <class Bb>
void Init(Bb&) {}

template <class Bb>
void Percept(Bb& bb) {
  const uint8_t p = kPercepts.bytes[bb.next & 4095];
  bb.next = (bb.next + 1) & 4095;
  bb.stench = (p & 1) != 0;
  bb.breeze = (p & 2) != 0;
  bb.glitter = (p & 4) != 0;
  bb.bump = (p & 8) != 0;
  bb.scream = (p & 16) != 0;
}

inline int Clamp(int v) { return v < 0 ? 0 : (v > 3 ? 3 : v); }

template <class Bb>
void DoForward(Bb& bb, uint64_t& h) {
  static constexpr int kDx[4] = {1, 0, -1, 0};
  static constexpr int kDy[4] = {0, 1, 0, -1};
  bb.x = Clamp(bb.x + kDx[bb.dir]);
  bb.y = Clamp(bb.y + kDy[bb.dir]);
  bb.lastAction = 0;
  Fold(h, bb.lastAction);
}
template <class Bb>
void DoTurnLeft(Bb& bb, uint64_t& h) {
  bb.dir = (bb.dir + 1) & 3;
  bb.lastAction = 1;
  Fold(h, bb.lastAction);
}
template <class Bb>
void DoTurnRight(Bb& bb, uint64_t& h) {
  bb.dir = (bb.dir + 3) & 3;
  bb.lastAction = 2;
  Fold(h, bb.lastAction);
}
template <class Bb>
void DoGrab(Bb& bb, uint64_t& h) {
  bb.hasGold = true;
  bb.lastAction = 3;
  Fold(h, bb.lastAction);
}
template <class Bb>
void DoShoot(Bb& bb, uint64_t& h) {
  bb.hasArrow = false;
  bb.lastAction = 4;
  Fold(h, bb.lastAction);
}
template <class Bb>
void DoClimb(Bb& bb, uint64_t& h) {
  bb.x = bb.y = bb.dir = 0;
  bb.hasGold = false;
  bb.hasArrow = true;
  bb.lastAction = 5;
  Fold(h, bb.lastAction);
}

// The activities the kse model binds (one argument: the blackboard).
template <class Bb>
void Forward(Bb& bb) {
  DoForward(bb, hash);
}
template <class Bb>
void TurnLeft(Bb& bb) {
  DoTurnLeft(bb, hash);
}
template <class Bb>
void TurnRight(Bb& bb) {
  DoTurnRight(bb, hash);
}
template <class Bb>
void Grab(Bb& bb) {
  DoGrab(bb, hash);
}
template <class Bb>
void Shoot(Bb& bb) {
  DoShoot(bb, hash);
}
template <class Bb>
void Climb(Bb& bb) {
  DoClimb(bb, hash);
}

}  // namespace w1
