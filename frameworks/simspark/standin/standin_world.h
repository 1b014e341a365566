// The stand-in server's state and its parts, one file per concept: commands (standin_commands.cc),
// robot and ball physics (standin_physics.cc), the referee and the trainer (standin_referee.cc),
// perception (standin_perception.cc), say and hear (standin_hear.cc), sockets and the loop
// (standin_server.cc). Internal to the stand-in: tests use standin_server.h.
#pragma once

#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <list>
#include <string>
#include <vector>

#include "simspark/connection.h"
#include "simspark/sexp.h"
#include "simspark/world_model.h"
#include "standin/standin_server.h"

namespace kse::simspark {

constexpr double kDt = 0.02;  // seconds per cycle
constexpr double kBallRadius = 0.042;

/// One connected agent: its connection, its commands, its body and what it said and heard.
struct StandinAgent {
  Connection connection;
  bool scene = false;
  bool initialised = false;
  bool announce = false;  // send (unum)(team) in the next GS
  int unum = 0;
  std::string team;
  Side side = Side::kUnknown;
  long perceptor_cycles = 0;
  bool synced = false;
  std::vector<std::string> received, staged;  // commands wait one cycle, as on the real server
  double x = 0, y = -1, theta = 90;           // before init: near the ball, as recorded
  std::array<double, kJointCount> joint{}, speed{};
  double gyro_z = 0;
  bool fallen = false, on_front = false, squatted = false;
  int get_ups = 0;
  bool left_contact = true, right_contact = true;
  std::vector<std::string> said;
  std::vector<long> said_cycles;
  long says_rejected = 0;
  long heard_count = 0;
  int mate_capacity = 1 << 20, opponent_capacity = 1 << 20;  // hear capacity, per speaking team
  std::vector<std::string> hears;                            // this cycle's (hear ...) perceptors
  bool closed = false;
};

/// A camera: where it is and where it looks.
struct CameraView {
  double cx, cy, ch, yaw;  // camera position, height and heading (degrees)
  double down = 0;         // head tilt down, degrees
};

/// Appends `v` with two decimals, as the real server prints every number.
void AppendNumber(std::string* out, double v);

struct StandinServer::Impl {
  StandinConfig config;
  int agent_listener = -1, trainer_listener = -1;
  int agent_port = 0, trainer_port = 0;
  std::list<StandinAgent> agents;
  std::vector<StandinAgentState> departed;
  std::vector<Connection> trainers;
  long cycle = 0;
  double now = 0;
  double game_time = 0;
  double mode_since = 0;
  PlayMode mode = PlayMode::kBeforeKickOff;
  long kickoff_count_from = -1;  // the cycle config.kickoff_agents agents had been initialised
  long kickoff_cycle = -1;       // the first cycle whose perception shows the game started
  bool stepping = false;         // in Step(): a mode set now shows in this cycle's perception
  int agents_initialised = 0;
  double ball_x = 0, ball_y = 0;
  bool ball_touched = false;
  bool had_agents = false;
  std::string left_team, right_team;
  struct Said {
    const StandinAgent* from;
    std::string team;
    double x, y;
    std::string text;
  };
  std::vector<Said> says;
  FieldGeometry field;
  SexpDocument doc;
  std::atomic<int>* initialised_count = nullptr;

  explicit Impl(StandinConfig c) : config(std::move(c)) {}

  ~Impl() {
    if (agent_listener >= 0) ::close(agent_listener);
    if (trainer_listener >= 0) ::close(trainer_listener);
  }

  // Sockets (standin_server.cc).
  static bool Bind(int port, int* fd, int* bound, std::string* error);
  static int Accept(int listener);
  StandinAgentState Snapshot(const StandinAgent& a) const;

  // Commands (standin_commands.cc): read an agent's frames, apply last cycle's commands.
  void Receive(StandinAgent& a);
  void Init(StandinAgent& a, std::int32_t n);
  void Apply(StandinAgent& a);

  // Physics (standin_physics.cc): joints, steps, the ball a robot walks into.
  void Move(StandinAgent& a);

  // The referee and the trainer (standin_referee.cc). Trainer returns false once it has gone.
  void Referee();
  void SetMode(PlayMode m);
  bool Trainer(Connection& t);

  // Perception (standin_perception.cc): one agent's message for this cycle.
  CameraView CameraOf(const StandinAgent& a) const;
  static bool Observe(const CameraView& v, double x, double y, double z, double* d, double* az, double* el);
  static bool ClipToView(const CameraView& v, double* x1, double* y1, double* x2, double* y2);
  void AppendPlayer(std::string* out, const CameraView& v, const StandinAgent& o, bool self) const;
  std::string See(const StandinAgent& a) const;
  std::string Perception(StandinAgent& a);

  // Say and hear (standin_hear.cc).
  void Hear();

  // The cycle (standin_server.cc).
  bool ReadyToStep() const;
  void Step();
};

}  // namespace kse::simspark
