// Stand-in for BWAPI 4.x <BWAPI/Filters.h>: composable unit predicates (UnaryFilter, CompareFilter, Filter::*).
#pragma once

#include <functional>

#include "BWAPI/UnitType.h"

namespace BWAPI {

class UnitInterface;
using Unit = UnitInterface*;
class PlayerInterface;
using Player = PlayerInterface*;

/// A predicate over PType that composes with &&, || and !, like BWAPI's UnaryFilter.
template <class PType, class Container = std::function<bool(PType)>>
class UnaryFilter {
 public:
  /// Wraps any callable (a function, a lambda, another filter) or nullptr (matches everything).
  template <typename F>
  UnaryFilter(const F& predicate) : pred_(predicate) {}  // NOLINT: implicit like BWAPI

  template <typename F>
  UnaryFilter<PType> operator&&(const F& other) const {
    const UnaryFilter self = *this;
    return std::function<bool(PType)>([self, other](PType v) { return self(v) && other(v); });
  }
  template <typename F>
  UnaryFilter<PType> operator||(const F& other) const {
    const UnaryFilter self = *this;
    return std::function<bool(PType)>([self, other](PType v) { return self(v) || other(v); });
  }
  UnaryFilter<PType> operator!() const {
    if (!isValid()) return std::function<bool(PType)>();
    const UnaryFilter self = *this;
    return std::function<bool(PType)>([self](PType v) { return !self(v); });
  }

  bool operator()(PType v) const { return pred_(v); }
  bool isValid() const { return static_cast<bool>(pred_); }

 private:
  Container pred_;
};

/// A value of PType's (its type, its player, its resources ...) that comparisons turn into a filter.
template <class PType, class RType, class Container = std::function<RType(PType)>>
class CompareFilter {
 public:
  template <typename F>
  CompareFilter(const F& getter) : get_(getter) {}  // NOLINT: implicit like BWAPI

  UnaryFilter<PType> operator==(const RType& v) const { return Make([v](const RType& r) { return r == v; }); }
  UnaryFilter<PType> operator!=(const RType& v) const { return Make([v](const RType& r) { return r != v; }); }
  UnaryFilter<PType> operator<(const RType& v) const { return Make([v](const RType& r) { return r < v; }); }
  UnaryFilter<PType> operator<=(const RType& v) const { return Make([v](const RType& r) { return r <= v; }); }
  UnaryFilter<PType> operator>(const RType& v) const { return Make([v](const RType& r) { return r > v; }); }
  UnaryFilter<PType> operator>=(const RType& v) const { return Make([v](const RType& r) { return r >= v; }); }

  RType operator()(PType v) const { return get_(v); }

 private:
  template <typename Cmp>
  UnaryFilter<PType> Make(Cmp cmp) const {
    const Container get = get_;
    return std::function<bool(PType)>([get, cmp](PType u) { return cmp(get(u)); });
  }
  Container get_;
};

using UnitFilter = UnaryFilter<Unit>;
using PtrUnitFilter = UnaryFilter<Unit, bool (*)(Unit)>;
using PtrIntCompareUnitFilter = CompareFilter<Unit, int, int (*)(Unit)>;

namespace Filter {
extern const PtrUnitFilter CanProduce;
extern const PtrUnitFilter IsResourceContainer;
extern const PtrUnitFilter IsResourceDepot;
extern const PtrUnitFilter IsRefinery;
extern const PtrUnitFilter IsWorker;
extern const PtrUnitFilter IsBuilding;
extern const PtrUnitFilter IsNeutral;
extern const PtrUnitFilter IsMineralField;
extern const PtrUnitFilter Exists;
extern const PtrUnitFilter IsBeingConstructed;
extern const PtrUnitFilter IsBeingGathered;
extern const PtrUnitFilter IsCarryingGas;
extern const PtrUnitFilter IsCarryingMinerals;
extern const PtrUnitFilter IsCarryingSomething;
extern const PtrUnitFilter IsCompleted;
extern const PtrUnitFilter IsConstructing;
extern const PtrUnitFilter IsGatheringGas;
extern const PtrUnitFilter IsGatheringMinerals;
extern const PtrUnitFilter IsIdle;
extern const PtrUnitFilter IsMoving;
extern const PtrUnitFilter IsTraining;
extern const PtrUnitFilter IsPowered;
extern const PtrUnitFilter IsEnemy;
extern const PtrUnitFilter IsAlly;
extern const PtrUnitFilter IsOwned;
extern const PtrIntCompareUnitFilter HP;
extern const PtrIntCompareUnitFilter MineralPrice;
extern const PtrIntCompareUnitFilter GasPrice;
extern const PtrIntCompareUnitFilter SupplyRequired;
extern const PtrIntCompareUnitFilter SupplyProvided;
extern const PtrIntCompareUnitFilter Resources;
extern const PtrIntCompareUnitFilter RemainingBuildTime;
extern const PtrIntCompareUnitFilter RemainingTrainTime;
extern const CompareFilter<Unit, UnitType, UnitType (*)(Unit)> GetType;
extern const CompareFilter<Unit, Player, Player (*)(Unit)> GetPlayer;
}  // namespace Filter

}  // namespace BWAPI
