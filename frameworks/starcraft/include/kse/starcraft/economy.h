// Economy helpers for bots and the generated glue: queries and commands over the public BWAPI 4.x API only,
// so they compile unchanged against the real BWAPI 4.2-4.4 headers and against kse's stand-in.
#pragma once

#include <BWAPI.h>

namespace kse {
namespace starcraft {

/// Our player, or nullptr before the game starts (or in a replay).
inline BWAPI::Player Self() { return BWAPI::Broodwar->self(); }

inline int Minerals() { return Self() != nullptr ? Self()->minerals() : 0; }
inline int Gas() { return Self() != nullptr ? Self()->gas() : 0; }
inline int FrameCount() { return BWAPI::Broodwar->getFrameCount(); }

/// Supply as the game shows it (BWAPI counts half-units: an SCV needs 2 there, 1 here).
inline int SupplyUsed() { return Self() != nullptr ? Self()->supplyUsed() / 2 : 0; }
inline int SupplyTotal() { return Self() != nullptr ? Self()->supplyTotal() / 2 : 0; }
inline int SupplyLeft() { return SupplyTotal() - SupplyUsed(); }

inline bool IsOurCompletedWorker(BWAPI::Unit u) {
  return u->exists() && u->isCompleted() && u->getType().isWorker();
}

/// Completed workers we own.
inline int WorkerCount() {
  int n = 0;
  if (Self() == nullptr) return 0;
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (IsOurCompletedWorker(u)) ++n;
  }
  return n;
}

/// Completed workers we own that stand idle.
inline int IdleWorkers() {
  int n = 0;
  if (Self() == nullptr) return 0;
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (IsOurCompletedWorker(u) && u->isIdle()) ++n;
  }
  return n;
}

/// Sends every idle worker to work: cargo back to the depot, else to the closest mineral field.
/// Returns how many were ordered. (The thesis bot: "if we find idle workers we order them to go to work".)
inline int GatherIdleWorkers() {
  int n = 0;
  if (Self() == nullptr) return 0;
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (!IsOurCompletedWorker(u) || !u->isIdle()) continue;
    if (u->isCarryingMinerals() || u->isCarryingGas()) {
      if (u->returnCargo()) ++n;
    } else if (BWAPI::Unit field = u->getClosestUnit(BWAPI::Filter::IsMineralField)) {
      if (u->gather(field)) ++n;
    }
  }
  return n;
}

/// Workers in training at our depots.
inline int WorkersInTraining() {
  int n = 0;
  if (Self() == nullptr) return 0;
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (!u->getType().isResourceDepot()) continue;
    for (BWAPI::UnitType t : u->getTrainingQueue()) {
      if (t.isWorker()) ++n;
    }
  }
  return n;
}

/// Queues one worker at an idle completed depot; true if one was ordered.
inline bool TrainWorker() {
  if (Self() == nullptr) return false;
  const BWAPI::UnitType worker = Self()->getRace().getWorker();
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (!u->getType().isResourceDepot() || !u->isCompleted() || u->isTraining()) continue;
    if (u->train(worker)) return true;
  }
  return false;
}

/// Supply (as the game shows it) that supply providers under construction, or about to be, will add.
inline int PendingSupply() {
  int n = 0;
  if (Self() == nullptr) return 0;
  const BWAPI::UnitType provider = Self()->getRace().getSupplyProvider();
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (u->getType() == provider && !u->isCompleted()) n += provider.supplyProvided() / 2;
    if (u->getType().isWorker() && u->getBuildType() == provider && u->getBuildUnit() == nullptr) {
      n += provider.supplyProvided() / 2;
    }
  }
  return n;
}

/// Orders one worker to build a supply provider near our start location; true if one was ordered.
/// Prefers a worker that is mining and carries nothing, as players do.
inline bool BuildSupply() {
  if (Self() == nullptr) return false;
  const BWAPI::UnitType provider = Self()->getRace().getSupplyProvider();
  if (Self()->minerals() < provider.mineralPrice() || Self()->gas() < provider.gasPrice()) return false;
  BWAPI::Unit builder = nullptr;
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (!IsOurCompletedWorker(u) || u->isConstructing()) continue;
    if (builder == nullptr || (u->isGatheringMinerals() && !u->isCarryingMinerals())) builder = u;
    if (u->isGatheringMinerals() && !u->isCarryingMinerals()) break;
  }
  if (builder == nullptr) return false;
  const BWAPI::TilePosition where = BWAPI::Broodwar->getBuildLocation(provider, Self()->getStartLocation());
  if (!where.isValid()) return false;
  return builder->build(provider, where);
}

/// True when a completed depot of ours is free and a worker is affordable within the supply we have.
inline bool CanTrainWorker() {
  if (Self() == nullptr) return false;
  const BWAPI::UnitType worker = Self()->getRace().getWorker();
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (u->getType().isResourceDepot() && u->isCompleted() && !u->isTraining() && u->canTrain(worker)) return true;
  }
  return false;
}

/// Orders a worker to build a refinery on the geyser closest to our start; true if one was ordered.
inline bool BuildRefinery() {
  if (Self() == nullptr) return false;
  const BWAPI::UnitType refinery = Self()->getRace().getRefinery();
  if (Self()->minerals() < refinery.mineralPrice()) return false;
  const BWAPI::TilePosition where = BWAPI::Broodwar->getBuildLocation(refinery, Self()->getStartLocation());
  if (!where.isValid()) return false;
  for (BWAPI::Unit u : Self()->getUnits()) {
    if (IsOurCompletedWorker(u) && u->isGatheringMinerals() && !u->isCarryingMinerals()) return u->build(refinery, where);
  }
  return false;
}

/// Moves mineral workers to our completed refineries until each has `per_refinery`; returns how many moved.
inline int SendWorkersToGas(int per_refinery = 3) {
  int moved = 0;
  if (Self() == nullptr) return 0;
  for (BWAPI::Unit r : Self()->getUnits()) {
    if (!r->getType().isRefinery() || !r->isCompleted()) continue;
    int on_gas = 0;
    for (BWAPI::Unit u : Self()->getUnits()) {
      if (IsOurCompletedWorker(u) && u->isGatheringGas()) ++on_gas;
    }
    for (BWAPI::Unit u : Self()->getUnits()) {
      if (on_gas >= per_refinery) break;
      if (!IsOurCompletedWorker(u) || !u->isGatheringMinerals() || u->isCarryingMinerals()) continue;
      if (u->gather(r)) {
        ++on_gas;
        ++moved;
      }
    }
  }
  return moved;
}

/// A snapshot of the economy, taken by the glue before every step (the blackboard's `game`).
struct GameState {
  int frame = 0;
  int minerals = 0;
  int gas = 0;
  int supplyUsed = 0;  // as the game shows it
  int supplyTotal = 0;
  int supplyLeft = 0;
  int workers = 0;
  int idleWorkers = 0;
  int workersInTraining = 0;
  int pendingSupply = 0;

  static GameState Read() {
    GameState s;
    s.frame = FrameCount();
    s.minerals = Minerals();
    s.gas = Gas();
    s.supplyUsed = SupplyUsed();
    s.supplyTotal = SupplyTotal();
    s.supplyLeft = SupplyLeft();
    s.workers = WorkerCount();
    s.idleWorkers = IdleWorkers();
    s.workersInTraining = WorkersInTraining();
    s.pendingSupply = PendingSupply();
    return s;
  }
};

}  // namespace starcraft
}  // namespace kse
