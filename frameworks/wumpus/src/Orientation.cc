// Orientation.cc: names and turns of the agent's heading.
#include "Orientation.h"

#include <iostream>

const char* OrientationName(Orientation orientation) {
  switch (orientation) {
    case RIGHT: return "RIGHT";
    case UP: return "UP";
    case LEFT: return "LEFT";
    case DOWN: return "DOWN";
  }
  return "UNKNOWN";
}

void PrintOrientation(Orientation orientation) { PrintOrientation(orientation, std::cout); }

void PrintOrientation(Orientation orientation, std::ostream& out) {
  out << OrientationName(orientation);
}

// The enum runs counter-clockwise (RIGHT, UP, LEFT, DOWN), so a left turn is +1 modulo 4.
Orientation TurnedLeft(Orientation orientation) {
  return static_cast<Orientation>((static_cast<int>(orientation) + 1) % 4);
}

Orientation TurnedRight(Orientation orientation) {
  return static_cast<Orientation>((static_cast<int>(orientation) + 3) % 4);
}
