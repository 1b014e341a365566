// world_rules_test.cc: every game rule of docs/wumpus-rules.md on small hand-made worlds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "WumpusWorld.h"

namespace {

WumpusWorld MakeWorld(int size, Location wumpus, Location gold, std::vector<Location> pits = {}) {
  WorldState layout;
  layout.worldSize = size;
  layout.wumpusLocation = wumpus;
  layout.goldLocation = gold;
  layout.pitLocations = pits;
  WumpusWorld world(layout);
  world.Initialize();
  return world;
}

void Play(WumpusWorld& world, const std::vector<Action>& plan) {
  for (Action action : plan) {
    ASSERT_FALSE(world.GameOver());
    world.ExecuteAction(action);
  }
}

// The sample world of docs/wumpus-rules.md: wumpus (1,3), gold (2,3), pits (3,1) (3,3) (4,4).
WumpusWorld SampleWorld() {
  return MakeWorld(4, {1, 3}, {2, 3}, {{3, 1}, {3, 3}, {4, 4}});
}

TEST(WumpusRules, TryStartsAtHomeFacingRightWithArrowAndNoGold) {
  WumpusWorld world = SampleWorld();
  const WorldState& s = world.State();
  EXPECT_EQ(s.agentLocation, Location(1, 1));
  EXPECT_EQ(s.agentOrientation, RIGHT);
  EXPECT_TRUE(s.agentHasArrow);
  EXPECT_FALSE(s.agentHasGold);
  EXPECT_TRUE(s.agentAlive);
  EXPECT_EQ(world.GetScore(), 0);
  EXPECT_FALSE(world.GameOver());
}

TEST(WumpusRules, ForwardMovesOneSquareInEachHeading) {
  WumpusWorld world = MakeWorld(4, {4, 4}, {4, 3});
  world.ExecuteAction(GOFORWARD);
  EXPECT_EQ(world.State().agentLocation, Location(2, 1));
  world.ExecuteAction(TURNLEFT);
  world.ExecuteAction(GOFORWARD);
  EXPECT_EQ(world.State().agentLocation, Location(2, 2));
  world.ExecuteAction(TURNLEFT);
  world.ExecuteAction(GOFORWARD);
  EXPECT_EQ(world.State().agentLocation, Location(1, 2));
  world.ExecuteAction(TURNLEFT);
  world.ExecuteAction(GOFORWARD);
  EXPECT_EQ(world.State().agentLocation, Location(1, 1));
  EXPECT_EQ(world.GetScore(), -7);
}

TEST(WumpusRules, TurnsCycleThroughTheFourHeadings) {
  WumpusWorld world = MakeWorld(4, {4, 4}, {4, 3});
  const Orientation left_turns[] = {UP, LEFT, DOWN, RIGHT};
  for (Orientation expected : left_turns) {
    world.ExecuteAction(TURNLEFT);
    EXPECT_EQ(world.State().agentOrientation, expected);
  }
  const Orientation right_turns[] = {DOWN, LEFT, UP, RIGHT};
  for (Orientation expected : right_turns) {
    world.ExecuteAction(TURNRIGHT);
    EXPECT_EQ(world.State().agentOrientation, expected);
  }
}

TEST(WumpusRules, ForwardIntoAWallBumpsAndStays) {
  WumpusWorld world = MakeWorld(2, {2, 2}, {1, 2});
  world.ExecuteAction(TURNRIGHT);  // facing DOWN at the bottom wall
  world.ExecuteAction(GOFORWARD);
  EXPECT_TRUE(world.GetPercept().Bump);
  EXPECT_EQ(world.State().agentLocation, Location(1, 1));
  world.ExecuteAction(TURNLEFT);  // RIGHT
  EXPECT_FALSE(world.GetPercept().Bump) << "Bump clears on every action";
  world.ExecuteAction(GOFORWARD);
  EXPECT_FALSE(world.GetPercept().Bump);
  world.ExecuteAction(GOFORWARD);  // right wall of a 2x2 world
  EXPECT_TRUE(world.GetPercept().Bump);
  EXPECT_EQ(world.State().agentLocation, Location(2, 1));
}

TEST(WumpusRules, BreezeOnlyNextToAPitNotDiagonally) {
  WumpusWorld world = MakeWorld(4, {4, 4}, {4, 3}, {{3, 2}});
  EXPECT_FALSE(world.GetPercept().Breeze);
  world.ExecuteAction(GOFORWARD);  // (2,1): diagonal to the pit
  EXPECT_FALSE(world.GetPercept().Breeze);
  world.ExecuteAction(GOFORWARD);  // (3,1): below the pit
  EXPECT_TRUE(world.GetPercept().Breeze);
  EXPECT_TRUE(world.State().agentAlive);
}

TEST(WumpusRules, StenchNextToTheWumpusAndTurnsKeepIt) {
  WumpusWorld world = MakeWorld(4, {3, 1}, {4, 3});
  world.ExecuteAction(GOFORWARD);
  EXPECT_TRUE(world.GetPercept().Stench);
  world.ExecuteAction(TURNLEFT);
  EXPECT_TRUE(world.GetPercept().Stench) << "turns keep the percepts";
  world.ExecuteAction(GOFORWARD);  // (2,2): diagonal
  EXPECT_FALSE(world.GetPercept().Stench);
}

TEST(WumpusRules, DeathInAPitCostsAThousand) {
  WumpusWorld world = SampleWorld();
  Play(world, {GOFORWARD, GOFORWARD});
  EXPECT_FALSE(world.State().agentAlive);
  EXPECT_TRUE(world.GameOver());
  EXPECT_EQ(world.GetScore(), -1002);
}

TEST(WumpusRules, DeathByTheLiveWumpus) {
  WumpusWorld world = SampleWorld();
  Play(world, {TURNLEFT, GOFORWARD, GOFORWARD});
  EXPECT_FALSE(world.State().agentAlive);
  EXPECT_TRUE(world.GameOver());
  EXPECT_EQ(world.GetScore(), -1003);
}

TEST(WumpusRules, DeadWumpusSquareIsSafeAndStillStinks) {
  WumpusWorld world = SampleWorld();
  Play(world, {TURNLEFT, SHOOT});
  EXPECT_TRUE(world.GetPercept().Scream);
  EXPECT_FALSE(world.State().wumpusAlive);
  Play(world, {GOFORWARD, GOFORWARD});
  EXPECT_TRUE(world.State().agentAlive);
  EXPECT_EQ(world.State().agentLocation, Location(1, 3));
  EXPECT_TRUE(world.GetPercept().Stench);
  world.ExecuteAction(GOFORWARD);  // (1,4) next to the dead wumpus
  EXPECT_TRUE(world.GetPercept().Stench);
}

TEST(WumpusRules, ShootAlongARowKillsAndScreamsOnlyOnThatStep) {
  WumpusWorld world = MakeWorld(5, {5, 1}, {2, 5});
  world.ExecuteAction(SHOOT);
  EXPECT_TRUE(world.GetPercept().Scream);
  EXPECT_FALSE(world.State().wumpusAlive);
  EXPECT_FALSE(world.State().agentHasArrow);
  EXPECT_EQ(world.GetScore(), -10);
  world.ExecuteAction(TURNLEFT);
  EXPECT_FALSE(world.GetPercept().Scream);
}

TEST(WumpusRules, ShootAlongAColumnKills) {
  WumpusWorld world = MakeWorld(5, {2, 5}, {5, 5});
  Play(world, {GOFORWARD, TURNLEFT, SHOOT});
  EXPECT_TRUE(world.GetPercept().Scream);
  EXPECT_FALSE(world.State().wumpusAlive);
}

TEST(WumpusRules, ShootMissesBehindAndBesideAndSpendsTheArrow) {
  WumpusWorld behind = MakeWorld(4, {1, 2}, {4, 4});
  Play(behind, {GOFORWARD, TURNLEFT, TURNLEFT, TURNLEFT, SHOOT});  // at (2,1) facing DOWN
  EXPECT_FALSE(behind.GetPercept().Scream);
  EXPECT_TRUE(behind.State().wumpusAlive);
  EXPECT_EQ(behind.GetScore(), -14);

  WumpusWorld beside = MakeWorld(4, {3, 2}, {4, 4});
  beside.ExecuteAction(SHOOT);  // facing RIGHT along row 1; the wumpus is in row 2
  EXPECT_FALSE(beside.GetPercept().Scream);
  EXPECT_TRUE(beside.State().wumpusAlive);
}

TEST(WumpusRules, SecondShotCostsOnlyTheAction) {
  WumpusWorld world = MakeWorld(4, {4, 4}, {4, 3});
  Play(world, {SHOOT, SHOOT});
  EXPECT_EQ(world.GetScore(), -11);
  EXPECT_FALSE(world.GetPercept().Scream);
}

TEST(WumpusRules, GrabTakesGoldOnlyOnItsSquare) {
  WumpusWorld world = SampleWorld();
  world.ExecuteAction(GRAB);
  EXPECT_FALSE(world.State().agentHasGold);
  Play(world, {GOFORWARD, TURNLEFT, GOFORWARD, GOFORWARD});
  EXPECT_TRUE(world.GetPercept().Glitter);
  world.ExecuteAction(GRAB);
  EXPECT_TRUE(world.State().agentHasGold);
  EXPECT_FALSE(world.GetPercept().Glitter);
}

TEST(WumpusRules, ClimbWorksOnlyAtHome) {
  WumpusWorld world = MakeWorld(4, {4, 4}, {4, 3});
  Play(world, {GOFORWARD, CLIMB});
  EXPECT_FALSE(world.GameOver());
  EXPECT_EQ(world.GetScore(), -2);
  Play(world, {TURNLEFT, TURNLEFT, GOFORWARD, CLIMB});
  EXPECT_TRUE(world.GameOver());
  EXPECT_TRUE(world.State().agentAlive);
  EXPECT_EQ(world.GetScore(), -6);
}

TEST(WumpusRules, SamplePlanWithTheGoldScores988) {
  WumpusWorld world = SampleWorld();
  Play(world, {GOFORWARD, TURNLEFT, GOFORWARD, GOFORWARD, GRAB, TURNLEFT, TURNLEFT, GOFORWARD,
              GOFORWARD, TURNRIGHT, GOFORWARD, CLIMB});
  EXPECT_TRUE(world.GameOver());
  EXPECT_EQ(world.GetScore(), 988);
}

TEST(WumpusRules, ClimbingAtOnceScoresMinusOne) {
  WumpusWorld world = SampleWorld();
  world.ExecuteAction(CLIMB);
  EXPECT_TRUE(world.GameOver());
  EXPECT_EQ(world.GetScore(), -1);
}

TEST(WumpusRules, ShotArrowAndDeathAddUp) {
  WumpusWorld world = SampleWorld();
  Play(world, {SHOOT, GOFORWARD, GOFORWARD});  // misses, then the pit at (3,1)
  EXPECT_EQ(world.GetScore(), -3 - 9 - 1000);
}

TEST(WumpusRules, InitializeRestoresTheWorldForTheNextTry) {
  WumpusWorld world = SampleWorld();
  Play(world, {TURNLEFT, SHOOT, GOFORWARD, TURNRIGHT, GOFORWARD, TURNLEFT, GOFORWARD, GRAB});
  ASSERT_TRUE(world.State().agentHasGold);
  world.Initialize();
  EXPECT_TRUE(world.State().wumpusAlive);
  EXPECT_FALSE(world.State().agentHasGold);
  EXPECT_TRUE(world.State().agentHasArrow);
  EXPECT_EQ(world.State().agentLocation, Location(1, 1));
  EXPECT_EQ(world.GetScore(), 0);
}

TEST(WumpusRules, RandomWorldNeverPutsWumpusGoldOrPitAtHome) {
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::srand(seed);
    WumpusWorld world(4);
    const WorldState& s = world.State();
    EXPECT_NE(s.wumpusLocation, Location(1, 1));
    EXPECT_NE(s.goldLocation, Location(1, 1));
    EXPECT_FALSE(world.PitAt(Location(1, 1)));
  }
}

}  // namespace
