// WorldState.h: the full state of one Wumpus world (layout plus the agent's situation).
#ifndef WORLDSTATE_H
#define WORLDSTATE_H

#include <vector>

#include "Location.h"
#include "Orientation.h"

class WorldState {
 public:
  int worldSize = 4;
  Location agentLocation{1, 1};
  Orientation agentOrientation = RIGHT;
  Location wumpusLocation;
  Location goldLocation;
  std::vector<Location> pitLocations;  ///< in file or generation order; repeats allowed
  bool agentAlive = true;
  bool agentHasArrow = true;
  bool agentHasGold = false;
  bool agentInCave = true;
  bool wumpusAlive = true;
};

#endif  // WORLDSTATE_H
