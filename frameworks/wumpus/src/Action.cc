// Action.cc: names of the agent actions.
#include "Action.h"

#include <iostream>

const char* ActionName(Action action) {
  switch (action) {
    case GOFORWARD: return "GOFORWARD";
    case TURNLEFT: return "TURNLEFT";
    case TURNRIGHT: return "TURNRIGHT";
    case GRAB: return "GRAB";
    case SHOOT: return "SHOOT";
    case CLIMB: return "CLIMB";
  }
  return "UNKNOWN";
}

void PrintAction(Action action) { PrintAction(action, std::cout); }

void PrintAction(Action action, std::ostream& out) { out << ActionName(action); }
