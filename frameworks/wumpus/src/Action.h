// Action.h: the six agent actions (interface of Holder's Wumpus World Simulator v3.2).
#ifndef ACTION_H
#define ACTION_H

#include <iosfwd>
#include <vector>

enum Action { GOFORWARD, TURNLEFT, TURNRIGHT, GRAB, SHOOT, CLIMB };

typedef std::vector<Action> ActionList;

/// The upper-case name of `action`, e.g. "GOFORWARD".
const char* ActionName(Action action);
/// Writes the name of `action` to std::cout (no newline).
void PrintAction(Action action);
/// Writes the name of `action` to `out` (no newline).
void PrintAction(Action action, std::ostream& out);

#endif  // ACTION_H
