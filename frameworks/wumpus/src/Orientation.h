// Orientation.h: the agent's heading (interface of Holder's Wumpus World Simulator v3.2).
#ifndef ORIENTATION_H
#define ORIENTATION_H

#include <iosfwd>

enum Orientation { RIGHT, UP, LEFT, DOWN };

/// The upper-case name of `orientation`, e.g. "RIGHT".
const char* OrientationName(Orientation orientation);
/// Writes the name of `orientation` to std::cout (no newline).
void PrintOrientation(Orientation orientation);
/// Writes the name of `orientation` to `out` (no newline).
void PrintOrientation(Orientation orientation, std::ostream& out);
/// The heading after a TURNLEFT (counter-clockwise).
Orientation TurnedLeft(Orientation orientation);
/// The heading after a TURNRIGHT (clockwise).
Orientation TurnedRight(Orientation orientation);

#endif  // ORIENTATION_H
