// The agent host: handshake, then per cycle parse, update the world model, step, send with (syn).
#include "simspark/agent.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "simspark/connection.h"
#include "simspark/motion.h"

namespace kse::simspark {
namespace {

bool ParseLong(const std::string& text, long* out) {
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0) return false;
  *out = v;
  return true;
}

bool ParseBeam(const std::string& text, AgentOptions* o) {
  double v[3];
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) return false;
    char* end = nullptr;
    v[n] = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0') return false;
    ++n;
  }
  if (n != 3) return false;
  o->beam = true;
  o->beam_x = v[0];
  o->beam_y = v[1];
  o->beam_deg = v[2];
  return true;
}

bool ValidTeamName(const std::string& team) {
  if (team.empty() || team.size() > 16) return false;
  for (char c : team) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}

constexpr int kReceiveSliceMs = 200;

// Creates a launcher's marker file; false when it cannot be written.
bool WriteMarker(const std::string& path, const char* text) {
  return path.empty() || static_cast<bool>(std::ofstream(path) << text << "\n");
}

}  // namespace

std::string AgentUsage(const std::string& program) {
  return "usage: " + program +
         " [--host H] [--port P] [--team NAME] [--unum N] [--beam x,y,deg] [--cycles N]"
         " [--scene RSG] [--walk name=value,...] [--timeout S] [--role N] [--say-slots N]"
         " [--ready-file PATH] [--connected-file PATH] [--verbose]\n";
}

bool ParseAgentOptions(int argc, const char* const* argv, AgentOptions* o, bool* help,
                       std::string* error) {
  *help = false;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      *help = true;
      return true;
    }
    if (arg == "--verbose") {
      o->verbose = true;
      continue;
    }
    if (i + 1 >= argc) {
      *error = "missing value for " + arg;
      return false;
    }
    std::string value = argv[++i];
    long n = 0;
    if (arg == "--host") {
      o->host = value;
    } else if (arg == "--port") {
      if (!ParseLong(value, &n) || n < 1 || n > 65535) {
        *error = "bad --port '" + value + "': expected 1..65535";
        return false;
      }
      o->port = static_cast<int>(n);
    } else if (arg == "--team") {
      if (!ValidTeamName(value)) {
        *error = "bad --team '" + value + "': expected 1-16 letters, digits, '_' or '-'";
        return false;
      }
      o->team = value;
    } else if (arg == "--unum") {
      if (!ParseLong(value, &n) || n < 0 || n > 11) {
        *error = "bad --unum '" + value + "': expected 0..11";
        return false;
      }
      o->unum = static_cast<int>(n);
    } else if (arg == "--beam") {
      if (!ParseBeam(value, o)) {
        *error = "bad --beam '" + value + "': expected x,y,deg";
        return false;
      }
    } else if (arg == "--cycles") {
      if (!ParseLong(value, &n) || n < 0) {
        *error = "bad --cycles '" + value + "': expected a count";
        return false;
      }
      o->max_cycles = n;
    } else if (arg == "--scene") {
      o->scene = value;
    } else if (arg == "--timeout") {
      if (!ParseLong(value, &n) || n < 1 || n > 3600) {
        *error = "bad --timeout '" + value + "': expected 1..3600 seconds";
        return false;
      }
      o->receive_timeout_ms = static_cast<int>(n * 1000);
    } else if (arg == "--role") {
      if (!ParseLong(value, &n) || n < 0 || n > kWireMaxRole) {
        *error = "bad --role '" + value + "': expected 0.." + std::to_string(kWireMaxRole);
        return false;
      }
      o->role = static_cast<int>(n);
    } else if (arg == "--say-slots") {
      if (!ParseLong(value, &n) || n < 1 || n > 11) {
        *error = "bad --say-slots '" + value + "': expected 1..11";
        return false;
      }
      o->say_slots = static_cast<int>(n);
    } else if (arg == "--ready-file") {
      o->ready_file = value;
    } else if (arg == "--connected-file") {
      o->connected_file = value;
    } else if (arg == "--walk") {
      WalkGenerator::Params params;
      if (!ParseWalkParams(value, &params, error)) return false;
      o->walk_params = value;
    } else {
      *error = "unknown option '" + arg + "'";
      return false;
    }
  }
  return true;
}

int RunAgent(const AgentOptions& options, AgentBehavior& behavior, AgentStats* stats,
             const std::atomic<bool>* stop) {
  AgentStats local;
  AgentStats& s = stats != nullptr ? *stats : local;
  auto log = [&](const std::string& line) {
    if (options.verbose) std::cerr << "agent " << options.unum << ": " << line << "\n";
  };
  // The time since `start`, for the handshake's log lines.
  using SteadyClock = std::chrono::steady_clock;
  auto elapsed_since = [](SteadyClock::time_point start) {
    std::chrono::duration<double, std::milli> ms = SteadyClock::now() - start;
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", ms.count());
    return std::string(text);
  };
  Connection connection;
  std::string error;
  const SteadyClock::time_point connecting_at = SteadyClock::now();
  if (!connection.Connect(options.host, options.port, &error)) {
    s.end_reason = error;
    std::cerr << "agent: " << error << "\n";
    return 1;
  }
  const SteadyClock::time_point connected_at = SteadyClock::now();
  const std::string connect_time = elapsed_since(connecting_at);
  auto since_connect = [&] { return elapsed_since(connected_at); };
  // The scene goes out at once: a sync-mode rcssserver3d counts a new agent as synced for its
  // first 5 cycles only, and builds its body (and with it the (syn) effector and the perceptors)
  // only once the scene is read. A scene read 5 or more cycles after the accept leaves the server
  // waiting for a (syn) the agent cannot send, forever (docs/frameworks/simspark-real-server.md).
  if (connection.Send("(scene " + options.scene + ")") != Connection::Result::kOk) {
    s.end_reason = "cannot send scene";
    return 1;
  }
  if (!WriteMarker(options.connected_file, "scene sent")) {
    log("cannot write --connected-file '" + options.connected_file + "'");
  }
  log("connected to " + options.host + ":" + std::to_string(options.port) + " in " + connect_time +
      ", scene sent " + since_connect() + " later");
  PerceptionParser parser;
  Perception percept;
  WorldModel world;
  world.set_team_name(options.team);
  MotionEngine engine;
  if (!options.walk_params.empty()) {
    WalkGenerator::Params params;
    ParseWalkParams(options.walk_params, &params, &error);
    engine.set_walk_params(params);
  }
  MotionRequest motion = MotionRequest::Stand();
  TeamRadio radio;
  radio.set_team(options.team);
  radio.set_slots(options.say_slots, TeamRadio::kDefaultSlotCycles);
  AgentContext context{percept, world, motion, 0, radio};
  std::string message, commands;
  // Verbose mode logs what changes: each mate's heard message, our own say, the ball's sight.
  std::string last_said, last_heard[kWireMaxRole + 1];
  bool ball_was_found = false;
  bool init_sent = false, started = false, beam_sent = false, was_fallen = false;
  int exit_code = 0;
  for (;;) {
    if (stop != nullptr && stop->load()) {
      s.end_reason = "stopped";
      break;
    }
    if (options.max_cycles > 0 && s.cycles >= options.max_cycles) {
      s.end_reason = "cycle limit";
      break;
    }
    // Receive in slices, so a stop request (SIGTERM in the host program) ends a silent wait too.
    Connection::Result r = Connection::Result::kTimeout;
    for (int waited = 0; waited < options.receive_timeout_ms; waited += kReceiveSliceMs) {
      int slice = std::min(kReceiveSliceMs, options.receive_timeout_ms - waited);
      r = connection.Receive(&message, slice);
      if (r != Connection::Result::kTimeout || (stop != nullptr && stop->load())) break;
    }
    if (r == Connection::Result::kTimeout && stop != nullptr && stop->load()) {
      s.end_reason = "stopped";
      break;
    }
    if (r == Connection::Result::kClosed) {
      s.server_closed = true;
      s.end_reason = "server closed the connection";
      break;
    }
    if (r != Connection::Result::kOk) {
      s.end_reason = r == Connection::Result::kTimeout ? "no message from the server"
                                                       : "receive failed: " + connection.error();
      exit_code = 1;
      break;
    }
    if (!parser.Parse(message, &percept, &error)) {
      ++s.parse_errors;
      log("cannot parse a message: " + error);
      // Still answer, so a sync-mode server does not wait for us forever.
      connection.Send("(syn)");
      continue;
    }
    world.Update(percept);
    radio.Hear(percept);
    if (options.verbose) {
      for (const TeamMessage& m : radio.incoming()) {
        std::string text = m.event + "(" + std::to_string(m.sender) + "," +
                           (m.receiver == kWireAnyRole ? "_" : std::to_string(m.receiver)) + "," +
                           m.content + ")";
        if (m.sender >= 0 && m.sender <= kWireMaxRole && last_heard[m.sender] != text) {
          log("cycle " + std::to_string(s.cycles + 1) + " heard " + text);
          last_heard[m.sender] = text;
        }
      }
    }
    commands.clear();
    if (!init_sent) {
      log("first message " + since_connect() + " after connecting");
      // The first perception follows the scene; init goes out in reply to it.
      commands = "(init (unum " + std::to_string(options.unum) + ")(teamname " + options.team + "))";
      init_sent = true;
    } else {
      if (world.game().unum != 0) s.handshake_done = true;
      if (!started && s.handshake_done) {
        // The server has placed our body: a launcher may connect the next agent now (two bodies
        // connected before the first one's init overlap at the spawn spot and are thrown apart).
        if (!WriteMarker(options.ready_file, "ready")) {
          log("cannot write --ready-file '" + options.ready_file + "'");
        }
        log("placed as unum " + std::to_string(world.game().unum) + " " + since_connect() +
            " after connecting");
        radio.set_unum(world.game().unum);
        radio.set_role(options.role >= 0 ? options.role : world.game().unum);
        behavior.Start(context);
        started = true;
      }
      if (started) {
        if (options.beam && !beam_sent && world.game().beforeKickOff) {
          char buffer[96];
          std::snprintf(buffer, sizeof buffer, "(beam %.2f %.2f %.1f)", options.beam_x,
                        options.beam_y, options.beam_deg);
          commands += buffer;
          beam_sent = true;
        }
        context.cycle = s.cycles;
        behavior.Step(context);
        engine.Step(motion, world, &commands);
        // One team message per turn, unless the motion request said something this cycle.
        std::string say;
        if (radio.TakeSay(world.now(), commands.find("(say ") != std::string::npos, &say)) {
          commands.append("(say ").append(say).append(")");
          if (options.verbose && say != last_said) {
            log("cycle " + std::to_string(s.cycles + 1) + " says " + say);
            last_said = say;
          }
        }
      }
    }
    commands += "(syn)";
    ++s.cycles;
    if (connection.Send(commands) != Connection::Result::kOk) {
      s.server_closed = true;
      s.end_reason = "server closed the connection";
      break;
    }
    if (world.game().playing && s.kickoff_cycle < 0) s.kickoff_cycle = s.cycles;
    const BallPercept& ball = world.ball();
    if (ball.everSeen && s.first_ball_seen_cycle < 0) s.first_ball_seen_cycle = s.cycles;
    if (ball.ballFound && ball.distance < 0.3 && s.reached_ball_cycle < 0) {
      s.reached_ball_cycle = s.cycles;
    }
    if (ball.ballFound && ball.distance < 0.3) ++s.possession_cycles;
    bool fallen = world.posture().fallen;
    if (fallen && !was_fallen) ++s.falls;
    if (options.verbose && started && ball.ballFound != ball_was_found) {
      char line[128];
      std::snprintf(line, sizeof line, "cycle %ld ball %s at %.2f m %.0f deg (unseen for %.2f s)",
                    s.cycles, ball.ballFound ? "found" : "lost", ball.distance,
                    ball.horizontalAngle, ball.timeSinceSeen);
      log(line);
    }
    ball_was_found = ball.ballFound;
    if (options.verbose && s.cycles % 50 == 0) {
      char line[160];
      std::snprintf(line, sizeof line, "cycle %ld %s motion %d ball %s %.2f m %.0f deg pose %.2f %.2f %.0f%s",
                    s.cycles, world.game().playMode.c_str(), static_cast<int>(motion.motion),
                    ball.ballFound ? "seen" : "lost", ball.distance, ball.horizontalAngle,
                    world.self().x, world.self().y, world.self().heading, fallen ? " fallen" : "");
      log(line);
    }
    was_fallen = fallen;
  }
  if (started) behavior.Stop();
  s.last_pose = world.self();
  s.last_ball = world.ball();
  s.last_game = world.game();
  s.radio = radio.stats();
  s.radio_text = radio.StatsText();
  log("radio: " + s.radio_text);
  log("ended after " + std::to_string(s.cycles) + " cycles: " + s.end_reason);
  return exit_code;
}

}  // namespace kse::simspark
