// Angle helpers shared by the world model, the skills and the stand-in (degrees unless named).
#pragma once

#include <algorithm>
#include <cmath>

namespace kse::simspark {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180;  // radians per degree

/// The same angle in [-180, 180).
inline double Wrap180(double deg) {
  deg = std::fmod(deg + 180.0, 360.0);
  if (deg < 0) deg += 360.0;
  return deg - 180.0;
}

inline double Clamp(double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); }

}  // namespace kse::simspark
