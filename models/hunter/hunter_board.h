// hunter_board.h: the 8 x 8 bitboard's squares and moves, shared by the knowledge's files (internal).
//
// A set of squares is a 64-bit mask, bit y * 8 + x (coordinates 0..7: the squares 1..6 of worlds
// up to 6 x 6 and their border). Included only by hunter_*.cc, never by the generated code.
#ifndef HUNTER_BOARD_H
#define HUNTER_BOARD_H

#include <cstdint>

#include "Location.h"
#include "Orientation.h"

namespace hunter::board {

using Mask = std::uint64_t;

inline constexpr int kBoardSide = 8;   // bit y * 8 + x
inline constexpr int kBoardExtent = 6; // the largest world side whose squares and border fit

inline Location Step(const Location& from, Orientation facing) {
  switch (facing) {
    case RIGHT: return Location(from.X + 1, from.Y);
    case UP: return Location(from.X, from.Y + 1);
    case LEFT: return Location(from.X - 1, from.Y);
    case DOWN: return Location(from.X, from.Y - 1);
  }
  return from;
}

inline bool Near(const Location& a, const Location& b) { return a == b || Adjacent(a, b); }

inline bool OnBoard(const Location& square) {
  return square.X >= 0 && square.Y >= 0 && square.X < kBoardSide && square.Y < kBoardSide;
}

inline Mask Bit(int x, int y) { return Mask{1} << (y * kBoardSide + x); }
inline Mask Bit(const Location& square) { return Bit(square.X, square.Y); }

inline constexpr Mask kHome = Mask{1} << (1 * kBoardSide + 1);

// The squares (1..extent, 1..extent).
constexpr Mask ExistMask(int extent) {
  Mask mask = 0;
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) mask |= Mask{1} << (y * kBoardSide + x);
  }
  return mask;
}

inline constexpr Mask kExist[kBoardExtent + 1] = {ExistMask(0), ExistMask(1), ExistMask(2), ExistMask(3),
                                           ExistMask(4), ExistMask(5), ExistMask(6)};

// The 4-neighbours of the squares of `m` (squares of m lie in 0..6: nothing wraps off a row's
// far end into a square that matters, and every caller clips to the world).
inline Mask Neighbours(Mask m) { return (m << 1) | (m >> 1) | (m << kBoardSide) | (m >> kBoardSide); }
inline Mask NearMask(Mask m) { return m | Neighbours(m); }

// One step along `facing` (Forward) and against it (Back).
inline Mask Forward(Mask m, int facing) {
  switch (facing) {
    case RIGHT: return m << 1;
    case UP: return m << kBoardSide;
    case LEFT: return m >> 1;
    default: return m >> kBoardSide;
  }
}
inline Mask Back(Mask m, int facing) {
  switch (facing) {
    case RIGHT: return m >> 1;
    case UP: return m >> kBoardSide;
    case LEFT: return m << 1;
    default: return m << kBoardSide;
  }
}

inline int LeftOf(int facing) { return (facing + 1) & 3; }
inline int RightOf(int facing) { return (facing + 3) & 3; }

// The squares strictly beyond `from` along `facing`, on the board.
inline Mask RayMask(const Location& from, Orientation facing) {
  Mask ray = 0;
  for (Location q = Step(from, facing); OnBoard(q); q = Step(q, facing)) ray |= Bit(q);
  return ray;
}

// Bits set (without relying on a popcount instruction the default target lacks).
inline int Count(Mask m) {
  m = m - ((m >> 1) & 0x5555555555555555ull);
  m = (m & 0x3333333333333333ull) + ((m >> 2) & 0x3333333333333333ull);
  m = (m + (m >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((m * 0x0101010101010101ull) >> 56);
}

}  // namespace hunter::board

#endif  // HUNTER_BOARD_H
