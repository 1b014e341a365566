// The Filter:: predicates: each reads one property of a unit.
#include "BWAPI/Filters.h"

#include "BWAPI/Game.h"
#include "BWAPI/Player.h"
#include "BWAPI/Unit.h"

namespace BWAPI {
namespace Filter {

const PtrUnitFilter CanProduce = +[](Unit u) { return u->getType().canProduce(); };
const PtrUnitFilter IsResourceContainer = +[](Unit u) { return u->getType().isResourceContainer(); };
const PtrUnitFilter IsResourceDepot = +[](Unit u) { return u->getType().isResourceDepot(); };
const PtrUnitFilter IsRefinery = +[](Unit u) { return u->getType().isRefinery(); };
const PtrUnitFilter IsWorker = +[](Unit u) { return u->getType().isWorker(); };
const PtrUnitFilter IsBuilding = +[](Unit u) { return u->getType().isBuilding(); };
const PtrUnitFilter IsNeutral = +[](Unit u) { return u->getPlayer() != nullptr && u->getPlayer()->isNeutral(); };
const PtrUnitFilter IsMineralField = +[](Unit u) { return u->getType().isMineralField(); };
const PtrUnitFilter Exists = +[](Unit u) { return u->exists(); };
const PtrUnitFilter IsBeingConstructed = +[](Unit u) { return u->isBeingConstructed(); };
const PtrUnitFilter IsBeingGathered = +[](Unit u) { return u->isBeingGathered(); };
const PtrUnitFilter IsCarryingGas = +[](Unit u) { return u->isCarryingGas(); };
const PtrUnitFilter IsCarryingMinerals = +[](Unit u) { return u->isCarryingMinerals(); };
const PtrUnitFilter IsCarryingSomething = +[](Unit u) { return u->isCarryingGas() || u->isCarryingMinerals(); };
const PtrUnitFilter IsCompleted = +[](Unit u) { return u->isCompleted(); };
const PtrUnitFilter IsConstructing = +[](Unit u) { return u->isConstructing(); };
const PtrUnitFilter IsGatheringGas = +[](Unit u) { return u->isGatheringGas(); };
const PtrUnitFilter IsGatheringMinerals = +[](Unit u) { return u->isGatheringMinerals(); };
const PtrUnitFilter IsIdle = +[](Unit u) { return u->isIdle(); };
const PtrUnitFilter IsMoving = +[](Unit u) { return u->isMoving(); };
const PtrUnitFilter IsTraining = +[](Unit u) { return u->isTraining(); };
const PtrUnitFilter IsPowered = +[](Unit u) { return u->isPowered(); };
const PtrUnitFilter IsEnemy = +[](Unit u) {
  return BroodwarPtr != nullptr && BroodwarPtr->self() != nullptr && BroodwarPtr->self()->isEnemy(u->getPlayer());
};
const PtrUnitFilter IsAlly = +[](Unit u) {
  return BroodwarPtr != nullptr && BroodwarPtr->self() != nullptr && BroodwarPtr->self()->isAlly(u->getPlayer());
};
const PtrUnitFilter IsOwned = +[](Unit u) { return BroodwarPtr != nullptr && u->getPlayer() == BroodwarPtr->self(); };

const PtrIntCompareUnitFilter HP = +[](Unit u) { return u->getHitPoints(); };
const PtrIntCompareUnitFilter MineralPrice = +[](Unit u) { return u->getType().mineralPrice(); };
const PtrIntCompareUnitFilter GasPrice = +[](Unit u) { return u->getType().gasPrice(); };
const PtrIntCompareUnitFilter SupplyRequired = +[](Unit u) { return u->getType().supplyRequired(); };
const PtrIntCompareUnitFilter SupplyProvided = +[](Unit u) { return u->getType().supplyProvided(); };
const PtrIntCompareUnitFilter Resources = +[](Unit u) { return u->getResources(); };
const PtrIntCompareUnitFilter RemainingBuildTime = +[](Unit u) { return u->getRemainingBuildTime(); };
const PtrIntCompareUnitFilter RemainingTrainTime = +[](Unit u) { return u->getRemainingTrainTime(); };
const CompareFilter<Unit, UnitType, UnitType (*)(Unit)> GetType = +[](Unit u) { return u->getType(); };
const CompareFilter<Unit, Player, Player (*)(Unit)> GetPlayer = +[](Unit u) { return u->getPlayer(); };

}  // namespace Filter
}  // namespace BWAPI
