// BWAPI::Filter predicates and their composition with &&, || and !, and comparison filters.
#include <gtest/gtest.h>

#include <BWAPI.h>

#include "match.h"

namespace kse {
namespace starcraft {
namespace {

using namespace BWAPI::Filter;  // NOLINT: reads like bot code

int Count(const BWAPI::UnitFilter& f) {
  int n = 0;
  for (BWAPI::Unit u : BWAPI::Broodwar->getAllUnits()) n += f(u) ? 1 : 0;
  return n;
}

TEST(FiltersTest, SinglePredicatesSelectTheStartUnits) {
  Match match;
  EXPECT_EQ(Count(IsWorker), 4);
  EXPECT_EQ(Count(IsMineralField), 8);
  EXPECT_EQ(Count(IsResourceDepot), 1);
  EXPECT_EQ(Count(IsOwned), 5);
  EXPECT_EQ(Count(IsNeutral), 9);
  EXPECT_EQ(Count(IsResourceContainer), 9);
}

TEST(FiltersTest, FiltersComposeWithAndOrNot) {
  Match match;
  EXPECT_EQ(Count(IsWorker && IsIdle), 4);
  EXPECT_EQ(Count(IsOwned && !IsWorker), 1);
  EXPECT_EQ(Count(IsWorker || IsMineralField), 12);
  EXPECT_EQ(Count(IsOwned && IsBuilding && IsCompleted), 1);
  BWAPI::Unit w = *BWAPI::Broodwar->self()->getUnits().rbegin();
  ASSERT_TRUE(w->getType().isWorker());
  w->gather(w->getClosestUnit(IsMineralField));
  EXPECT_EQ(Count(IsWorker && IsIdle), 3);
  EXPECT_EQ(Count(IsGatheringMinerals), 1);
}

TEST(FiltersTest, ComparisonFiltersTestTypeResourcesAndPlayer) {
  Match match;
  EXPECT_EQ(Count(GetType == BWAPI::UnitTypes::Terran_SCV), 4);
  EXPECT_EQ(Count(GetType != BWAPI::UnitTypes::Terran_SCV), 10);
  EXPECT_EQ(Count(Resources >= 1500), 9);
  EXPECT_EQ(Count(Resources > 1500), 1);  // the geyser
  EXPECT_EQ(Count(GetPlayer == BWAPI::Broodwar->self()), 5);
  EXPECT_EQ(Count(IsWorker && (HP == BWAPI::UnitTypes::Terran_SCV.maxHitPoints())), 4);
}

TEST(FiltersTest, ClosestUnitHonoursTheFilterAndRadius) {
  Match match;
  BWAPI::Unit w = *BWAPI::Broodwar->self()->getUnits().rbegin();
  BWAPI::Unit field = w->getClosestUnit(IsMineralField);
  ASSERT_NE(field, nullptr);
  for (BWAPI::Unit other : BWAPI::Broodwar->getMinerals()) EXPECT_LE(w->getDistance(field), w->getDistance(other));
  EXPECT_EQ(w->getClosestUnit(IsMineralField, 1), nullptr);
  EXPECT_EQ(w->getClosestUnit(IsRefinery), nullptr);
  EXPECT_TRUE(w->getUnitsInRadius(64, IsWorker).size() >= 1u);
  EXPECT_EQ(BWAPI::Broodwar->getClosestUnit(w->getPosition(), IsWorker), w);
}

}  // namespace
}  // namespace starcraft
}  // namespace kse
