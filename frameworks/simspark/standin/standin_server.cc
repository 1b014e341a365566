// The stand-in server: one poll loop, agents in lock-step (sync mode), planar robot kinematics.
#include "standin/standin_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <list>

#include "simspark/angles.h"
#include "simspark/connection.h"
#include "simspark/sexp.h"
#include "simspark/team_messages.h"
#include "simspark/world_model.h"

namespace kse::simspark {
namespace {

constexpr double kDt = 0.02;
constexpr double kLegLength = 0.2;      // hip to ankle, metres: stride = leg length x hip angle
// The share of the ideal stride the real server's Nao makes good (its feet slip): the default gait
// walks about 0.245 m/s on rcssserver3d (0.226 on the NaoTH fork, 0.264 on 0.7.1: seven straight
// walks, docs/frameworks/simspark-real-server.md) against 0.33 m/s from the stride alone.
constexpr double kStrideEfficiency = 0.75;
// Likewise for turning: the default gait turns 33-35 deg/s there, against 42 deg/s from the
// yaw-pitch joint alone.
constexpr double kTurnEfficiency = 0.81;
constexpr double kYawAxisFactor = 0.7;  // the hip yaw-pitch joint is tilted 45 degrees
constexpr double kCameraHeight = 0.55;
constexpr double kBallRadius = 0.042;
constexpr double kViewHalfAngle = 60;   // degrees, both ways
constexpr double kRobotRadius = 0.12;
constexpr double kWeightPerFoot = 22.59;  // newtons, as the real server reports standing

struct Limits {
  double lo, hi;
};
Limits JointLimits(int j) {
  switch (static_cast<Joint>(j)) {
    case Joint::kHeadYaw: return {-120, 120};
    case Joint::kHeadPitch: return {-45, 45};
    case Joint::kLLeg1: case Joint::kRLeg1: return {-90, 1};
    case Joint::kLLeg2: case Joint::kRLeg2: return {-45, 45};
    case Joint::kLLeg3: case Joint::kRLeg3: return {-25, 100};
    case Joint::kLLeg4: case Joint::kRLeg4: return {-130, 1};
    case Joint::kLLeg5: case Joint::kRLeg5: return {-45, 75};
    case Joint::kLLeg6: case Joint::kRLeg6: return {-45, 45};
    default: return {-120, 120};
  }
}

int EffectorJoint(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (EffectorName(j) == name) return j;
  }
  return -1;
}

void Num(std::string* out, double v) {
  char buffer[32];
  int n = std::snprintf(buffer, sizeof buffer, "%.2f", v);
  out->append(buffer, static_cast<std::size_t>(n));
}

void AppendPol(std::string* out, double d, double az, double el) {
  out->append("(pol ");
  Num(out, d);
  out->push_back(' ');
  Num(out, az);
  out->push_back(' ');
  Num(out, el);
  out->push_back(')');
}

struct Agent {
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
  std::vector<std::string> hears;                  // this cycle's (hear ...) perceptors
  bool closed = false;
};

}  // namespace

struct StandinServer::Impl {
  StandinConfig config;
  int agent_listener = -1, trainer_listener = -1;
  int agent_port = 0, trainer_port = 0;
  std::list<Agent> agents;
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
    const Agent* from;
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

  static bool Bind(int port, int* fd, int* bound, std::string* error) {
    *fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (*fd < 0) {
      *error = std::strerror(errno);
      return false;
    }
    int one = 1;
    ::setsockopt(*fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(*fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(*fd, 16) != 0) {
      *error = "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
      return false;
    }
    socklen_t len = sizeof addr;
    ::getsockname(*fd, reinterpret_cast<sockaddr*>(&addr), &len);
    *bound = ntohs(addr.sin_port);
    ::fcntl(*fd, F_SETFL, O_NONBLOCK);
    return true;
  }

  static int Accept(int listener) {
    int fd = ::accept(listener, nullptr, nullptr);
    if (fd >= 0) {
      int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
    return fd;
  }

  StandinAgentState Snapshot(const Agent& a) const {
    StandinAgentState s;
    s.team = a.team;
    s.unum = a.unum;
    s.side = a.side;
    s.x = a.x;
    s.y = a.y;
    s.heading_deg = a.theta;
    s.fallen = a.fallen;
    s.get_ups = a.get_ups;
    s.perceptor_cycles = a.perceptor_cycles;
    s.said = a.said;
    s.said_cycles = a.said_cycles;
    s.says_rejected = a.says_rejected;
    s.heard = a.heard_count;
    return s;
  }

  // --- commands ------------------------------------------------------------------------------

  void Receive(Agent& a) {
    std::string frame;
    for (;;) {
      auto r = a.connection.Poll(&frame);
      if (r == Connection::Result::kTimeout) return;
      if (r != Connection::Result::kOk) {
        a.closed = true;
        return;
      }
      if (!doc.Parse(frame)) continue;  // the real server ignores what it cannot parse
      for (std::int32_t n = doc.First(SexpDocument::kRoot); n >= 0; n = doc.Next(n)) {
        std::string_view head = doc.Head(n);
        if (head == "syn") {
          a.synced = true;
        } else if (head == "scene") {
          a.scene = true;  // the body exists from now on; the first perception follows
        } else {
          a.received.emplace_back(doc.Text(n));
        }
      }
    }
  }

  void Init(Agent& a, std::int32_t n) {
    if (a.initialised) return;
    std::string team(doc.Text(doc.At(doc.FindChild(n, "teamname"), 1)));
    int unum = 0;
    ParseInt(doc.Text(doc.At(doc.FindChild(n, "unum"), 1)), &unum);
    if (team.empty()) return;
    if (left_team.empty()) left_team = team;
    if (team != left_team && right_team.empty()) right_team = team;
    if (team != left_team && team != right_team) return;  // a third team is refused
    a.team = team;
    a.side = team == left_team ? Side::kLeft : Side::kRight;
    if (unum <= 0) {
      for (unum = 1; unum <= 11; ++unum) {
        bool taken = false;
        for (const Agent& o : agents) taken |= o.initialised && o.team == team && o.unum == unum;
        if (!taken) break;
      }
    }
    a.unum = unum;
    a.initialised = true;
    a.announce = true;
    // Start spot along the side line, as the real server places unplaced robots.
    double mirror = a.side == Side::kLeft ? 1.0 : -1.0;
    a.x = mirror * -14.2;
    a.y = mirror * (9.1 - 1.5 * (unum - 1));
    a.theta = a.side == Side::kLeft ? 0 : 180;
    if (++agents_initialised == config.kickoff_agents) kickoff_count_from = cycle;
    if (initialised_count != nullptr) ++*initialised_count;
  }

  void Apply(Agent& a) {
    for (const std::string& command : a.staged) {
      if (!doc.Parse(command)) continue;
      std::int32_t n = doc.First(SexpDocument::kRoot);
      std::string_view head = doc.Head(n);
      if (head == "init") {
        Init(a, n);
      } else if (head == "beam") {
        double v[3];
        bool ok = doc.Count(n) == 4;
        for (int k = 0; ok && k < 3; ++k) ok = ParseNumber(doc.Text(doc.At(n, k + 1)), &v[k]);
        bool allowed = mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
                       mode == PlayMode::kGoalRight;
        if (ok && allowed && a.initialised) {
          double mirror = a.side == Side::kRight ? -1.0 : 1.0;
          a.x = mirror * v[0];
          a.y = mirror * v[1];
          a.theta = Wrap180(v[2] + (a.side == Side::kRight ? 180 : 0));
        }
      } else if (head == "say") {
        // One message of at most 20 printable characters other than space and brackets; the
        // server drops anything else (and nothing is heard, not even by the speaker).
        const bool one = doc.Count(n) == 2 && doc.IsAtom(doc.At(n, 1));
        std::string text = one ? std::string(doc.Text(doc.At(n, 1))) : std::string();
        if (a.initialised && one && IsSayable(text)) {
          says.push_back(Said{&a, a.team, a.x, a.y, text});
          a.said.push_back(text);
          a.said_cycles.push_back(cycle);
        } else {
          ++a.says_rejected;
        }
      } else {
        int j = EffectorJoint(head);
        double v = 0;
        if (j >= 0 && ParseNumber(doc.Text(doc.At(n, 1)), &v)) {
          a.speed[static_cast<std::size_t>(j)] = v;  // persists until changed
        }
      }
    }
    a.staged.swap(a.received);
    a.received.clear();
  }

  // --- physics -------------------------------------------------------------------------------

  void Move(Agent& a) {
    auto joint = [&](Joint j) -> double& { return a.joint[static_cast<std::size_t>(j)]; };
    double old_hip_l = joint(Joint::kLLeg3), old_hip_r = joint(Joint::kRLeg3);
    double old_yaw_l = joint(Joint::kLLeg1), old_yaw_r = joint(Joint::kRLeg1);
    for (int j = 0; j < kJointCount; ++j) {
      Limits lim = JointLimits(j);
      double& angle = a.joint[static_cast<std::size_t>(j)];
      angle = std::clamp(angle + a.speed[static_cast<std::size_t>(j)] / kDeg * kDt, lim.lo, lim.hi);
    }
    a.gyro_z = 0;
    double knee_l = joint(Joint::kLLeg4), knee_r = joint(Joint::kRLeg4);
    a.left_contact = knee_l >= knee_r - 3;
    a.right_contact = knee_r >= knee_l - 3;
    if (a.fallen) {
      // Up again once the legs have been pulled under the hips and the robot rises from there.
      bool squat = joint(Joint::kLLeg3) > 80 && joint(Joint::kRLeg3) > 80 &&
                   joint(Joint::kLLeg4) < -100 && joint(Joint::kRLeg4) < -100;
      a.squatted |= squat;
      if (a.squatted && joint(Joint::kLLeg3) < 60 && joint(Joint::kRLeg3) < 60) {
        a.fallen = false;
        a.squatted = false;
        ++a.get_ups;
      }
      return;
    }
    if (!a.initialised || a.left_contact == a.right_contact) return;  // double support: no step
    // The supporting foot stays put: the torso moves by the leg's swing over it.
    bool left = a.left_contact;
    // The thigh's pitch: the hip pitch plus the pitch part (-0.71 x) of the tilted yaw-pitch joint.
    double hip_delta = left ? joint(Joint::kLLeg3) - old_hip_l : joint(Joint::kRLeg3) - old_hip_r;
    double yaw_delta = left ? joint(Joint::kLLeg1) - old_yaw_l : joint(Joint::kRLeg1) - old_yaw_r;
    double pitch_delta = hip_delta - kYawAxisFactor * yaw_delta;
    double forward = -kStrideEfficiency * kLegLength * pitch_delta * kDeg;
    double foot_yaw_delta = left ? -(joint(Joint::kLLeg1) - old_yaw_l)
                                 : (joint(Joint::kRLeg1) - old_yaw_r);
    double turn = -kTurnEfficiency * kYawAxisFactor * foot_yaw_delta;
    a.theta = Wrap180(a.theta + turn);
    a.gyro_z = turn / kDt;
    a.x += forward * std::cos(a.theta * kDeg);
    a.y += forward * std::sin(a.theta * kDeg);
    a.x = std::clamp(a.x, -field.length / 2 - 1, field.length / 2 + 1);
    a.y = std::clamp(a.y, -field.width / 2 - 1, field.width / 2 + 1);
    // Walking into the ball pushes it ahead.
    double dx = ball_x - a.x, dy = ball_y - a.y;
    if (std::hypot(dx, dy) < kRobotRadius + kBallRadius && forward > 0) {
      ball_x = a.x + (kRobotRadius + kBallRadius + 0.01) * std::cos(a.theta * kDeg);
      ball_y = a.y + (kRobotRadius + kBallRadius + 0.01) * std::sin(a.theta * kDeg);
      ball_touched = true;
    }
  }

  void Referee() {
    if (kickoff_count_from >= 0 && config.kickoff_after >= 0 && mode == PlayMode::kBeforeKickOff &&
        cycle - kickoff_count_from == config.kickoff_after) {
      SetMode(PlayMode::kKickOffLeft);
    }
    if (mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGameOver) return;
    game_time += kDt;
    if ((mode == PlayMode::kKickOffLeft || mode == PlayMode::kKickOffRight) &&
        (ball_touched || game_time - mode_since >= config.kickoff_timeout)) {
      SetMode(PlayMode::kPlayOn);
    }
    if (game_time >= config.half_time - 1e-9) SetMode(PlayMode::kGameOver);
  }

  void SetMode(PlayMode m) {
    if (kickoff_cycle < 0 && m != PlayMode::kBeforeKickOff) {
      kickoff_cycle = stepping ? cycle : cycle + 1;
    }
    mode = m;
    mode_since = game_time;
  }

  // Returns false once the trainer has gone.
  bool Trainer(Connection& t) {
    std::string frame;
    for (;;) {
      auto r = t.Poll(&frame);
      if (r == Connection::Result::kTimeout) return true;
      if (r != Connection::Result::kOk) return false;
      if (!doc.Parse(frame)) continue;
      for (std::int32_t n = doc.First(SexpDocument::kRoot); n >= 0; n = doc.Next(n)) {
        std::string_view head = doc.Head(n);
        std::string_view arg = doc.Text(doc.At(n, 1));
        if (head == "kickOff") {
          SetMode(arg == "Right" ? PlayMode::kKickOffRight : PlayMode::kKickOffLeft);
        } else if (head == "playMode") {
          PlayMode m = PlayModeFromName(arg);
          if (m != PlayMode::kUnknown) SetMode(m);
        }
      }
    }
  }

  // --- perception ----------------------------------------------------------------------------

  struct View {
    double cx, cy, ch, yaw;  // camera position, height and heading (degrees)
    double down = 0;         // head tilt down, degrees
  };

  View CameraOf(const Agent& a) const {
    double height = a.fallen ? 0.1 : kCameraHeight;
    return View{a.x, a.y, height, a.theta + a.joint[static_cast<int>(Joint::kHeadYaw)],
                FieldGeometry::kHeadDown * a.joint[static_cast<int>(Joint::kHeadPitch)]};
  }

  // Polar coordinates of a point from the camera; false when out of view.
  static bool Observe(const View& v, double x, double y, double z, double* d, double* az,
                      double* el) {
    double dx = x - v.cx, dy = y - v.cy, dz = z - v.ch;
    double ground = std::hypot(dx, dy);
    *d = std::sqrt(ground * ground + dz * dz);
    *az = Wrap180(std::atan2(dy, dx) / kDeg - v.yaw);
    *el = std::atan2(dz, ground) / kDeg + v.down;
    return std::fabs(*az) <= kViewHalfAngle && std::fabs(*el) <= kViewHalfAngle;
  }

  // Clips a ground segment to the camera's wedge of view; false when nothing is left.
  static bool ClipToView(const View& v, double* x1, double* y1, double* x2, double* y2) {
    double t0 = 0, t1 = 1;
    double ax = *x1 - v.cx, ay = *y1 - v.cy, bx = *x2 - v.cx, by = *y2 - v.cy;
    // Half-planes bounding the wedge: left edge and right edge, each through the camera.
    for (double edge : {v.yaw + kViewHalfAngle, v.yaw - kViewHalfAngle}) {
      double nx = -std::sin(edge * kDeg), ny = std::cos(edge * kDeg);
      double sign = edge > v.yaw ? -1.0 : 1.0;  // inside: right of the left edge, left of the right
      double fa = sign * (nx * ax + ny * ay), fb = sign * (nx * bx + ny * by);
      if (fa < 0 && fb < 0) return false;
      if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
      if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
    }
    if (t0 >= t1) return false;
    double sx = ax + t0 * (bx - ax), sy = ay + t0 * (by - ay);
    double ex = ax + t1 * (bx - ax), ey = ay + t1 * (by - ay);
    *x1 = v.cx + sx;
    *y1 = v.cy + sy;
    *x2 = v.cx + ex;
    *y2 = v.cy + ey;
    return true;
  }

  void AppendPlayer(std::string* out, const View& v, const Agent& o, bool self) const {
    struct PartPos {
      const char* name;
      double forward, left, z;
    };
    static constexpr PartPos kParts[] = {{"head", 0, 0, 0.55},      {"rlowerarm", 0.15, -0.1, 0.48},
                                         {"llowerarm", 0.15, 0.1, 0.48}, {"rfoot", 0.02, -0.05, 0.02},
                                         {"lfoot", 0.02, 0.05, 0.02}};
    std::string parts;
    double c = std::cos(o.theta * kDeg), s = std::sin(o.theta * kDeg);
    for (const PartPos& p : kParts) {
      if (self && std::string_view(p.name).find("lowerarm") == std::string_view::npos) continue;
      double px = o.x + c * p.forward - s * p.left, py = o.y + s * p.forward + c * p.left;
      double z = o.fallen ? 0.05 : p.z;
      double d, az, el;
      View camera = v;
      if (self) camera.yaw = o.theta;  // the own arms are seen relative to the torso
      if (!Observe(camera, px, py, z, &d, &az, &el)) continue;
      parts += " (";
      parts += p.name;
      parts += ' ';
      AppendPol(&parts, d, az, el);
      parts += ')';
    }
    if (parts.empty()) return;
    *out += " (P (team " + o.team + ") (id " + std::to_string(o.unum) + ")" + parts + ")";
  }

  std::string See(const Agent& a) const {
    // Lying on the ground the camera looks at the sky or into the grass: nothing in view.
    if (a.fallen) return "(See )";
    View v = CameraOf(a);
    std::string out = "(See";
    double d, az, el;
    for (const Agent& o : agents) {
      if (&o != &a && o.initialised) AppendPlayer(&out, v, o, false);
    }
    double mirror = a.side == Side::kRight ? -1.0 : 1.0;  // absolute landmarks, team-relative pose
    static constexpr int kOrder[] = {7, 6, 5, 4, 2, 3, 0, 1};  // G2R G1R G2L G1L F1R F2R F1L F2L
    for (int k : kOrder) {
      Vec3 w = field.LandmarkPosition(k);
      if (!Observe(v, mirror * w.x, mirror * w.y, w.z, &d, &az, &el)) continue;
      out += " (";
      out += LandmarkName(k);
      out += ' ';
      AppendPol(&out, d, az, el);
      out += ')';
    }
    if (Observe(v, ball_x, ball_y, kBallRadius, &d, &az, &el)) {
      out += " (B ";
      AppendPol(&out, d, az, el);
      out += ')';
    }
    if (a.initialised) AppendPlayer(&out, v, a, true);
    double hx = field.length / 2, hy = field.width / 2;
    const double lines[][4] = {{-hx, hy, hx, hy},   {-hx, -hy, hx, -hy}, {-hx, -hy, -hx, hy},
                               {hx, -hy, hx, hy},   {0, -hy, 0, hy}};
    for (const auto& l : lines) {
      double x1 = mirror * l[0], y1 = mirror * l[1], x2 = mirror * l[2], y2 = mirror * l[3];
      if (!ClipToView(v, &x1, &y1, &x2, &y2)) continue;
      double d1, az1, el1, d2, az2, el2;
      Observe(v, x1, y1, 0, &d1, &az1, &el1);
      Observe(v, x2, y2, 0, &d2, &az2, &el2);
      if (std::fabs(el1) > kViewHalfAngle || std::fabs(el2) > kViewHalfAngle) continue;
      out += " (L ";
      AppendPol(&out, d1, az1, el1);
      out += ' ';
      AppendPol(&out, d2, az2, el2);
      out += ')';
    }
    out += ')';
    return out;
  }

  std::string Perception(Agent& a) {
    std::string out = "(time (now ";
    Num(&out, now);
    out += "))(GS";
    if (a.announce) {
      out += " (unum " + std::to_string(a.unum) + ") (team " +
             (a.side == Side::kLeft ? "left" : "right") + ")";
      a.announce = false;
    }
    int sl = 0, sr = 0;
    out += " (sl " + std::to_string(sl) + ") (sr " + std::to_string(sr) + ") (t ";
    Num(&out, game_time);
    out += ") (pm ";
    out += PlayModeName(mode);
    out += "))";
    for (const std::string& h : a.hears) out += h;
    // Torso frame: z up, y forward. Lying on the belly, gravity's reaction points along -y.
    double ax = 0, ay = 0, az = 9.81;
    if (a.fallen) {
      az = 0;
      ay = a.on_front ? -9.81 : 9.81;
    }
    if (!a.initialised) az = 0;  // still falling onto the field, as on the real server
    out += "(GYR (n torso) (rt 0.00 0.00 ";
    Num(&out, a.gyro_z);
    out += "))(ACC (n torso) (a ";
    Num(&out, ax);
    out += ' ';
    Num(&out, ay);
    out += ' ';
    Num(&out, az);
    out += "))";
    auto joint = [&](int j) {
      out += "(HJ (n ";
      out += JointName(j);
      out += ") (ax ";
      Num(&out, a.joint[static_cast<std::size_t>(j)]);
      out += "))";
    };
    auto foot = [&](const char* name, bool contact) {
      if (!contact || a.fallen || !a.initialised) return;
      out += "(FRP (n ";
      out += name;
      out += ") (c 0.00 -0.01 -0.01) (f 0.00 0.00 ";
      Num(&out, a.left_contact && a.right_contact ? kWeightPerFoot : 2 * kWeightPerFoot);
      out += "))";
    };
    joint(0);
    joint(1);
    if (a.perceptor_cycles % 3 == 0) out += See(a);
    for (int j = 2; j < kJointCount; ++j) {
      joint(j);
      if (j == static_cast<int>(Joint::kRLeg5)) foot("rf", a.right_contact);
      if (j == static_cast<int>(Joint::kLLeg5)) foot("lf", a.left_contact);
    }
    ++a.perceptor_cycles;
    return out;
  }

  // --- say and hear ---------------------------------------------------------------------------

  // Who hears what this cycle, by the real server's rules: a player always hears its own message;
  // of the others' only those said within hear_range metres, and at most one per speaking team
  // (team mates and opponents apart) every hear_interval cycles, the first said winning.
  void Hear() {
    const int full = std::max(1, config.hear_interval);
    for (Agent& a : agents) {
      a.hears.clear();
      if (!a.scene || !a.initialised) continue;
      a.mate_capacity = std::min(full, a.mate_capacity + 1);
      a.opponent_capacity = std::min(full, a.opponent_capacity + 1);
      for (const Said& s : says) {
        std::string h = "(hear " + s.team + " ";
        Num(&h, game_time);
        if (s.from == &a) {
          h += " self ";
        } else {
          const double dx = s.x - a.x, dy = s.y - a.y;
          if (std::hypot(dx, dy) > config.hear_range) continue;
          int& capacity = s.team == a.team ? a.mate_capacity : a.opponent_capacity;
          if (capacity < full) continue;
          capacity -= full;
          h += ' ';
          Num(&h, Wrap180(std::atan2(dy, dx) / kDeg - a.theta));
          h += ' ';
          ++a.heard_count;
        }
        h += s.text + ")";
        a.hears.push_back(std::move(h));
      }
    }
  }

  // --- the loop ------------------------------------------------------------------------------

  bool ReadyToStep() const {
    bool any = false;
    for (const Agent& a : agents) {
      if (!a.scene) continue;
      any = true;
      // As on the real server, the first cycles after connect do not wait for (syn).
      if (config.sync && !a.synced && a.perceptor_cycles >= 5) return false;
    }
    return any;
  }

  void Step() {
    stepping = true;
    ++cycle;
    now += kDt;
    says.clear();
    for (Agent& a : agents) {
      if (!a.scene) continue;
      Apply(a);
      for (const auto& k : config.knock_downs) {
        const long at = k.after_kickoff ? (kickoff_cycle >= 0 ? kickoff_cycle + k.at_cycle : -1)
                                        : k.at_cycle;
        if (a.initialised && k.unum == a.unum && at == cycle && !a.fallen) {
          a.fallen = true;
          a.on_front = k.on_front;
        }
      }
      Move(a);
    }
    Referee();
    Hear();
    for (Agent& a : agents) {
      if (!a.scene) continue;
      a.synced = false;
      if (a.connection.Send(Perception(a)) != Connection::Result::kOk) a.closed = true;
    }
    stepping = false;
  }
};

StandinServer::StandinServer(StandinConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {
  impl_->now = impl_->config.start_now;
  impl_->initialised_count = &initialised_;
}

StandinServer::~StandinServer() = default;

bool StandinServer::Listen(std::string* error) {
  if (!Impl::Bind(impl_->config.agent_port, &impl_->agent_listener, &impl_->agent_port, error)) {
    return false;
  }
  if (impl_->config.trainer_port >= 0 &&
      !Impl::Bind(impl_->config.trainer_port, &impl_->trainer_listener, &impl_->trainer_port,
                  error)) {
    return false;
  }
  return true;
}

int StandinServer::agent_port() const { return impl_->agent_port; }
int StandinServer::trainer_port() const { return impl_->trainer_port; }
long StandinServer::cycle() const { return impl_->cycle; }
long StandinServer::kickoff_cycle() const { return impl_->kickoff_cycle; }
PlayMode StandinServer::play_mode() const { return impl_->mode; }
double StandinServer::ball_x() const { return impl_->ball_x; }
double StandinServer::ball_y() const { return impl_->ball_y; }
bool StandinServer::ball_touched() const { return impl_->ball_touched; }

std::vector<StandinAgentState> StandinServer::agents() const {
  std::vector<StandinAgentState> out = impl_->departed;
  for (const Agent& a : impl_->agents) {
    if (a.initialised) out.push_back(impl_->Snapshot(a));
  }
  std::sort(out.begin(), out.end(), [](const StandinAgentState& a, const StandinAgentState& b) {
    return a.side != b.side ? a.side < b.side : a.unum < b.unum;
  });
  return out;
}

std::string StandinServer::Run() {
  Impl& s = *impl_;
  auto start = std::chrono::steady_clock::now();
  std::string reason;
  std::vector<pollfd> fds;
  while (reason.empty()) {
    if (stop_.load()) {
      reason = "stop requested";
      break;
    }
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > s.config.wall_timeout_s) {
      reason = "wall-clock limit";
      break;
    }
    fds.clear();
    fds.push_back(pollfd{s.agent_listener, POLLIN, 0});
    if (s.trainer_listener >= 0) fds.push_back(pollfd{s.trainer_listener, POLLIN, 0});
    for (const Agent& a : s.agents) fds.push_back(pollfd{a.connection.fd(), POLLIN, 0});
    for (const Connection& t : s.trainers) fds.push_back(pollfd{t.fd(), POLLIN, 0});
    bool paced = elapsed * 1000 >= static_cast<double>(s.cycle) * s.config.cycle_ms;
    ::poll(fds.data(), fds.size(), s.ReadyToStep() && paced ? 0 : 2);
    int fd;
    while ((fd = Impl::Accept(s.agent_listener)) >= 0) {
      s.agents.emplace_back();
      s.agents.back().connection = Connection(fd);
      s.had_agents = true;
    }
    while (s.trainer_listener >= 0 && (fd = Impl::Accept(s.trainer_listener)) >= 0) {
      s.trainers.emplace_back(fd);
    }
    for (Agent& a : s.agents) s.Receive(a);
    s.trainers.erase(std::remove_if(s.trainers.begin(), s.trainers.end(),
                                    [&](Connection& t) { return !s.Trainer(t); }),
                     s.trainers.end());
    for (auto it = s.agents.begin(); it != s.agents.end();) {
      if (it->closed) {
        if (it->initialised) s.departed.push_back(s.Snapshot(*it));
        it = s.agents.erase(it);
      } else {
        ++it;
      }
    }
    if (s.had_agents && s.agents.empty() && s.config.stop_when_empty) {
      reason = "every agent left";
      break;
    }
    if (paced && s.ReadyToStep()) {
      s.Step();
      if (s.cycle >= s.config.max_cycles) reason = "cycle limit";
      if (s.config.play_cycles >= 0 && s.kickoff_cycle >= 0 &&
          s.cycle - s.kickoff_cycle + 1 >= s.config.play_cycles) {
        reason = "play-cycle limit";
      }
    }
  }
  for (Agent& a : s.agents) {
    if (a.initialised) s.departed.push_back(s.Snapshot(a));
  }
  s.agents.clear();  // closes every connection: the agents see the server go away
  s.trainers.clear();
  ::close(s.agent_listener);  // later connection attempts are refused, not left hanging
  s.agent_listener = -1;
  if (s.trainer_listener >= 0) ::close(s.trainer_listener);
  s.trainer_listener = -1;
  stopped_.store(true);
  return reason;
}

}  // namespace kse::simspark
