// UnitInterface: BWAPI's per-unit queries and commands, answered from the mini-RTS state.
#include <climits>
#include <cmath>

#include "BWAPI/Game.h"
#include "BWAPI/Unit.h"
#include "mini_rts.h"

namespace BWAPI {
namespace {

using Standin::Order;

int Round(double v) { return static_cast<int>(std::lround(v)); }

int BoxGap(int a_lo, int a_hi, int b_lo, int b_hi) {
  if (a_hi < b_lo) return b_lo - a_hi;
  if (b_hi < a_lo) return a_lo - b_hi;
  return 0;
}

}  // namespace

bool UnitInterface::exists() const { return rts_->unit(id_).exists; }
Player UnitInterface::getPlayer() const { return rts_->player_ptr(rts_->unit(id_).player); }
UnitType UnitInterface::getType() const { return rts_->unit(id_).type; }
Position UnitInterface::getPosition() const { return Position(Round(rts_->unit(id_).x), Round(rts_->unit(id_).y)); }
TilePosition UnitInterface::getTilePosition() const { return TilePosition(getLeft() / 32, getTop() / 32); }
int UnitInterface::getLeft() const { return getPosition().x - getType().tileWidth() * 16; }
int UnitInterface::getTop() const { return getPosition().y - getType().tileHeight() * 16; }
int UnitInterface::getRight() const { return getPosition().x + getType().tileWidth() * 16 - 1; }
int UnitInterface::getBottom() const { return getPosition().y + getType().tileHeight() * 16 - 1; }
int UnitInterface::getHitPoints() const { return rts_->unit(id_).hit_points; }
int UnitInterface::getResources() const { return rts_->unit(id_).resources; }
int UnitInterface::getInitialResources() const { return rts_->unit(id_).initial_resources; }

int UnitInterface::getDistance(Position target) const {
  const int dx = BoxGap(getLeft(), getRight(), target.x, target.x);
  const int dy = BoxGap(getTop(), getBottom(), target.y, target.y);
  return Round(std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy));
}

int UnitInterface::getDistance(Unit target) const {
  if (target == nullptr) return INT_MAX;
  const int dx = BoxGap(getLeft(), getRight(), target->getLeft(), target->getRight());
  const int dy = BoxGap(getTop(), getBottom(), target->getTop(), target->getBottom());
  return Round(std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy));
}

int UnitInterface::getLastCommandFrame() const { return rts_->unit(id_).last_command_frame; }

UnitType UnitInterface::getBuildType() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.order == Order::kMoveToBuild || u.order == Order::kConstructing ? u.build_type : UnitTypes::None;
}

UnitType::list UnitInterface::getTrainingQueue() const { return rts_->unit(id_).queue; }

int UnitInterface::getRemainingBuildTime() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.completed ? 0 : u.remaining_build;
}

int UnitInterface::getRemainingTrainTime() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.queue.empty() ? 0 : u.train_left;
}

Unit UnitInterface::getBuildUnit() const { return rts_->unit_ptr(rts_->unit(id_).builder); }

Unit UnitInterface::getTarget() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.type.isWorker() && u.order != Order::kNone ? rts_->unit_ptr(u.target) : nullptr;
}

Position UnitInterface::getTargetPosition() const {
  const Standin::UnitState& u = rts_->unit(id_);
  if (u.order == Order::kMoveToBuild || u.order == Order::kConstructing) {
    return Position(u.build_tile.x * 32 + u.build_type.tileWidth() * 16,
                    u.build_tile.y * 32 + u.build_type.tileHeight() * 16);
  }
  if (Unit t = getTarget()) return t->getPosition();
  return getPosition();
}

Unitset UnitInterface::getUnitsInRadius(int radius, const UnitFilter& pred) const {
  Unitset out;
  for (Unit u : rts_->getAllUnits()) {
    if (u == this || (pred.isValid() && !pred(u))) continue;
    if (getDistance(u) > radius) continue;
    out.insert(u);
  }
  return out;
}

Unit UnitInterface::getClosestUnit(const UnitFilter& pred, int radius) const {
  Unit best = nullptr;
  int best_d = INT_MAX;
  for (Unit u : rts_->getAllUnits()) {
    if (u == this) continue;
    if (pred.isValid() && !pred(u)) continue;
    const int d = getDistance(u);
    if (d > radius || d >= best_d) continue;
    best = u;
    best_d = d;
  }
  return best;
}

bool UnitInterface::isBeingConstructed() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.exists && u.type.isBuilding() && !u.completed;
}

bool UnitInterface::isBeingGathered() const { return rts_->unit(id_).gatherer >= 0; }
bool UnitInterface::isCarryingGas() const { return rts_->unit(id_).carrying == 2; }
bool UnitInterface::isCarryingMinerals() const { return rts_->unit(id_).carrying == 1; }
bool UnitInterface::isCompleted() const { return rts_->unit(id_).completed; }

bool UnitInterface::isConstructing() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.exists && (u.order == Order::kMoveToBuild || u.order == Order::kConstructing ||
                      (u.type.isBuilding() && !u.completed));
}

namespace {
bool Harvesting(const Standin::MiniRts& rts, int id, bool minerals) {
  const Standin::UnitState& u = rts.unit(id);
  if (!u.exists || !u.type.isWorker()) return false;
  if (u.order == Order::kReturnCargo) return u.carrying == (minerals ? 1 : 2);
  if (u.order != Order::kMoveToMine && u.order != Order::kWaitToMine && u.order != Order::kMining) return false;
  if (u.target < 0) return minerals;
  const UnitType t = rts.unit(u.target).type;
  return minerals ? t.isMineralField() : t.isRefinery();
}
}  // namespace

bool UnitInterface::isGatheringGas() const { return Harvesting(*rts_, id_, false); }
bool UnitInterface::isGatheringMinerals() const { return Harvesting(*rts_, id_, true); }

bool UnitInterface::isIdle() const {
  const Standin::UnitState& u = rts_->unit(id_);
  if (!u.exists || !u.completed) return false;
  return u.order == Order::kNone && u.queue.empty();
}

bool UnitInterface::isMoving() const {
  const Order o = rts_->unit(id_).order;
  return o == Order::kMoveToMine || o == Order::kReturnCargo || o == Order::kMoveToBuild;
}

bool UnitInterface::isTraining() const { return !rts_->unit(id_).queue.empty(); }
bool UnitInterface::isVisible(Player) const { return exists(); }

bool UnitInterface::build(UnitType type, TilePosition target) { return rts_->Build(id_, type, target); }
bool UnitInterface::train(UnitType type) { return rts_->Train(id_, type); }
bool UnitInterface::stop(bool) { return rts_->Stop(id_); }
bool UnitInterface::gather(Unit target, bool) { return target != nullptr && rts_->Gather(id_, target->getID()); }
bool UnitInterface::returnCargo(bool) { return rts_->ReturnCargo(id_); }

bool UnitInterface::canCommand() const {
  const Standin::UnitState& u = rts_->unit(id_);
  return u.exists && u.completed && u.player == Standin::MiniRts::kSelf;
}

bool UnitInterface::canBuild(bool) const { return canCommand() && getType().isWorker(); }

bool UnitInterface::canBuild(UnitType uType, bool, bool) const {
  return canBuild(true) && uType.isBuilding() && uType.whatBuilds().first == getType() &&
         rts_->CanAfford(rts_->unit(id_).player, uType);
}

bool UnitInterface::canBuild(UnitType uType, TilePosition tilePos, bool, bool, bool) const {
  return canBuild(uType, true, true) && rts_->canBuildHere(tilePos, uType, rts_->unit_ptr(id_));
}

bool UnitInterface::canTrain(bool) const { return canCommand() && getType().canProduce(); }
bool UnitInterface::canTrain(UnitType uType, bool, bool) const { return rts_->CanTrain(id_, uType); }
bool UnitInterface::canGather(bool) const { return canCommand() && getType().isWorker(); }

bool UnitInterface::canGather(Unit targetUnit, bool, bool, bool) const {
  return targetUnit != nullptr && rts_->CanGatherFrom(id_, targetUnit->getID());
}

bool UnitInterface::canReturnCargo(bool) const { return canCommand() && rts_->unit(id_).carrying != 0; }

}  // namespace BWAPI
