// simulator.h: wumpsim's options and its trial/try loop, for any Agent class.
#ifndef WUMPUS_SIMULATOR_H
#define WUMPUS_SIMULATOR_H

#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "Action.h"
#include "Percept.h"

namespace wumpus {

/// The original's version string and move limit (wumpsim.h of v3.2).
inline constexpr const char* kVersion = "3.2";
inline constexpr int kMaxMovesPerGame = 1000;

/// The command line of wumpsim.
struct Options {
  int size = 4;
  int trials = 1;
  int tries = 1;
  unsigned seed = 0;
  bool seed_set = false;
  std::string world_file;  ///< empty: random worlds
  bool quiet = false;      ///< print only the per-try, per-trial and final summary lines
};

/// Parses `-size N -trials N -tries N -seed N -world FILE -quiet`. On a bad option or a
/// missing or non-integer value, returns false and sets `error` to the message to print.
bool ParseOptions(int argc, const char* const* argv, Options* options, std::string* error);

/// What the loop needs from an agent; AgentAdapter wraps any class with the Agent interface.
class AgentHandle {
 public:
  virtual ~AgentHandle() = default;
  virtual void Initialize() = 0;
  virtual Action Process(Percept& percept) = 0;
  virtual void GameOver(int score) = 0;
};

template <typename AgentT>
class AgentAdapter final : public AgentHandle {
 public:
  void Initialize() override { agent_.Initialize(); }
  Action Process(Percept& percept) override { return agent_.Process(percept); }
  void GameOver(int score) override { agent_.GameOver(score); }

 private:
  AgentT agent_;
};

/// Makes the fresh agent of one trial.
using AgentFactory = std::function<std::unique_ptr<AgentHandle>()>;

/// Runs the trials as the original does (seeding rand(), a new world and agent per trial,
/// Initialize() per try, at most kMaxMovesPerGame moves, GameOver(score)) and prints to `out`.
/// Returns the process exit code: 0, or 1 after printing a world-file error.
int RunTrials(const Options& options, const AgentFactory& make_agent, std::ostream& out);

/// Called by an agent from Process() when it can go on no more (the keyboard agent at end of
/// input): the action it returns is not carried out, the try ends with the score so far, and
/// the run ends with the summaries of what was played.
void RequestStop();

/// The whole wumpsim program for the agent class `AgentT`.
template <typename AgentT>
int SimulatorMain(int argc, char** argv) {
  Options options;
  std::string error;
  if (!ParseOptions(argc, argv, &options, &error)) {
    std::cout << error << std::endl;
    return 1;
  }
  return RunTrials(
      options, [] { return std::unique_ptr<AgentHandle>(new AgentAdapter<AgentT>()); },
      std::cout);
}

}  // namespace wumpus

#endif  // WUMPUS_SIMULATOR_H
