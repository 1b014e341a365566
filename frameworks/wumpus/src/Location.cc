// Location.cc: squares and 4-neighbour adjacency.
#include "Location.h"

#include <cstdlib>

Location::Location() : X(0), Y(0) {}

Location::Location(int x, int y) : X(x), Y(y) {}

bool Location::operator==(const Location& other) const { return X == other.X && Y == other.Y; }

bool Location::operator!=(const Location& other) const { return !(*this == other); }

bool Adjacent(const Location& location1, const Location& location2) {
  return std::abs(location1.X - location2.X) + std::abs(location1.Y - location2.Y) == 1;
}
