// A stand-in for rcssserver3d for tests: its protocol (framing, handshake, perception grammar and
// order, See every 3rd cycle, play modes, sync, beam, trainer commands) over planar kinematics.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "simspark/perception.h"

namespace kse::simspark {

struct StandinConfig {
  int agent_port = 0;          // 0: an ephemeral port on 127.0.0.1
  int trainer_port = 0;        // 0: ephemeral; -1: no trainer port
  bool sync = true;            // wait for every agent's (syn) before each cycle
  long max_cycles = 6000;      // stop (and close every connection) after this many cycles
  // ... or once the game has lasted this many cycles (perceptions from the kick-off's on; -1: no
  // such limit). A team's join takes a number of cycles that depends on the machine's load (the
  // server steps while a launcher waits for the next agent), so a limit counted from the start
  // made a game of varying length.
  long play_cycles = -1;
  double wall_timeout_s = 60;  // stop after this much real time whatever happens
  double cycle_ms = 0;         // least real time per cycle (20: real time; 0: free-running)
  long kickoff_after = -1;     // (kickOff Left) by itself this many cycles after the first init
  // ... counted instead from the init of this many agents: a second agent that joins after the
  // kick-off may no longer beam, and on a loaded machine it can join any number of cycles late.
  int kickoff_agents = 1;
  double kickoff_timeout = 15; // game seconds of KickOff_* before the referee drops the ball
  double half_time = 300;      // game seconds until GameOver
  bool stop_when_empty = true; // stop once every agent that came has left
  double start_now = 300.0;    // the server clock at start (the real one starts at a few hundred)
  struct KnockDown {
    int unum;
    long at_cycle;
    bool on_front;
    bool after_kickoff = false;  // at_cycle counts from kickoff_cycle() (at least 1)
  };
  std::vector<KnockDown> knock_downs;  // test hook: throw a robot to the ground
  double hear_range = 50;      // metres: a say is heard no farther away
  int hear_interval = 2;       // cycles: a player hears one message per speaking team this often
};

/// What a test can read about an agent after (or during) a run.
struct StandinAgentState {
  std::string team;
  int unum = 0;
  Side side = Side::kUnknown;
  double x = 0, y = 0, heading_deg = 0;
  bool fallen = false;
  int get_ups = 0;
  long perceptor_cycles = 0;
  std::vector<std::string> said;   // what it said that the server relayed, in order
  std::vector<long> said_cycles;   // the cycle each of those was applied in
  long says_rejected = 0;          // say commands dropped (too long, bad characters, not one atom)
  long heard = 0;                  // others' messages it heard
};

class StandinServer {
 public:
  explicit StandinServer(StandinConfig config);
  ~StandinServer();
  StandinServer(const StandinServer&) = delete;
  StandinServer& operator=(const StandinServer&) = delete;

  /// Binds the ports on 127.0.0.1. Then agent_port()/trainer_port() tell which.
  bool Listen(std::string* error);
  int agent_port() const;
  int trainer_port() const;

  /// Serves until a stop condition; returns why it stopped.
  std::string Run();
  /// Makes Run() return soon; safe from another thread.
  void RequestStop() { stop_.store(true); }
  /// How many agents have sent init so far; safe from another thread.
  int initialised_agents() const { return initialised_.load(); }
  /// Whether Run() has finished; safe from another thread.
  bool stopped() const { return stopped_.load(); }

  // Read these after Run() returned.
  long cycle() const;
  long kickoff_cycle() const;  // the first cycle in a mode after BeforeKickOff; -1: none
  PlayMode play_mode() const;
  double ball_x() const;
  double ball_y() const;
  bool ball_touched() const;
  std::vector<StandinAgentState> agents() const;  // every agent that ever initialised

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> stopped_{false};
  std::atomic<int> initialised_{0};
};

}  // namespace kse::simspark
