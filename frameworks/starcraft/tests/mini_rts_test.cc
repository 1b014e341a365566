// The mini-RTS behind the BWAPI stand-in: start state, mining trips, training, building, supply, events.
#include <gtest/gtest.h>

#include <BWAPI.h>

#include "match.h"
#include "mini_rts.h"

namespace kse {
namespace starcraft {
namespace {

using BWAPI::Unit;
using BWAPI::UnitTypes::Terran_SCV;
using BWAPI::UnitTypes::Terran_Supply_Depot;
using BWAPI::Standin::GameEvent;
using BWAPI::Standin::MiniRts;
using BWAPI::Standin::MiniRtsOptions;

// Makes the game BWAPI::Broodwar for the test's lifetime, as a host does.
class MiniRtsTest : public ::testing::Test {
 protected:
  void Use(const MiniRtsOptions& o) {
    rts_ = std::make_unique<MiniRts>(o);
    BWAPI::BroodwarPtr = rts_.get();
  }
  void SetUp() override { Use(MiniRtsOptions()); }
  void TearDown() override { BWAPI::BroodwarPtr = nullptr; }

  std::vector<Unit> Workers() const {
    std::vector<Unit> out;
    for (Unit u : rts_->self()->getUnits()) {
      if (u->getType().isWorker()) out.push_back(u);
    }
    return out;
  }
  Unit CommandCenter() const {
    for (Unit u : rts_->self()->getUnits()) {
      if (u->getType().isResourceDepot()) return u;
    }
    return nullptr;
  }
  void Steps(int n) {
    for (int i = 0; i < n; ++i) rts_->Step();
  }

  std::unique_ptr<MiniRts> rts_;
};

TEST_F(MiniRtsTest, StartsWithCommandCenterFourIdleScvsFiftyMineralsAndTenSupply) {
  EXPECT_EQ(rts_->getFrameCount(), 0);
  EXPECT_EQ(rts_->self()->minerals(), 50);
  EXPECT_EQ(rts_->self()->gas(), 0);
  EXPECT_EQ(rts_->self()->supplyUsed(), 8);  // BWAPI's doubled units: 4 of 10
  EXPECT_EQ(rts_->self()->supplyTotal(), 20);
  ASSERT_EQ(Workers().size(), 4u);
  for (Unit w : Workers()) {
    EXPECT_TRUE(w->isIdle());
    EXPECT_TRUE(w->isCompleted());
    EXPECT_EQ(w->getPlayer(), rts_->self());
  }
  ASSERT_NE(CommandCenter(), nullptr);
  EXPECT_EQ(rts_->getMinerals().size(), 8u);
  EXPECT_EQ(rts_->getGeysers().size(), 1u);
  EXPECT_EQ(rts_->self()->getStartLocation(), CommandCenter()->getTilePosition());
  EXPECT_EQ(rts_->enemy(), nullptr);
}

TEST_F(MiniRtsTest, InitialUnitsAreDiscoveredAndShown) {
  const std::vector<GameEvent> events = rts_->TakeEvents();
  ASSERT_EQ(events.size(), 2 * rts_->getAllUnits().size());
  EXPECT_EQ(events[0].kind, GameEvent::Kind::kDiscover);
  EXPECT_EQ(events[1].kind, GameEvent::Kind::kShow);
  EXPECT_TRUE(rts_->TakeEvents().empty());
}

TEST_F(MiniRtsTest, GatheringWorkerMakesTripsOfEightMinerals) {
  Unit w = Workers()[0];
  Unit field = w->getClosestUnit(BWAPI::Filter::IsMineralField);
  ASSERT_NE(field, nullptr);
  ASSERT_TRUE(w->gather(field));
  EXPECT_FALSE(w->isIdle());
  EXPECT_TRUE(w->isGatheringMinerals());
  int first = -1;
  while (rts_->getFrameCount() < 2000 && first < 0) {
    rts_->Step();
    if (rts_->self()->gatheredMinerals() > 0) first = rts_->getFrameCount();
  }
  ASSERT_GT(first, 80);  // walking there, 80 frames of harvest, walking back
  EXPECT_LT(first, 200);
  EXPECT_EQ(rts_->self()->gatheredMinerals(), 8);
  EXPECT_EQ(rts_->self()->minerals(), 58);
  EXPECT_EQ(field->getResources(), 1500 - 8);
  Steps(1000);
  EXPECT_EQ(rts_->self()->gatheredMinerals() % 8, 0);
  EXPECT_GT(rts_->self()->gatheredMinerals(), 8 * 5);
  EXPECT_TRUE(w->isGatheringMinerals());
}

TEST_F(MiniRtsTest, MoreWorkersMineMoreUntilFieldsAreBusy) {
  auto income = [this](int workers) {
    MiniRtsOptions o;
    o.start_workers = workers;
    Use(o);
    for (Unit w : Workers()) w->gather(w->getClosestUnit(BWAPI::Filter::IsMineralField));
    Steps(2400);
    return rts_->self()->gatheredMinerals();
  };
  const int four = income(4);
  const int eight = income(8);
  const int thirty_two = income(32);
  EXPECT_GT(eight, four * 3 / 2);
  EXPECT_LT(thirty_two, eight * 4);  // eight fields saturate: one worker harvests a field at a time
}

TEST_F(MiniRtsTest, TrainingCostsMineralsAndSupplyAndTakesBuildTime) {
  Unit cc = CommandCenter();
  ASSERT_TRUE(cc->canTrain(Terran_SCV));
  ASSERT_TRUE(cc->train(Terran_SCV));
  EXPECT_EQ(rts_->self()->minerals(), 0);
  EXPECT_EQ(rts_->self()->supplyUsed(), 10);
  EXPECT_TRUE(cc->isTraining());
  EXPECT_FALSE(cc->isIdle());
  EXPECT_FALSE(cc->train(Terran_SCV));  // no minerals left
  EXPECT_EQ(rts_->self()->allUnitCount(Terran_SCV), 5);
  EXPECT_EQ(rts_->self()->completedUnitCount(Terran_SCV), 4);
  rts_->TakeEvents();
  Steps(Terran_SCV.buildTime() - 1);
  EXPECT_EQ(Workers().size(), 4u);
  rts_->Step();
  ASSERT_EQ(Workers().size(), 5u);
  const std::vector<GameEvent> events = rts_->TakeEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, GameEvent::Kind::kCreate);
  EXPECT_EQ(events[1].kind, GameEvent::Kind::kComplete);
  EXPECT_TRUE(events[1].unit->getType().isWorker());
  EXPECT_TRUE(events[1].unit->isIdle());
  EXPECT_FALSE(cc->isTraining());
}

TEST_F(MiniRtsTest, TrainingStopsAtTheSupplyLimit) {
  MiniRtsOptions o;
  o.start_minerals = 10000;
  Use(o);
  Unit cc = CommandCenter();
  int queued = 0;
  while (cc->train(Terran_SCV)) ++queued;
  EXPECT_EQ(queued, 5);  // the queue holds five
  Steps(Terran_SCV.buildTime());
  EXPECT_TRUE(cc->train(Terran_SCV));  // 4 + 5 + 1 = 10 of 10
  EXPECT_EQ(rts_->self()->supplyUsed(), rts_->self()->supplyTotal());
  Steps(Terran_SCV.buildTime());
  EXPECT_FALSE(cc->canTrain(Terran_SCV));
  EXPECT_FALSE(cc->train(Terran_SCV));
  EXPECT_FALSE(rts_->canMake(Terran_SCV));
}

TEST_F(MiniRtsTest, SupplyDepotIsBuiltByAWorkerAndAddsEightSupplyWhenDone) {
  MiniRtsOptions o;
  o.start_minerals = 100;
  Use(o);
  Unit w = Workers()[0];
  const BWAPI::TilePosition where = rts_->getBuildLocation(Terran_Supply_Depot, rts_->self()->getStartLocation());
  ASSERT_TRUE(where.isValid());
  ASSERT_TRUE(rts_->canBuildHere(where, Terran_Supply_Depot, w));
  ASSERT_TRUE(w->build(Terran_Supply_Depot, where));
  EXPECT_TRUE(w->isConstructing());
  EXPECT_EQ(w->getBuildType(), Terran_Supply_Depot);
  EXPECT_EQ(rts_->self()->minerals(), 100);  // paid when the worker places it
  rts_->TakeEvents();
  Unit depot = nullptr;
  for (int i = 0; i < 500 && depot == nullptr; ++i) {
    rts_->Step();
    for (const GameEvent& e : rts_->TakeEvents()) {
      if (e.kind == GameEvent::Kind::kCreate) depot = e.unit;
    }
  }
  ASSERT_NE(depot, nullptr);
  EXPECT_EQ(depot->getType(), Terran_Supply_Depot);
  EXPECT_EQ(depot->getTilePosition(), where);
  EXPECT_EQ(rts_->self()->minerals(), 0);
  EXPECT_TRUE(depot->isBeingConstructed());
  EXPECT_EQ(depot->getBuildUnit(), w);
  EXPECT_EQ(rts_->self()->incompleteUnitCount(Terran_Supply_Depot), 1);
  EXPECT_EQ(rts_->self()->supplyTotal(), 20);
  Steps(Terran_Supply_Depot.buildTime() - 1);
  EXPECT_FALSE(depot->isCompleted());
  rts_->Step();
  EXPECT_TRUE(depot->isCompleted());
  EXPECT_EQ(rts_->self()->supplyTotal(), 36);
  EXPECT_TRUE(w->isIdle());  // a finished SCV stands idle until told otherwise
  const std::vector<GameEvent> events = rts_->TakeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, GameEvent::Kind::kComplete);
}

TEST_F(MiniRtsTest, BuildingIsRefusedWithoutMineralsOrOnAnOccupiedTile) {
  Unit w = Workers()[0];
  const BWAPI::TilePosition where = rts_->getBuildLocation(Terran_Supply_Depot, rts_->self()->getStartLocation());
  EXPECT_FALSE(w->build(Terran_Supply_Depot, where));  // 50 of 100 minerals
  EXPECT_TRUE(w->isIdle());
  MiniRtsOptions o;
  o.start_minerals = 1000;
  Use(o);
  EXPECT_FALSE(rts_->canBuildHere(CommandCenter()->getTilePosition(), Terran_Supply_Depot));
  EXPECT_FALSE(Workers()[0]->build(Terran_Supply_Depot, CommandCenter()->getTilePosition()));
  EXPECT_FALSE(Workers()[0]->build(Terran_Supply_Depot, BWAPI::TilePositions::None));
  EXPECT_FALSE(CommandCenter()->build(Terran_Supply_Depot, where));  // only workers build
}

TEST_F(MiniRtsTest, ExhaustedMineralFieldIsDestroyedAndItsWorkerMovesOn) {
  MiniRtsOptions o;
  o.minerals_per_field = 16;
  Use(o);
  Unit w = Workers()[0];
  Unit field = w->getClosestUnit(BWAPI::Filter::IsMineralField);
  ASSERT_TRUE(w->gather(field));
  rts_->TakeEvents();
  bool destroyed = false;
  for (int i = 0; i < 1000 && !destroyed; ++i) {
    rts_->Step();
    for (const GameEvent& e : rts_->TakeEvents()) destroyed |= e.kind == GameEvent::Kind::kDestroy && e.unit == field;
  }
  ASSERT_TRUE(destroyed);
  EXPECT_FALSE(field->exists());  // the pointer stays valid
  EXPECT_EQ(rts_->getMinerals().size(), 7u);
  Steps(400);
  EXPECT_GT(rts_->self()->gatheredMinerals(), 16);
  EXPECT_TRUE(w->isGatheringMinerals());
}

TEST_F(MiniRtsTest, GasNeedsARefineryOnTheGeyser) {
  MiniRtsOptions o;
  o.start_minerals = 100;
  Use(o);
  Unit w = Workers()[0];
  Unit geyser = *rts_->getGeysers().begin();
  EXPECT_FALSE(w->gather(geyser));
  const BWAPI::TilePosition where = rts_->getBuildLocation(BWAPI::UnitTypes::Terran_Refinery, rts_->self()->getStartLocation());
  ASSERT_EQ(where, geyser->getTilePosition());
  ASSERT_TRUE(w->build(BWAPI::UnitTypes::Terran_Refinery, where));
  Steps(800);
  Unit refinery = nullptr;
  for (Unit u : rts_->self()->getUnits()) {
    if (u->getType().isRefinery()) refinery = u;
  }
  ASSERT_NE(refinery, nullptr);
  ASSERT_TRUE(refinery->isCompleted());
  ASSERT_TRUE(w->gather(refinery));
  EXPECT_TRUE(w->isGatheringGas());
  Steps(600);
  EXPECT_GT(rts_->self()->gas(), 0);
  EXPECT_EQ(rts_->self()->gas() % 8, 0);
}

TEST_F(MiniRtsTest, StopMakesAGatheringWorkerIdle) {
  Unit w = Workers()[0];
  ASSERT_TRUE(w->gather(w->getClosestUnit(BWAPI::Filter::IsMineralField)));
  Steps(10);
  ASSERT_TRUE(w->stop());
  EXPECT_TRUE(w->isIdle());
  EXPECT_FALSE(w->isGatheringMinerals());
}

TEST_F(MiniRtsTest, BroodwarStreamAndPrintfReachTheGameText) {
  BWAPI::Broodwar << "hello " << 42 << std::endl;
  BWAPI::Broodwar->printf("frame %d", BWAPI::Broodwar->getFrameCount());
  BWAPI::Broodwar->sendText("gg");
  ASSERT_EQ(rts_->text().size(), 3u);
  EXPECT_EQ(rts_->text()[0], "hello 42");
  EXPECT_EQ(rts_->text()[1], "frame 0");
  EXPECT_EQ(rts_->text()[2], "gg");
}

TEST_F(MiniRtsTest, PositionsConvertBetweenTilesAndPixels) {
  const BWAPI::TilePosition t(3, 4);
  EXPECT_EQ(BWAPI::Position(t), BWAPI::Position(96, 128));
  EXPECT_EQ(BWAPI::TilePosition(BWAPI::Position(100, 130)), t);
  EXPECT_TRUE(t.isValid());
  EXPECT_FALSE(BWAPI::TilePositions::None.isValid());
  EXPECT_EQ(BWAPI::Position(0, 0).getApproxDistance(BWAPI::Position(3, 4)), 5);
}

}  // namespace
}  // namespace starcraft
}  // namespace kse
