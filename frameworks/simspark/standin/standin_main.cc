// The stand-in server program, for manual runs and script tests (kse_simspark_standin).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "standin/standin_server.h"

namespace {

const char kUsage[] =
    "usage: kse_simspark_standin [--port P] [--trainer-port P] [--cycles N] [--play-cycles N]\n"
    "                            [--kickoff-after N] [--kickoff-agents N] [--half-time S]\n"
    "                            [--cycle-ms MS] [--wall-timeout S]\n"
    "                            [--port-file FILE] [--hear-interval N] [--hear-range M]\n"
    "                            [--knock-down UNUM:[+]CYCLE] [--say-log FILE]\n"
    "  ports default to 0 (ephemeral); --port-file receives \"AGENT_PORT TRAINER_PORT\";\n"
    "  --cycles N: stop after N cycles (default 6000); --play-cycles N: once the game has\n"
    "  lasted N cycles from the kick-off's on (however long the team took to join)\n"
    "  --kickoff-agents N: count --kickoff-after from the Nth agent's init (default 1)\n"
    "  --cycle-ms 20 paces like the real server in real-time mode (default 0: free-running)\n"
    "  --hear-interval N: a player hears one message per team every N cycles (default 2);\n"
    "  --hear-range M: no farther than M metres (default 50); --knock-down U:C throws unum U\n"
    "  (either team) on its front at cycle C, U:+C C cycles after the kick-off (repeatable);\n"
    "  --say-log FILE lists every say the server relayed as \"CYCLE TEAM UNUM MESSAGE\",\n"
    "  in cycle order\n";

bool Number(const char* text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text, &end);
  return *text != '\0' && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  kse::simspark::StandinConfig config;
  std::string port_file, say_log;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help") {
      std::cout << kUsage;
      return 0;
    }
    double v = 0;
    if (i + 1 >= argc) {
      std::cerr << "kse_simspark_standin: missing value for " << arg << "\n" << kUsage;
      return 2;
    }
    const char* value = argv[++i];
    if (arg == "--port-file") {
      port_file = value;
      continue;
    }
    if (arg == "--say-log") {
      say_log = value;
      continue;
    }
    if (arg == "--knock-down") {
      long unum = 0, at = 0;
      char tail = 0;
      const char* colon = std::strchr(value, ':');
      const bool after_kickoff = colon != nullptr && colon[1] == '+';
      std::string spec = value;
      if (after_kickoff) spec.erase(static_cast<std::size_t>(colon + 1 - value), 1);
      if (std::sscanf(spec.c_str(), "%ld:%ld%c", &unum, &at, &tail) != 2 || unum < 1 || at < 0 ||
          (after_kickoff && at < 1)) {
        std::cerr << "kse_simspark_standin: bad value '" << value
                  << "' for --knock-down (UNUM:CYCLE or UNUM:+CYCLES, at least 1)\n";
        return 2;
      }
      config.knock_downs.push_back({static_cast<int>(unum), at, true, after_kickoff});
      continue;
    }
    if (!Number(value, &v)) {
      std::cerr << "kse_simspark_standin: bad value '" << value << "' for " << arg << "\n";
      return 2;
    }
    if (arg == "--port") {
      config.agent_port = static_cast<int>(v);
    } else if (arg == "--trainer-port") {
      config.trainer_port = static_cast<int>(v);
    } else if (arg == "--cycles") {
      config.max_cycles = static_cast<long>(v);
    } else if (arg == "--play-cycles") {
      config.play_cycles = static_cast<long>(v);
    } else if (arg == "--kickoff-after") {
      config.kickoff_after = static_cast<long>(v);
    } else if (arg == "--kickoff-agents") {
      config.kickoff_agents = static_cast<int>(v);
    } else if (arg == "--half-time") {
      config.half_time = v;
    } else if (arg == "--cycle-ms") {
      config.cycle_ms = v;
    } else if (arg == "--wall-timeout") {
      config.wall_timeout_s = v;
    } else if (arg == "--hear-interval") {
      config.hear_interval = static_cast<int>(v);
    } else if (arg == "--hear-range") {
      config.hear_range = v;
    } else {
      std::cerr << "kse_simspark_standin: unknown option '" << arg << "'\n" << kUsage;
      return 2;
    }
  }
  kse::simspark::StandinServer server(config);
  std::string error;
  if (!server.Listen(&error)) {
    std::cerr << "kse_simspark_standin: " << error << "\n";
    return 1;
  }
  if (!port_file.empty()) {
    std::ofstream(port_file + ".tmp") << server.agent_port() << " " << server.trainer_port() << "\n";
    std::rename((port_file + ".tmp").c_str(), port_file.c_str());
  }
  std::cerr << "kse_simspark_standin: agents on 127.0.0.1:" << server.agent_port()
            << ", trainer on " << server.trainer_port() << "\n";
  std::string reason = server.Run();
  std::cout << "stopped after " << server.cycle() << " cycles (" << reason << "), kick-off at "
            << server.kickoff_cycle() << ", play mode "
            << kse::simspark::PlayModeName(server.play_mode()) << ", ball " << server.ball_x()
            << "," << server.ball_y() << "\n";
  for (const auto& a : server.agents()) {
    std::cout << "agent " << a.team << " " << a.unum << " at " << a.x << "," << a.y << ","
              << a.heading_deg << (a.fallen ? " fallen" : "") << " said " << a.said.size()
              << " rejected " << a.says_rejected << " heard " << a.heard << "\n";
  }
  if (!say_log.empty()) {
    struct Line {
      long cycle;
      std::string text;
    };
    std::vector<Line> lines;
    for (const auto& a : server.agents()) {
      for (std::size_t k = 0; k < a.said.size() && k < a.said_cycles.size(); ++k) {
        lines.push_back({a.said_cycles[k], a.team + " " + std::to_string(a.unum) + " " + a.said[k]});
      }
    }
    std::stable_sort(lines.begin(), lines.end(), [](const Line& x, const Line& y) { return x.cycle < y.cycle; });
    std::ofstream out(say_log);
    for (const Line& l : lines) out << l.cycle << " " << l.text << "\n";
  }
  return 0;
}
