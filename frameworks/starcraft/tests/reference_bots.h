// Hand-written reference bots (tests only): the thesis bot, a macro bot, and a bot that does nothing.
#pragma once

#include <BWAPI.h>

#include "kse/starcraft/economy.h"

namespace kse {
namespace starcraft {

/// The thesis behavior: "if we find idle workers we order them to go to work". Plain BWAPI, as a user writes it.
class ThesisBot : public BWAPI::AIModule {
 public:
  void onFrame() override {
    for (BWAPI::Unit u : BWAPI::Broodwar->self()->getUnits()) {
      if (!u->getType().isWorker() || !u->isCompleted() || !u->isIdle()) continue;
      if (BWAPI::Unit field = u->getClosestUnit(BWAPI::Filter::IsMineralField)) u->gather(field);
    }
  }
};

/// An economy bot: keeps workers busy every frame; every kPace frames trains a worker while it has fewer
/// than its target, and orders a supply depot when free plus pending supply falls to kSupplyMargin.
class MacroBot : public BWAPI::AIModule {
 public:
  static constexpr int kPace = 8;          // frames between decisions
  static constexpr int kSupplyMargin = 4;  // game supply
  explicit MacroBot(int target_workers = 40) : target_workers_(target_workers) {}

  void onFrame() override {
    GatherIdleWorkers();
    if (FrameCount() % kPace != 0) return;
    const bool need_supply = SupplyTotal() < 200 && SupplyLeft() + PendingSupply() <= kSupplyMargin;
    if (need_supply && BuildSupply()) return;
    const int depot_price = BWAPI::UnitTypes::Terran_Supply_Depot.mineralPrice();
    const int worker_price = BWAPI::UnitTypes::Terran_SCV.mineralPrice();
    if (need_supply && PendingSupply() == 0 && Minerals() < depot_price + worker_price) return;  // save up
    if (WorkerCount() + WorkersInTraining() < target_workers_) TrainWorker();
  }

 private:
  int target_workers_;
};

/// Does nothing: the negative control that shows the outcome checks can fail.
class NullBot : public BWAPI::AIModule {};

}  // namespace starcraft
}  // namespace kse
