// hunter_knowledge_test.cc: the hunter's inference, planning, risks and play over random worlds.
#include "hunter_knowledge.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <vector>

#include "WumpusWorld.h"

namespace {

using hunter::HunterKnowledge;

Percept Sense(bool stench, bool breeze, bool glitter = false, bool bump = false,
              bool scream = false) {
  return Percept(stench, breeze, glitter, bump, scream);
}

// The branch order of the statechart's Act (models/hunter/hunter.kse.yaml), to drive the knowledge
// in these tests; the statechart itself plays in tests/e2e_wumpus. `risks`: with its takeRisk
// branch; `*risked` says whether that branch chose the move.
Action Play(HunterKnowledge& k, bool risks = true, bool* risked = nullptr) {
  if (risked != nullptr) *risked = false;
  if (k.GlitterHere() && !k.HasGold()) return k.Grab();
  if (k.HasGold() && k.AtHome()) return k.Climb();
  if (k.HasGold()) return k.NextMoveHome();
  if (k.GoldWithinReach()) return k.NextGoldMove();
  if (k.SafeUnvisitedReachable()) return k.NextExploreMove();
  if (k.ShotWorthIt()) return k.NextShootMove();
  if (risks && k.RiskWorthIt()) {
    if (risked != nullptr) *risked = true;
    return k.NextRiskyMove();
  }
  return k.NextMoveHome();
}

TEST(HunterKnowledge, QuietStartMakesBothNeighboursSafe) {
  HunterKnowledge k(4);
  k.Update(Sense(false, false));
  EXPECT_TRUE(k.Safe(Location(2, 1)));
  EXPECT_TRUE(k.Safe(Location(1, 2)));
  EXPECT_FALSE(k.Safe(Location(2, 2))) << "nothing is known about a diagonal square";
  EXPECT_TRUE(k.SafeUnvisitedReachable());
  EXPECT_EQ(Play(k), GOFORWARD);
}

TEST(HunterKnowledge, BreezeAtHomeLeavesNothingSafeSoItClimbs) {
  HunterKnowledge k(4);
  k.Update(Sense(false, true));
  EXPECT_FALSE(k.PitFree(Location(2, 1)));
  EXPECT_FALSE(k.SafeUnvisitedReachable());
  EXPECT_FALSE(k.ShotWorthIt()) << "the arrow cannot clear a pit";
  EXPECT_EQ(Play(k), CLIMB);
}

TEST(HunterKnowledge, StenchAtHomeIsWorthAShotAndAMissLocatesTheWumpus) {
  HunterKnowledge k(4);
  k.Update(Sense(true, false));
  EXPECT_FALSE(k.WumpusLocated());
  EXPECT_TRUE(k.PitFree(Location(2, 1)));
  EXPECT_FALSE(k.Safe(Location(2, 1)));
  EXPECT_TRUE(k.ShotWorthIt());
  EXPECT_EQ(Play(k), SHOOT);  // already facing a candidate
  k.Update(Sense(true, false));  // no scream
  EXPECT_FALSE(k.HasArrow());
  EXPECT_TRUE(k.WumpusLocated());
  EXPECT_EQ(k.WumpusLocation(), Location(1, 2));
  EXPECT_TRUE(k.Safe(Location(2, 1)));
  EXPECT_FALSE(k.Safe(Location(1, 2)));
}

TEST(HunterKnowledge, ScreamMakesTheWumpusSquaresSafe) {
  HunterKnowledge k(4);
  k.Update(Sense(true, false));
  ASSERT_EQ(Play(k), SHOOT);
  k.Update(Sense(true, false, false, false, true));
  EXPECT_TRUE(k.WumpusDead());
  EXPECT_TRUE(k.Safe(Location(2, 1)));
  EXPECT_TRUE(k.Safe(Location(1, 2)));
  EXPECT_FALSE(k.ShotWorthIt());
}

TEST(HunterKnowledge, TwoStenchesLocateTheWumpusWithoutShooting) {
  HunterKnowledge k(4);
  k.Update(Sense(false, false));        // (1,1)
  ASSERT_EQ(Play(k), GOFORWARD);
  k.Update(Sense(true, false));         // (2,1) stinks: wumpus at (3,1) or (2,2)
  EXPECT_FALSE(k.WumpusLocated());
  // (1,1) has no stench, so (1,2) is wumpus-free; walk there via (1,1).
  EXPECT_TRUE(k.Safe(Location(1, 2)));
  EXPECT_TRUE(k.WumpusFree(Location(1, 2)));
  EXPECT_FALSE(k.WumpusFree(Location(2, 2)));
  EXPECT_FALSE(k.WumpusFree(Location(3, 1)));
}

TEST(HunterKnowledge, WumpusLocatedByStenchPattern) {
  HunterKnowledge k(4);
  k.Update(Sense(false, false));  // (1,1)
  k.Do(TURNLEFT);
  k.Update(Sense(false, false));
  k.Do(GOFORWARD);
  k.Update(Sense(true, false));  // (1,2) stinks: (1,3) or (2,2)
  k.Do(TURNRIGHT);
  k.Update(Sense(true, false));
  k.Do(TURNRIGHT);
  k.Update(Sense(true, false));
  k.Do(GOFORWARD);               // back at (1,1)
  k.Update(Sense(false, false));
  k.Do(TURNLEFT);
  k.Update(Sense(false, false));
  k.Do(GOFORWARD);               // (2,1) quiet: not (2,2)
  k.Update(Sense(false, false));
  EXPECT_EQ(k.Here(), Location(2, 1));
  EXPECT_TRUE(k.WumpusLocated());
  EXPECT_EQ(k.WumpusLocation(), Location(1, 3));
  EXPECT_TRUE(k.Safe(Location(2, 2)));
}

TEST(HunterKnowledge, BumpTeachesTheWorldSize) {
  HunterKnowledge k;  // size unknown
  EXPECT_EQ(k.WorldSize(), 0);
  k.Update(Sense(false, false));
  for (int i = 0; i < 2; ++i) {
    k.Do(GOFORWARD);
    k.Update(Sense(false, false));
  }
  EXPECT_EQ(k.Here(), Location(3, 1));
  EXPECT_TRUE(k.Safe(Location(4, 1))) << "may exist, and nothing there can kill";
  k.Do(GOFORWARD);
  k.Update(Sense(false, false, false, true));
  EXPECT_EQ(k.Here(), Location(3, 1));
  EXPECT_EQ(k.WorldSize(), 3);
  EXPECT_FALSE(k.Safe(Location(4, 1)));
}

TEST(HunterKnowledge, GrabsOnGlitterThenGoesHomeAndClimbs) {
  HunterKnowledge k(4);
  k.Update(Sense(false, false));
  ASSERT_EQ(Play(k), GOFORWARD);
  k.Update(Sense(false, false, true));  // gold at (2,1)
  EXPECT_TRUE(k.GlitterHere());
  EXPECT_EQ(Play(k), GRAB);
  k.Update(Sense(false, false));
  EXPECT_TRUE(k.HasGold());
  EXPECT_EQ(Play(k), TURNLEFT);  // turning back home: two turns, then forward
  k.Update(Sense(false, false));
  EXPECT_EQ(Play(k), TURNLEFT);
  k.Update(Sense(false, false));
  EXPECT_EQ(Play(k), GOFORWARD);
  k.Update(Sense(false, false));
  EXPECT_TRUE(k.AtHome());
  EXPECT_EQ(Play(k), CLIMB);
}

TEST(HunterKnowledge, MapSurvivesANewTryButTheArrowAndGoldReset) {
  HunterKnowledge k(4);
  k.Update(Sense(true, false));
  ASSERT_EQ(Play(k), SHOOT);
  k.Update(Sense(true, false));  // miss: wumpus at (1,2)
  k.StartTry();
  k.Update(Sense(true, false));
  EXPECT_TRUE(k.HasArrow());
  EXPECT_TRUE(k.WumpusLocated());
  EXPECT_EQ(k.WumpusLocation(), Location(1, 2));
  EXPECT_TRUE(k.Safe(Location(2, 1)));
}

TEST(HunterKnowledge, DeathRiskIsThePosteriorOfPitAndWumpus) {
  HunterKnowledge breeze(4);
  breeze.Update(Sense(false, true));
  // P(pit at (2,1) | a pit at (2,1) or (1,2)) = 0.2 / (1 - 0.8 * 0.8).
  EXPECT_NEAR(breeze.DeathRisk(Location(2, 1)), 0.2 / 0.36, 1e-9);
  HunterKnowledge stench(4);
  stench.Update(Sense(true, false));
  EXPECT_NEAR(stench.DeathRisk(Location(1, 2)), 0.5, 1e-9);
  HunterKnowledge both(4);
  both.Update(Sense(true, true));
  EXPECT_NEAR(both.DeathRisk(Location(2, 1)), 1 - (1 - 0.2 / 0.36) * 0.5, 1e-9);
  EXPECT_EQ(both.DeathRisk(Location(1, 1)), 0);
}

TEST(HunterKnowledge, NoRiskWithABreezeAtHome) {
  // Either neighbour holds a pit with 0.2 / 0.36 = 0.56: a step loses more than it can win.
  HunterKnowledge k(4);
  k.Update(Sense(false, true));
  EXPECT_FALSE(k.RiskWorthIt());
  EXPECT_EQ(Play(k), CLIMB);
}

// A cave where the safe squares run out at (3,3) (the wumpus at (2,1), pits at (3,1), (3,4) and
// (4,4), the gold at (4,1)): (4,2) and (4,3) are unproven with a pit chance of 0.2 each (the
// breezes around them have other explanations), worth a step by the expected score; the safe
// hunter climbs out. Neither holds a pit, so the risk costs nothing here but the walk.
TEST(HunterKnowledge, TakesACalculatedRiskWhenNothingSafeIsLeft) {
  WorldState layout;
  layout.worldSize = 4;
  layout.wumpusLocation = Location(2, 1);
  layout.goldLocation = Location(4, 1);
  layout.pitLocations = {Location(3, 1), Location(3, 4), Location(4, 4)};
  WumpusWorld world(layout);
  HunterKnowledge k;
  k.StartTry();
  int risky_steps = 0;
  for (int moves = 0; !world.GameOver() && moves < 1000; ++moves) {
    k.Update(world.GetPercept());
    bool risked = false;
    const Action action = Play(k, true, &risked);
    if (risked) {
      const HunterKnowledge::Risk risk = k.BestRisk();
      EXPECT_GT(risk.gain, 0);
      EXPECT_NEAR(risk.death, 0.2, 1e-9);
      EXPECT_TRUE(risk.square == Location(4, 2) || risk.square == Location(4, 3));
      if (action == GOFORWARD && k.Here() == Location(3, 3)) ++risky_steps;
    }
    world.ExecuteAction(action);
  }
  EXPECT_TRUE(world.State().agentAlive);
  EXPECT_FALSE(world.State().agentInCave);
  EXPECT_GE(risky_steps, 1);
}

TEST(HunterKnowledge, GoldSeenInOneTryIsFetchedDirectlyInTheNext) {
  HunterKnowledge k(4);
  k.Update(Sense(false, false));
  k.Do(GOFORWARD);
  k.Update(Sense(false, false));  // (2,1)
  k.Do(TURNLEFT);
  k.Update(Sense(false, false));
  k.Do(GOFORWARD);
  k.Update(Sense(false, false, true));  // gold at (2,2)
  ASSERT_TRUE(k.GoldLocated());
  k.StartTry();
  k.Update(Sense(false, false));
  EXPECT_EQ(k.GoldLocation(), Location(2, 2));
  EXPECT_FALSE(k.HasGold());
  EXPECT_EQ(Play(k), GOFORWARD);  // (1,2) is unvisited too, but the gold comes first
  k.Update(Sense(false, false));
  EXPECT_EQ(Play(k), TURNLEFT);
}

struct Tally {
  int games = 0;
  long long total = 0;
  int wins = 0;
  int deaths = 0;
  int unsafe_steps = 0;  // onto a square not proven safe, not chosen as a risk
  int risky_steps = 0;   // onto a square not proven safe, chosen as a risk worth it
};

// Plays `trials` random worlds from `seed` as `wumpsim -trials N -seed S` draws them, checking
// before every GOFORWARD that the hunter knew the square ahead was safe (or a wall), unless its
// takeRisk branch chose the step.
Tally PlayRandomWorlds(unsigned seed, int trials, int size_hint, int size = 4, bool risks = true) {
  Tally tally;
  std::srand(seed);
  for (int trial = 0; trial < trials; ++trial) {
    WumpusWorld world(size);
    HunterKnowledge k(size_hint);
    world.Initialize();
    k.StartTry();
    for (int moves = 0; !world.GameOver() && moves < 1000; ++moves) {
      k.Update(world.GetPercept());
      bool risked = false;
      const Action action = Play(k, risks, &risked);
      if (action == GOFORWARD) {
        const WorldState& s = world.State();
        Location ahead = s.agentLocation;
        if (s.agentOrientation == RIGHT) ++ahead.X;
        if (s.agentOrientation == UP) ++ahead.Y;
        if (s.agentOrientation == LEFT) --ahead.X;
        if (s.agentOrientation == DOWN) --ahead.Y;
        const bool inside = ahead.X >= 1 && ahead.Y >= 1 && ahead.X <= size && ahead.Y <= size;
        if (inside && !k.Safe(ahead)) ++(risked ? tally.risky_steps : tally.unsafe_steps);
      }
      world.ExecuteAction(action);
    }
    const int score = world.GetScore();
    ++tally.games;
    tally.total += score;
    if (!world.State().agentAlive) ++tally.deaths;
    if (world.State().agentHasGold && !world.State().agentInCave) ++tally.wins;
  }
  return tally;
}

// Worlds up to 6 x 6 keep the knowledge on a bitboard with searches by masks; the cell grid with
// the node-by-node search is the definition. Both play the same random games (the hunter's own
// moves and, in some games, random ones: bumps, shots and grabs anywhere) and must agree on every
// query, every square and every command, in every size, with and without risks.
TEST(HunterKnowledge, BoardAnswersExactlyAsTheGridOverRandomGames) {
  long long mismatches = 0;
  long long steps = 0;
  long long risky_states = 0;
  for (unsigned seed = 1; seed <= 150; ++seed) {
    std::srand(seed);
    const int size = 2 + static_cast<int>(seed % 6);  // 2..7: 7 leaves the board
    const bool told = seed % 5 == 0;
    // Risks (rollouts on copies, slow on the grid) in every tenth game: sizes 3, 5 and 7.
    const bool risks = seed % 10 == 1;
    const int random_percent = static_cast<int>(seed % 3) * 15;
    WumpusWorld world(size);
    HunterKnowledge board(told ? size : 0);
    HunterKnowledge grid(told ? size : 0);
    grid.UseGridOnly();
    unsigned dice = seed * 2654435761u;
    auto roll = [&dice](unsigned n) {
      dice = dice * 1103515245u + 12345u;
      return (dice >> 16) % n;
    };
    for (int attempt = 0; attempt < 3 && mismatches == 0; ++attempt) {
      world.Initialize();
      board.StartTry();
      grid.StartTry();
      for (int moves = 0; !world.GameOver() && moves < 200 && mismatches == 0; ++moves) {
        ++steps;
        const Percept percept = world.GetPercept();
        board.Update(percept);
        grid.Update(percept);
        const auto expect = [&](bool same, const char* what) {
          if (same) return;
          ++mismatches;
          ADD_FAILURE() << what << " differs: seed " << seed << ", try " << attempt << ", move "
                        << moves;
        };
        expect(board.WumpusLocated() == grid.WumpusLocated(), "WumpusLocated");
        expect(board.WumpusLocation() == grid.WumpusLocation(), "WumpusLocation");
        expect(board.GoldWithinReach() == grid.GoldWithinReach(), "GoldWithinReach");
        expect(board.SafeUnvisitedReachable() == grid.SafeUnvisitedReachable(),
               "SafeUnvisitedReachable");
        expect(board.ShotWorthIt() == grid.ShotWorthIt(), "ShotWorthIt");
        expect(board.WorldSize() == grid.WorldSize(), "WorldSize");
        for (int y = 0; y <= size + 1; ++y) {
          for (int x = 0; x <= size + 1; ++x) {
            const Location q(x, y);
            expect(board.Visited(q) == grid.Visited(q), "Visited");
            expect(board.PitFree(q) == grid.PitFree(q), "PitFree");
            expect(board.WumpusFree(q) == grid.WumpusFree(q), "WumpusFree");
            if (risks) expect(board.DeathRisk(q) == grid.DeathRisk(q), "DeathRisk");
          }
        }
        const Location target(1 + static_cast<int>(roll(static_cast<unsigned>(size))),
                              1 + static_cast<int>(roll(static_cast<unsigned>(size))));
        const auto same_command = [&](Action (HunterKnowledge::*command)(), const char* what) {
          HunterKnowledge b = board;
          HunterKnowledge g = grid;
          expect((b.*command)() == (g.*command)(), what);
        };
        same_command(&HunterKnowledge::NextExploreMove, "NextExploreMove");
        same_command(&HunterKnowledge::NextMoveHome, "NextMoveHome");
        same_command(&HunterKnowledge::NextShootMove, "NextShootMove");
        same_command(&HunterKnowledge::NextGoldMove, "NextGoldMove");
        if (risks) {
          expect(board.RiskWorthIt() == grid.RiskWorthIt(), "RiskWorthIt");
          if (board.RiskWorthIt()) ++risky_states;
          same_command(&HunterKnowledge::NextRiskyMove, "NextRiskyMove");
        }
        {
          HunterKnowledge b = board;
          HunterKnowledge g = grid;
          expect(b.NextStepOnto(target) == g.NextStepOnto(target), "NextStepOnto");
        }
        Action action;
        if (static_cast<int>(roll(100)) < random_percent) {
          action = static_cast<Action>(roll(5));  // anything but CLIMB
          board.Do(action);
          grid.Do(action);
        } else {
          action = Play(board, risks);
          expect(Play(grid, risks) == action, "Play");
        }
        world.ExecuteAction(action);
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(steps, 3000) << "the games must be long enough to say something";
  EXPECT_GT(risky_states, 0) << "some games must reach a risk worth taking";
}

// The hunter with its risks on the worlds of `wumpsim -trials 1000 -seed 1`: every step onto an
// unproven square is one the takeRisk branch chose by its expected score (so every death is such a
// step), and the average stays above a floor set a little below the measurement (see
// docs/frameworks/wumpus.md; the safe hunter alone scored 318.379 there).
constexpr double kAverageFloor = 320;  // measured 324.892

TEST(HunterPlay, ThousandSeed1WorldsOnlyChosenRisksAverageAboveFloor) {
  const Tally tally = PlayRandomWorlds(1, 1000, 0);
  const double average = static_cast<double>(tally.total) / tally.games;
  std::cout << "hunter (risks by expected score, size learned from bumps): 1000 worlds, seed 1: "
            << "average " << average << ", wins " << tally.wins << ", deaths " << tally.deaths
            << ", risky steps " << tally.risky_steps << "\n";
  EXPECT_EQ(tally.unsafe_steps, 0);
  EXPECT_LE(tally.deaths, tally.risky_steps);
  EXPECT_GT(tally.risky_steps, 0);
  EXPECT_GE(average, kAverageFloor);
}

TEST(HunterPlay, SafeOnlyNeverDiesAndKnowingTheSizeChangesLittle) {
  const Tally learned = PlayRandomWorlds(1, 1000, 0, 4, false);
  const Tally told = PlayRandomWorlds(1, 1000, 4, 4, false);
  EXPECT_EQ(learned.deaths, 0);
  EXPECT_EQ(learned.unsafe_steps + learned.risky_steps, 0);
  EXPECT_EQ(told.deaths, 0);
  EXPECT_EQ(told.wins, learned.wins) << "the size only saves bumps, it never proves a square";
  EXPECT_GE(told.total, learned.total);
}

TEST(HunterPlay, LaterTriesInTheSameWorldScoreAtLeastAsWell) {
  std::srand(5);
  long long first = 0;
  long long later = 0;
  for (int trial = 0; trial < 300; ++trial) {
    WumpusWorld world(4);
    HunterKnowledge k;
    for (int attempt = 0; attempt < 3; ++attempt) {
      world.Initialize();
      k.StartTry();
      for (int moves = 0; !world.GameOver() && moves < 1000; ++moves) {
        k.Update(world.GetPercept());
        world.ExecuteAction(Play(k, false));
      }
      (attempt == 0 ? first : later) += world.GetScore();
    }
  }
  EXPECT_GE(later / 2, first) << "the map, the gold's square and the wumpus's are kept";
}

TEST(HunterPlay, OnlyChosenRisksInOtherWorldSizes) {
  for (int size : {2, 3, 5, 8}) {
    const Tally tally = PlayRandomWorlds(7, 200, 0, size);
    EXPECT_EQ(tally.unsafe_steps, 0) << "size " << size;
    EXPECT_LE(tally.deaths, tally.risky_steps) << "size " << size;
    EXPECT_GT(tally.wins, 0) << "size " << size;
  }
}

}  // namespace
