// Stand-in for BWAPI 4.x <BWAPI.h>: the API subset kse's bots use, over a deterministic mini-RTS.
// A test double written for kse from the public BWAPI documentation; no BWAPI code. See README.md.
#pragma once

#include "BWAPI/AIModule.h"
#include "BWAPI/Filters.h"
#include "BWAPI/Game.h"
#include "BWAPI/Player.h"
#include "BWAPI/Position.h"
#include "BWAPI/Race.h"
#include "BWAPI/Unit.h"
#include "BWAPI/UnitType.h"
#include "BWAPI/Unitset.h"

namespace BWAPI {
/// Version the stand-in imitates (BWAPI 4.4's client protocol number).
const int CLIENT_VERSION = 10003;
}  // namespace BWAPI
