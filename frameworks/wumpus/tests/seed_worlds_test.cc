// seed_worlds_test.cc: rand()-drawn worlds equal the original's for seeds 1-20 (glibc only).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "WumpusWorld.h"

namespace {

std::string Square(const Location& l) {
  return "(" + std::to_string(l.X) + "," + std::to_string(l.Y) + ")";
}

// The same line format as worlds-glibc.txt: "wumpus (4,3) gold (2,4) pits (3,1) (3,3)".
std::string Describe(const WumpusWorld& world) {
  const WorldState& s = world.State();
  std::string text = "wumpus " + Square(s.wumpusLocation) + " gold " + Square(s.goldLocation) +
                     " pits";
  if (s.pitLocations.empty()) text += " none";
  for (const Location& pit : s.pitLocations) text += " " + Square(pit);
  return text;
}

TEST(WumpusSeedWorlds, MatchTheOriginalOnGlibc) {
#ifndef __GLIBC__
  GTEST_SKIP() << "the recorded worlds come from glibc's rand()";
#endif
  std::ifstream in(WUMPUS_RECORDED "/worlds-glibc.txt");
  ASSERT_TRUE(in.is_open());
  const std::regex size_line(R"(## size (\d+))");
  const std::regex seed_line(R"(seed (\d+): (.*))");
  const std::regex trial_line(R"(seed (\d+) trial (\d+): (.*))");
  int size = 0;
  int checked = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, size_line)) {
      size = std::stoi(m[1]);
    } else if (std::regex_match(line, m, seed_line)) {
      std::srand(static_cast<unsigned>(std::stoul(m[1])));
      EXPECT_EQ(Describe(WumpusWorld(size)), m[2].str()) << line;
      ++checked;
    } else if (std::regex_match(line, m, trial_line)) {
      // One rand() stream across trials: draw the earlier trials' worlds first.
      std::srand(static_cast<unsigned>(std::stoul(m[1])));
      for (int trial = 1; trial < std::stoi(m[2]); ++trial) WumpusWorld skipped(4);
      EXPECT_EQ(Describe(WumpusWorld(4)), m[3].str()) << line;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 28);  // 20 at size 4, 5 at size 5, 3 trials of one stream
}

}  // namespace
