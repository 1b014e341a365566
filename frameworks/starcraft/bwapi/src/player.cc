// PlayerInterface: resources, supply and unit counts of one player, read from the mini-RTS.
#include "BWAPI/Player.h"
#include "mini_rts.h"

namespace BWAPI {

std::string PlayerInterface::getName() const { return rts_->player_state(id_).name; }
const Unitset& PlayerInterface::getUnits() const { return rts_->player_state(id_).units; }
Race PlayerInterface::getRace() const { return rts_->player_state(id_).race; }
bool PlayerInterface::isAlly(Player player) const { return player == this; }
bool PlayerInterface::isEnemy(Player) const { return false; }  // the stand-in has no opponent
bool PlayerInterface::isNeutral() const { return rts_->player_state(id_).neutral; }
TilePosition PlayerInterface::getStartLocation() const { return rts_->player_state(id_).start; }
int PlayerInterface::minerals() const { return rts_->player_state(id_).minerals; }
int PlayerInterface::gas() const { return rts_->player_state(id_).gas; }
int PlayerInterface::gatheredMinerals() const { return rts_->player_state(id_).gathered_minerals; }
int PlayerInterface::gatheredGas() const { return rts_->player_state(id_).gathered_gas; }

int PlayerInterface::supplyTotal(Race race) const {
  if (race != Races::None && race != getRace()) return 0;
  return rts_->SupplyTotal(id_);
}

int PlayerInterface::supplyUsed(Race race) const {
  if (race != Races::None && race != getRace()) return 0;
  return rts_->player_state(id_).supply_used;
}

int PlayerInterface::allUnitCount(UnitType unit) const { return rts_->CountUnits(id_, unit, false, false); }
int PlayerInterface::completedUnitCount(UnitType unit) const { return rts_->CountUnits(id_, unit, true, false); }
int PlayerInterface::incompleteUnitCount(UnitType unit) const { return allUnitCount(unit) - completedUnitCount(unit); }

int PlayerInterface::deadUnitCount(UnitType unit) const {
  const std::vector<int>& dead = rts_->player_state(id_).dead;
  if (unit == UnitTypes::AllUnits) {
    int n = 0;
    for (int d : dead) n += d;
    return n;
  }
  const int i = unit.getID();
  return i >= 0 && static_cast<size_t>(i) < dead.size() ? dead[static_cast<size_t>(i)] : 0;
}

}  // namespace BWAPI
