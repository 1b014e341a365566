// Outcome checks: the reference bots run in the stand-in for N frames; the numbers come from measurement.
#include <gtest/gtest.h>

#include <BWAPI.h>

#include <functional>
#include <string>
#include <vector>

#include "match.h"
#include "reference_bots.h"

namespace kse {
namespace starcraft {
namespace {

// Thresholds the generated bots will be held to as well (see README.md for how they were chosen).
constexpr int kThesisFrames = 2400;    // 100 s of game time at 24 frames/s ("Fastest")
constexpr int kMacroFrames = 14400;    // 10 min
constexpr int kMaxIdleFrames = 24;     // no worker stands idle longer than 1 s
constexpr int kMacroWorkers = 40;      // the macro bot reaches this many workers within kMacroFrames
constexpr int kMaxSupplyBlock = 240;   // and is never supply-blocked for more than 10 s at a time

struct Outcome {
  Summary end;
  int longest_idle = 0;
  int longest_supply_block = 0;
  int supply_blocked_frames = 0;
  int worker_frame = -1;  // first frame with kMacroWorkers workers
  std::vector<std::string> table;
};

Outcome Play(BWAPI::AIModule& bot, int frames) {
  Outcome o;
  Match match;
  OutcomeMonitor monitor;
  match.Start(bot);
  monitor.Observe(match.game());
  for (int f = 1; f <= frames; ++f) {
    match.Step(bot);
    monitor.Observe(match.game());
    if (o.worker_frame < 0 && monitor.max_workers() >= kMacroWorkers) o.worker_frame = f;
    if (f % 240 == 0) o.table.push_back(FormatSummary(match.Summarize()));
  }
  match.End(bot);
  o.end = match.Summarize();
  o.longest_idle = monitor.longest_idle();
  o.longest_supply_block = monitor.longest_supply_block();
  o.supply_blocked_frames = monitor.supply_blocked_frames();
  return o;
}

TEST(BotsTest, ThesisBotNeverLeavesAWorkerIdleAndMines) {
  ThesisBot bot;
  const Outcome o = Play(bot, kThesisFrames);
  EXPECT_LE(o.longest_idle, kMaxIdleFrames);
  EXPECT_EQ(o.end.idle_workers, 0);
  EXPECT_EQ(o.end.workers, 4);  // it never trains
  EXPECT_GE(o.end.gathered_minerals, 600);  // four workers, 100 s
}

TEST(BotsTest, NullBotFailsTheIdleCheck) {
  NullBot bot;
  const Outcome o = Play(bot, 240);
  EXPECT_GT(o.longest_idle, kMaxIdleFrames);
  EXPECT_EQ(o.end.gathered_minerals, 0);
}

TEST(BotsTest, MacroBotReachesItsWorkersWithoutLongSupplyBlocks) {
  MacroBot bot(kMacroWorkers);
  const Outcome o = Play(bot, kMacroFrames);
  EXPECT_GE(o.end.workers, kMacroWorkers);
  EXPECT_GT(o.worker_frame, 0);
  EXPECT_LE(o.longest_supply_block, kMaxSupplyBlock);
  EXPECT_LE(o.longest_idle, kMaxIdleFrames);
  EXPECT_GT(o.end.supply_total, 20);
}

TEST(BotsTest, MacroBotWithoutSupplyBuildingGetsBlocked) {
  // The same bot with a supply margin that never triggers: the supply check must catch it.
  class NoSupplyBot : public BWAPI::AIModule {
    void onFrame() override {
      GatherIdleWorkers();
      if (FrameCount() % MacroBot::kPace == 0) TrainWorker();
    }
  } bot;
  const Outcome o = Play(bot, 4800);
  EXPECT_GT(o.longest_supply_block, kMaxSupplyBlock);
  EXPECT_EQ(o.end.supply_total, 20);
}

TEST(BotsTest, GamesAreDeterministic) {
  MacroBot a(kMacroWorkers);
  MacroBot b(kMacroWorkers);
  EXPECT_EQ(Play(a, 4800).table, Play(b, 4800).table);
}

}  // namespace
}  // namespace starcraft
}  // namespace kse
