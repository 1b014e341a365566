// A game in the BWAPI stand-in driven like a BWAPI host drives a bot: onStart, events, onFrame per frame, onEnd.
#pragma once

#include <map>
#include <string>

#include "BWAPI.h"
#include "mini_rts.h"

namespace kse {
namespace starcraft {

/// What the runner prints every interval: the economy at a glance.
struct Summary {
  int frame = 0;
  int minerals = 0;
  int gas = 0;
  int gathered_minerals = 0;
  int workers = 0;       // completed own workers
  int idle_workers = 0;  // ... standing idle
  int supply_used = 0;   // BWAPI's doubled units
  int supply_total = 0;
};

/// One line of the runner's table, supply shown as the game shows it (halved).
std::string FormatSummary(const Summary& s);
std::string SummaryHeader();

/// Owns a mini-RTS, makes it BWAPI::BroodwarPtr, and calls the bot's callbacks in BWAPI's order.
class Match {
 public:
  explicit Match(const BWAPI::Standin::MiniRtsOptions& options = BWAPI::Standin::MiniRtsOptions());
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  /// onStart, the initial units' onUnitDiscover/onUnitShow, then onFrame for frame 0.
  void Start(BWAPI::AIModule& bot);
  /// Advances one frame, delivers its events, then onFrame.
  void Step(BWAPI::AIModule& bot);
  void End(BWAPI::AIModule& bot, bool is_winner = false);
  Summary Summarize() const;
  BWAPI::Standin::MiniRts& game() { return rts_; }

 private:
  void Deliver(BWAPI::AIModule& bot);
  BWAPI::Standin::MiniRts rts_;
  BWAPI::Game* previous_;
};

/// Watches a game frame by frame for the outcome checks: idle workers and supply blocks.
class OutcomeMonitor {
 public:
  /// Call once per frame, after the bot's onFrame.
  void Observe(const BWAPI::Game& game);
  /// The most consecutive observed frames any one completed worker stood idle.
  int longest_idle() const { return longest_idle_; }
  /// The most consecutive frames the player could not afford the supply of one more worker.
  int longest_supply_block() const { return longest_block_; }
  int supply_blocked_frames() const { return blocked_frames_; }
  int max_workers() const { return max_workers_; }

 private:
  std::map<int, int> idle_run_;  // unit id -> frames idle so far
  int longest_idle_ = 0;
  int block_run_ = 0;
  int longest_block_ = 0;
  int blocked_frames_ = 0;
  int max_workers_ = 0;
};

/// The runner program's main: options --frames N --interval N --module LIB --quiet --timing --text.
/// factory may be null; then --module is required (the library's newAIModule and gameInit are used).
int RunHost(int argc, char** argv, BWAPI::AIModule* (*factory)());

}  // namespace starcraft
}  // namespace kse
