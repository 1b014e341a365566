// Stand-in for the base code's worldmodel/WorldObject.h: the object indices and fields kse_villa reads.
#pragma once

#include "../math/vecposition.h"

enum WorldObjType {
  WO_BALL,
  WO_TEAMMATE1,
  WO_TEAMMATE11 = WO_TEAMMATE1 + 10,
  WO_OPPONENT1,
  NUM_WORLD_OBJS = WO_OPPONENT1 + 11
};

struct WorldObject {
  VecPosition pos;
  double timeLastSeen;
  bool validPosition;
};
