// The agent host: connects, does the scene/init handshake, and steps one behavior per cycle.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "simspark/blackboard_types.h"
#include "simspark/perception.h"
#include "simspark/team_messages.h"
#include "simspark/world_model.h"

namespace kse::simspark {

struct AgentOptions {
  std::string host = "127.0.0.1";
  int port = 3100;
  std::string team = "KSE";
  int unum = 0;  // 0: the server picks one
  bool beam = false;
  double beam_x = 0, beam_y = 0, beam_deg = 0;
  std::string scene = "rsg/agent/nao/nao.rsg";
  long max_cycles = 0;  // 0: until the server closes the connection
  int receive_timeout_ms = 10000;  // no message for this long ends the run
  std::string walk_params;  // "name=value,..." overrides of the gait (WalkGenerator::Params)
  int role = -1;            // the message role (P messages); -1: the unum
  int say_slots = TeamRadio::kDefaultSlots;  // turns of the team's say schedule (the team size)
  std::string ready_file;  // created once the server has taken our init (launchers wait for it)
  // Created once the (scene) message has gone out: a launcher holding the other agents of a
  // sync-mode server resumes them then (tools/team.sh; docs/frameworks/simspark.md).
  std::string connected_file;
  bool verbose = false;
};

/// Parses --host --port --team --unum --beam x,y,deg --cycles N --scene S --walk P --timeout S
/// --role N --say-slots N --ready-file PATH --connected-file PATH --verbose.
/// Returns false with a message (and usage) in `error`; `help` is set for --help.
bool ParseAgentOptions(int argc, const char* const* argv, AgentOptions* options, bool* help,
                       std::string* error);
std::string AgentUsage(const std::string& program);

/// What a behavior sees and writes each cycle.
struct AgentContext {
  const Perception& percept;
  const WorldModel& world;
  MotionRequest& motion;  // the output; it persists between cycles
  long cycle;
  TeamRadio& radio;  // P messages to and from the team mates (say/hear)
};

/// One behavior per process. A generated behavior plugs in through the profile's glue.
class AgentBehavior {
 public:
  virtual ~AgentBehavior() = default;
  virtual void Start(AgentContext& /*context*/) {}
  virtual void Step(AgentContext& context) = 0;
  virtual void Stop() {}
};

/// Defined by the glue of a generated behavior (or by a hand-written one) for the host program.
std::unique_ptr<AgentBehavior> MakeAgentBehavior();

/// Figures of one run, for tests and for the real-server report.
struct AgentStats {
  long cycles = 0;
  long kickoff_cycle = -1;        // first cycle in a playing mode (after the kick-off)
  long first_ball_seen_cycle = -1;
  long reached_ball_cycle = -1;   // first cycle with the ball within 0.3 m
  long possession_cycles = 0;    // cycles with the ball seen within 0.3 m (taken possession)
  int falls = 0;
  int parse_errors = 0;
  TeamRadio::Stats radio;         // the team messages said, heard, decoded, rejected
  std::string radio_text;         // the same as TeamRadio::StatsText()
  bool handshake_done = false;
  bool server_closed = false;     // the run ended because the server closed the connection
  std::string end_reason;
  SelfPose last_pose;
  BallPercept last_ball;
  GameInfo last_game;
};

/// Runs until the server closes, max_cycles, a timeout, or *stop becomes true.
/// Returns 0 on a clean end, 1 on a connection or protocol error.
int RunAgent(const AgentOptions& options, AgentBehavior& behavior, AgentStats* stats,
             const std::atomic<bool>* stop = nullptr);

}  // namespace kse::simspark
