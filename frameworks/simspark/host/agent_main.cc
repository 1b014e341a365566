// The SimSpark agent program: one behavior (from MakeAgentBehavior) per process.
#include <csignal>
#include <iostream>

#include "simspark/agent.h"

namespace {

// Set by SIGTERM/SIGINT: the agent ends its run at the next message (or within 0.2 s of silence)
// and still prints its figures; tools/team.sh stops a team this way.
std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

void RequestStop(int) { stop_requested.store(true); }

}  // namespace

int main(int argc, char** argv) {
  kse::simspark::AgentOptions options;
  bool help = false;
  std::string error;
  if (!kse::simspark::ParseAgentOptions(argc, argv, &options, &help, &error)) {
    std::cerr << argv[0] << ": " << error << "\n" << kse::simspark::AgentUsage(argv[0]);
    return 2;
  }
  if (help) {
    std::cout << kse::simspark::AgentUsage(argv[0]);
    return 0;
  }
  auto behavior = kse::simspark::MakeAgentBehavior();
  kse::simspark::AgentStats stats;
  struct sigaction action{};
  action.sa_handler = RequestStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
  int rc = kse::simspark::RunAgent(options, *behavior, &stats, &stop_requested);
  // Cycles count from the connection; "kickoff" says which cycle the game started in.
  std::cout << "cycles " << stats.cycles << " first_ball_seen " << stats.first_ball_seen_cycle
            << " reached_ball " << stats.reached_ball_cycle << " falls " << stats.falls
            << " kickoff " << stats.kickoff_cycle << " possession " << stats.possession_cycles
            << " ball_at_end " << stats.last_ball.distance
            << " pose " << stats.last_pose.x << "," << stats.last_pose.y << ","
            << stats.last_pose.heading << " end: " << stats.end_reason << "\n";
  // The team messages (P messages over say/hear): what was said, heard, decoded and rejected.
  std::cout << "radio " << stats.last_game.unum << ": " << stats.radio_text << "\n";
  return rc;
}
