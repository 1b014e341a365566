// simulator_test.cc: wumpsim's options, lifecycle, move limit, averages and -quiet output.
#include "simulator.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using wumpus::Options;

// Records every call; plays `plan` over and over, one action per Process().
struct Log {
  int constructed = 0;
  int initialized = 0;
  int processed = 0;
  std::vector<int> scores;
};

class ScriptAgent final : public wumpus::AgentHandle {
 public:
  ScriptAgent(Log* log, std::vector<Action> plan, int stop_after = -1)
      : log_(log), plan_(std::move(plan)), stop_after_(stop_after) {
    ++log_->constructed;
  }
  void Initialize() override {
    ++log_->initialized;
    next_ = 0;
  }
  Action Process(Percept& /*percept*/) override {
    if (log_->processed++ == stop_after_) wumpus::RequestStop();
    const Action action = plan_[next_ % plan_.size()];
    ++next_;
    return action;
  }
  void GameOver(int score) override { log_->scores.push_back(score); }

 private:
  Log* log_;
  std::vector<Action> plan_;
  int stop_after_;
  size_t next_ = 0;
};

std::string RunSim(const Options& options, Log* log, const std::vector<Action>& plan,
                int stop_after = -1) {
  std::ostringstream out;
  const int status = wumpus::RunTrials(
      options,
      [&] { return std::unique_ptr<wumpus::AgentHandle>(new ScriptAgent(log, plan, stop_after)); },
      out);
  EXPECT_EQ(status, 0);
  return out.str();
}

Options SampleWorld() {
  Options options;
  options.world_file = WUMPUS_RECORDED "/testworld.txt";
  options.quiet = true;
  return options;
}

bool Parse(std::vector<const char*> args, Options* options, std::string* error) {
  args.insert(args.begin(), "wumpsim");
  return wumpus::ParseOptions(static_cast<int>(args.size()), args.data(), options, error);
}

TEST(WumpusOptions, DefaultsAreTheOriginals) {
  Options options;
  std::string error;
  ASSERT_TRUE(Parse({}, &options, &error));
  EXPECT_EQ(options.size, 4);
  EXPECT_EQ(options.trials, 1);
  EXPECT_EQ(options.tries, 1);
  EXPECT_FALSE(options.seed_set);
  EXPECT_TRUE(options.world_file.empty());
  EXPECT_FALSE(options.quiet);
}

TEST(WumpusOptions, EveryOptionIsRead) {
  Options options;
  std::string error;
  ASSERT_TRUE(Parse({"-size", "6", "-trials", "7", "-tries", "3", "-seed", "42", "-world", "w.txt",
                     "-quiet"},
                    &options, &error))
      << error;
  EXPECT_EQ(options.size, 6);
  EXPECT_EQ(options.trials, 7);
  EXPECT_EQ(options.tries, 3);
  EXPECT_TRUE(options.seed_set);
  EXPECT_EQ(options.seed, 42u);
  EXPECT_EQ(options.world_file, "w.txt");
  EXPECT_TRUE(options.quiet);
}

TEST(WumpusOptions, SizeIsClampedToTwoAndCappedAtAThousand) {
  Options options;
  std::string error;
  ASSERT_TRUE(Parse({"-size", "1"}, &options, &error));
  EXPECT_EQ(options.size, 2);
  EXPECT_FALSE(Parse({"-size", "1001"}, &options, &error));
  EXPECT_EQ(error, "option -size must be at most 1000, got 1001");
}

TEST(WumpusOptions, BadOptionsAndValuesAreErrors) {
  Options options;
  std::string error;
  EXPECT_FALSE(Parse({"-foo"}, &options, &error));
  EXPECT_EQ(error, "unknown option -foo");
  EXPECT_FALSE(Parse({"-trials", "3", "-seed"}, &options, &error));
  EXPECT_EQ(error, "option -seed needs a value");
  EXPECT_FALSE(Parse({"-tries", "2x"}, &options, &error));
  EXPECT_EQ(error, "option -tries needs an integer value, got '2x'");
  EXPECT_FALSE(Parse({"-trials", "99999999999"}, &options, &error));
  EXPECT_EQ(error, "option -trials needs an integer value, got '99999999999'");
}

TEST(WumpusSimulator, NewAgentPerTrialAndInitializePerTry) {
  Log log;
  Options options = SampleWorld();
  options.trials = 3;
  options.tries = 2;
  RunSim(options, &log, {CLIMB});
  EXPECT_EQ(log.constructed, 3);
  EXPECT_EQ(log.initialized, 6);
  EXPECT_EQ(log.scores, std::vector<int>(6, -1));
}

TEST(WumpusSimulator, QuietPrintsOnlyTheSummaryLines) {
  Log log;
  Options options = SampleWorld();
  options.tries = 2;
  const std::string out = RunSim(options, &log,
                              {GOFORWARD, TURNLEFT, GOFORWARD, GOFORWARD, GRAB, TURNLEFT,
                               TURNLEFT, GOFORWARD, GOFORWARD, TURNRIGHT, GOFORWARD, CLIMB});
  EXPECT_EQ(out,
            "Trial 1, Try 1 complete: Score = 988\n"
            "Trial 1, Try 2 complete: Score = 988\n"
            "Trial 1 complete: Average score for trial = 988\n"
            "All trials completed: Average score for all trials = 988\n");
}

TEST(WumpusSimulator, SamplePlansScoreAsInTheSpec) {
  Log win;
  RunSim(SampleWorld(), &win,
      {GOFORWARD, TURNLEFT, GOFORWARD, GOFORWARD, GRAB, TURNLEFT, TURNLEFT, GOFORWARD, GOFORWARD,
       TURNRIGHT, GOFORWARD, CLIMB});
  Log pit;
  RunSim(SampleWorld(), &pit, {GOFORWARD, GOFORWARD});
  Log climb;
  RunSim(SampleWorld(), &climb, {CLIMB});
  EXPECT_EQ(win.scores, std::vector<int>{988});
  EXPECT_EQ(pit.scores, std::vector<int>{-1002});
  EXPECT_EQ(climb.scores, std::vector<int>{-1});
}

TEST(WumpusSimulator, GameEndsAfterAThousandMoves) {
  Log log;
  const std::string out = RunSim(SampleWorld(), &log, {TURNLEFT});
  EXPECT_EQ(log.processed, 1000);
  EXPECT_EQ(log.scores, std::vector<int>{-1000});
  EXPECT_NE(out.find("Score = -1000\n"), std::string::npos);
}

TEST(WumpusSimulator, AveragesAreFloat32QuotientsOverAllTries) {
  // Trial 1 turns 112 times and climbs (-113), trials 2-13 climb (-1): -125/13, which float32
  // prints as -9.61539 (double would give -9.61538).
  Options options = SampleWorld();
  options.trials = 13;
  std::vector<Action> turns(112, TURNLEFT);
  turns.push_back(CLIMB);
  Log log;
  std::ostringstream out;
  wumpus::RunTrials(
      options,
      [&] {
        const bool first = log.constructed == 0;
        return std::unique_ptr<wumpus::AgentHandle>(
            new ScriptAgent(&log, first ? turns : std::vector<Action>{CLIMB}));
      },
      out);
  EXPECT_NE(out.str().find("Trial 1 complete: Average score for trial = -113\n"),
            std::string::npos);
  EXPECT_NE(out.str().find("Average score for all trials = -9.61539\n"), std::string::npos)
      << out.str();
}

TEST(WumpusSimulator, ZeroOrNegativeCountsAverageLikeTheOriginal) {
  Log log;
  Options zero = SampleWorld();
  zero.trials = 0;
  EXPECT_EQ(RunSim(zero, &log, {CLIMB}),
            "All trials completed: Average score for all trials = -nan\n");
  Options negative = SampleWorld();
  negative.trials = -2;
  negative.tries = 3;
  EXPECT_EQ(RunSim(negative, &log, {CLIMB}),
            "All trials completed: Average score for all trials = -0\n");
  EXPECT_EQ(log.constructed, 0);
}

TEST(WumpusSimulator, StopRequestEndsTheRunWithoutTheAction) {
  Log log;
  Options options = SampleWorld();
  options.trials = 2;
  options.tries = 3;
  const std::string out = RunSim(options, &log, {TURNLEFT}, /*stop_after=*/2);
  EXPECT_EQ(out,
            "Trial 1, Try 1 complete: Score = -2\n"
            "Trial 1 complete: Average score for trial = -2\n"
            "All trials completed: Average score for all trials = -2\n");
  EXPECT_EQ(log.constructed, 1);
}

TEST(WumpusSimulator, BadWorldFileIsExitOneWithTheMessage) {
  Options options;
  options.world_file = "no/such/file.txt";
  std::ostringstream out;
  Log log;
  const int status = wumpus::RunTrials(
      options, [&] { return std::unique_ptr<wumpus::AgentHandle>(new ScriptAgent(&log, {CLIMB})); },
      out);
  EXPECT_EQ(status, 1);
  EXPECT_EQ(out.str(),
            "Welcome to the Wumpus World Simulator v3.2.  Happy hunting!\n\n"
            "Unable to open world file no/such/file.txt\n");
}

TEST(WumpusSimulator, SameSeedPlaysTheSameWorlds) {
  Options options;
  options.seed = 7;
  options.seed_set = true;
  options.trials = 20;
  Log a;
  Log b;
  const std::vector<Action> wander = {GOFORWARD, TURNLEFT, GOFORWARD, GOFORWARD, TURNRIGHT};
  options.quiet = false;
  const std::string first = RunSim(options, &a, wander);
  const std::string second = RunSim(options, &b, wander);
  EXPECT_EQ(first, second);
  EXPECT_EQ(a.scores, b.scores);
}

}  // namespace
