// Stand-in for BWAPI 4.x <BWAPI/Unitset.h>: a set of units, iterated in unit-id order (kse test double).
#pragma once

#include <set>

#include "BWAPI/Filters.h"
#include "BWAPI/Position.h"
#include "BWAPI/UnitType.h"

namespace BWAPI {

/// Orders units by id, so iteration is deterministic (BWAPI's hash set has no fixed order).
struct UnitIdLess {
  bool operator()(Unit a, Unit b) const;
};

/// A set of units with BWAPI's group queries and commands.
class Unitset : public std::set<Unit, UnitIdLess> {
 public:
  static const Unitset none;

  bool contains(Unit u) const { return count(u) != 0; }
  /// The average position of the units (Positions::Invalid when empty).
  Position getPosition() const;
  Unitset getUnitsInRadius(int radius, const UnitFilter& pred = nullptr) const;
  Unit getClosestUnit(const UnitFilter& pred = nullptr, int radius = 999999) const;

  bool gather(Unit target, bool shiftQueueCommand = false) const;
  bool build(UnitType type, TilePosition target = TilePositions::None) const;
  bool train(UnitType type) const;
  bool stop(bool shiftQueueCommand = false) const;
};

}  // namespace BWAPI
