// Stand-in for BWAPI 4.x <BWAPI/Position.h>: Point, Position, WalkPosition, TilePosition (kse test double).
#pragma once

#include <cmath>
#include <deque>

namespace BWAPI {

constexpr int POSITION_SCALE = 1;
constexpr int WALKPOSITION_SCALE = 8;
constexpr int TILEPOSITION_SCALE = 32;

namespace Standin {
/// Map size in pixels, for Point::isValid (the stand-in's map; 0 before a game exists).
int MapWidthPixels();
int MapHeightPixels();
}  // namespace Standin

/// A 2-D point in units of Scale pixels, as in BWAPI.
template <typename T, int Scale>
class Point {
 public:
  using list = std::deque<Point>;

  constexpr Point() = default;
  constexpr Point(T x_in, T y_in) : x(x_in), y(y_in) {}
  /// Converts between scales (tile <-> pixel), as BWAPI's explicit conversion does.
  template <typename FromT, int FromScale>
  constexpr explicit Point(const Point<FromT, FromScale>& other)
      : x(static_cast<T>(other.x * FromScale / Scale)), y(static_cast<T>(other.y * FromScale / Scale)) {}

  explicit operator bool() const { return isValid(); }

  constexpr bool operator==(const Point& o) const { return x == o.x && y == o.y; }
  constexpr bool operator!=(const Point& o) const { return !(*this == o); }
  constexpr bool operator<(const Point& o) const { return x < o.x || (x == o.x && y < o.y); }
  constexpr Point operator+(const Point& o) const { return Point(x + o.x, y + o.y); }
  constexpr Point operator-(const Point& o) const { return Point(x - o.x, y - o.y); }
  constexpr Point operator*(T f) const { return Point(x * f, y * f); }
  constexpr Point operator/(T d) const { return Point(x / d, y / d); }
  Point& operator+=(const Point& o) { x += o.x; y += o.y; return *this; }
  Point& operator-=(const Point& o) { x -= o.x; y -= o.y; return *this; }

  /// Inside the current map.
  bool isValid() const {
    return x >= 0 && y >= 0 && x * Scale < Standin::MapWidthPixels() && y * Scale < Standin::MapHeightPixels();
  }
  double getLength() const { return std::sqrt(static_cast<double>(x) * x + static_cast<double>(y) * y); }
  double getDistance(const Point& o) const { return (*this - o).getLength(); }
  /// Integer distance; the stand-in rounds the exact one (BWAPI uses a cheaper approximation).
  int getApproxDistance(const Point& o) const { return static_cast<int>(std::lround(getDistance(o))); }

  T x = 0;
  T y = 0;
};

using Position = Point<int, POSITION_SCALE>;
using WalkPosition = Point<int, WALKPOSITION_SCALE>;
using TilePosition = Point<int, TILEPOSITION_SCALE>;

namespace Positions {
const Position Invalid{32000 / POSITION_SCALE, 32000 / POSITION_SCALE};
const Position None{32000 / POSITION_SCALE, 32032 / POSITION_SCALE};
const Position Unknown{32000 / POSITION_SCALE, 32064 / POSITION_SCALE};
const Position Origin{0, 0};
}  // namespace Positions

namespace TilePositions {
const TilePosition Invalid{32000 / TILEPOSITION_SCALE, 32000 / TILEPOSITION_SCALE};
const TilePosition None{32000 / TILEPOSITION_SCALE, 32032 / TILEPOSITION_SCALE};
const TilePosition Unknown{32000 / TILEPOSITION_SCALE, 32064 / TILEPOSITION_SCALE};
const TilePosition Origin{0, 0};
}  // namespace TilePositions

}  // namespace BWAPI
