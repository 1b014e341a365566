// Unitset: group queries and commands over a set of units.
#include "BWAPI/Unitset.h"

#include "BWAPI/Game.h"
#include "BWAPI/Unit.h"

namespace BWAPI {

bool UnitIdLess::operator()(Unit a, Unit b) const { return a->getID() < b->getID(); }

const Unitset Unitset::none;

Position Unitset::getPosition() const {
  if (empty()) return Positions::Invalid;
  long long x = 0;
  long long y = 0;
  for (Unit u : *this) {
    x += u->getPosition().x;
    y += u->getPosition().y;
  }
  const long long n = static_cast<long long>(size());
  return Position(static_cast<int>(x / n), static_cast<int>(y / n));
}

Unitset Unitset::getUnitsInRadius(int radius, const UnitFilter& pred) const {
  Unitset out;
  for (Unit u : *this) {
    for (Unit v : u->getUnitsInRadius(radius, pred)) out.insert(v);
  }
  return out;
}

Unit Unitset::getClosestUnit(const UnitFilter& pred, int radius) const {
  if (empty() || BroodwarPtr == nullptr) return nullptr;
  return BroodwarPtr->getClosestUnit(getPosition(), pred, radius);
}

bool Unitset::gather(Unit target, bool shiftQueueCommand) const {
  bool any = false;
  for (Unit u : *this) any = u->gather(target, shiftQueueCommand) || any;
  return any;
}

bool Unitset::build(UnitType type, TilePosition target) const {
  for (Unit u : *this) {
    if (u->build(type, target)) return true;
  }
  return false;
}

bool Unitset::train(UnitType type) const {
  bool any = false;
  for (Unit u : *this) any = u->train(type) || any;
  return any;
}

bool Unitset::stop(bool shiftQueueCommand) const {
  bool any = false;
  for (Unit u : *this) any = u->stop(shiftQueueCommand) || any;
  return any;
}

}  // namespace BWAPI
