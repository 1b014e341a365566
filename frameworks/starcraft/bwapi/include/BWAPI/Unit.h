// Stand-in for BWAPI 4.x <BWAPI/Unit.h>: UnitInterface (Unit is a pointer to it) over the mini-RTS.
#pragma once

#include "BWAPI/Filters.h"
#include "BWAPI/Position.h"
#include "BWAPI/UnitType.h"
#include "BWAPI/Unitset.h"

namespace BWAPI {

namespace Standin {
class MiniRts;
}

/// One unit of the game. Pointers stay valid for the whole game; exists() turns false on death.
class UnitInterface {
 public:
  UnitInterface(Standin::MiniRts* rts, int id) : rts_(rts), id_(id) {}
  UnitInterface(const UnitInterface&) = delete;
  UnitInterface& operator=(const UnitInterface&) = delete;

  int getID() const { return id_; }
  bool exists() const;
  Player getPlayer() const;
  UnitType getType() const;
  /// The centre of the unit, in pixels.
  Position getPosition() const;
  /// The top-left tile of the unit.
  TilePosition getTilePosition() const;
  int getLeft() const;
  int getTop() const;
  int getRight() const;
  int getBottom() const;
  int getHitPoints() const;
  int getResources() const;
  int getInitialResources() const;
  /// Edge-to-edge distance in pixels.
  int getDistance(Position target) const;
  int getDistance(Unit target) const;
  int getLastCommandFrame() const;
  UnitType getBuildType() const;
  UnitType::list getTrainingQueue() const;
  int getRemainingBuildTime() const;
  int getRemainingTrainTime() const;
  Unit getBuildUnit() const;
  Unit getTarget() const;
  Position getTargetPosition() const;

  Unitset getUnitsInRadius(int radius, const UnitFilter& pred = nullptr) const;
  Unit getClosestUnit(const UnitFilter& pred = nullptr, int radius = 999999) const;

  bool isBeingConstructed() const;
  bool isBeingGathered() const;
  bool isCarryingGas() const;
  bool isCarryingMinerals() const;
  bool isCompleted() const;
  bool isConstructing() const;
  bool isGatheringGas() const;
  bool isGatheringMinerals() const;
  bool isIdle() const;
  bool isInterruptible() const { return true; }
  bool isMoving() const;
  bool isTraining() const;
  bool isPowered() const { return true; }
  bool isVisible(Player player = nullptr) const;

  bool build(UnitType type, TilePosition target = TilePositions::None);
  bool train(UnitType type = UnitTypes::None);
  bool stop(bool shiftQueueCommand = false);
  bool gather(Unit target, bool shiftQueueCommand = false);
  bool returnCargo(bool shiftQueueCommand = false);

  bool canCommand() const;
  bool canBuild(bool checkCommandibility = true) const;
  bool canBuild(UnitType uType, bool checkCanIssueCommandType = true, bool checkCommandibility = true) const;
  bool canBuild(UnitType uType, TilePosition tilePos, bool checkTargetUnitType = true,
                bool checkCanIssueCommandType = true, bool checkCommandibility = true) const;
  bool canTrain(bool checkCommandibility = true) const;
  bool canTrain(UnitType uType, bool checkCanIssueCommandType = true, bool checkCommandibility = true) const;
  bool canGather(bool checkCommandibility = true) const;
  bool canGather(Unit targetUnit, bool checkCanTargetUnit = true, bool checkCanIssueCommandType = true,
                 bool checkCommandibility = true) const;
  bool canReturnCargo(bool checkCommandibility = true) const;

 private:
  Standin::MiniRts* rts_;
  int id_;
};

}  // namespace BWAPI
