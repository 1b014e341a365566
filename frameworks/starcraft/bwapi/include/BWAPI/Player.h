// Stand-in for BWAPI 4.x <BWAPI/Player.h>: PlayerInterface (Player is a pointer to it) over the mini-RTS.
#pragma once

#include <string>

#include "BWAPI/Position.h"
#include "BWAPI/Race.h"
#include "BWAPI/UnitType.h"
#include "BWAPI/Unitset.h"

namespace BWAPI {

namespace Standin {
class MiniRts;
}

/// A player: its resources, supply and units. Supply is in BWAPI's doubled units.
class PlayerInterface {
 public:
  PlayerInterface(Standin::MiniRts* rts, int id) : rts_(rts), id_(id) {}
  PlayerInterface(const PlayerInterface&) = delete;
  PlayerInterface& operator=(const PlayerInterface&) = delete;

  int getID() const { return id_; }
  std::string getName() const;
  const Unitset& getUnits() const;
  Race getRace() const;
  bool isAlly(Player player) const;
  bool isEnemy(Player player) const;
  bool isNeutral() const;
  TilePosition getStartLocation() const;
  bool isVictorious() const { return false; }
  bool isDefeated() const { return false; }
  bool leftGame() const { return false; }
  int minerals() const;
  int gas() const;
  int gatheredMinerals() const;
  int gatheredGas() const;
  int supplyTotal(Race race = Races::None) const;
  int supplyUsed(Race race = Races::None) const;
  /// Units of the type that exist or are in production (queued ones included).
  int allUnitCount(UnitType unit = UnitTypes::AllUnits) const;
  int completedUnitCount(UnitType unit = UnitTypes::AllUnits) const;
  int incompleteUnitCount(UnitType unit = UnitTypes::AllUnits) const;
  int deadUnitCount(UnitType unit = UnitTypes::AllUnits) const;

 private:
  Standin::MiniRts* rts_;
  int id_;
};

}  // namespace BWAPI
