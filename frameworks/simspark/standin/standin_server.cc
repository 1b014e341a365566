// The stand-in server: sockets, one poll loop, agents in lock-step (sync mode); its parts are in standin_world.h.
#include "standin/standin_world.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>

namespace kse::simspark {
bool StandinServer::Impl::Bind(int port, int* fd, int* bound, std::string* error) {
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
  if (::bind(*fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(*fd, 16) != 0) {
    *error = "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    return false;
  }
  socklen_t len = sizeof addr;
  ::getsockname(*fd, reinterpret_cast<sockaddr*>(&addr), &len);
  *bound = ntohs(addr.sin_port);
  ::fcntl(*fd, F_SETFL, O_NONBLOCK);
  return true;
}

int StandinServer::Impl::Accept(int listener) {
  int fd = ::accept(listener, nullptr, nullptr);
  if (fd >= 0) {
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  return fd;
}

StandinAgentState StandinServer::Impl::Snapshot(const StandinAgent& a) const {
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

bool StandinServer::Impl::ReadyToStep() const {
  bool any = false;
  for (const StandinAgent& a : agents) {
    if (!a.scene) continue;
    any = true;
    // As on the real server, the first cycles after connect do not wait for (syn).
    if (config.sync && !a.synced && a.perceptor_cycles >= 5) return false;
  }
  return any;
}

void StandinServer::Impl::Step() {
  stepping = true;
  ++cycle;
  now += kDt;
  says.clear();
  for (StandinAgent& a : agents) {
    if (!a.scene) continue;
    Apply(a);
    for (const auto& k : config.knock_downs) {
      const long at = k.after_kickoff ? (kickoff_cycle >= 0 ? kickoff_cycle + k.at_cycle : -1) : k.at_cycle;
      if (a.initialised && k.unum == a.unum && at == cycle && !a.fallen) {
        a.fallen = true;
        a.on_front = k.on_front;
      }
    }
    Move(a);
  }
  Referee();
  Hear();
  for (StandinAgent& a : agents) {
    if (!a.scene) continue;
    a.synced = false;
    if (a.connection.Send(Perception(a)) != Connection::Result::kOk) a.closed = true;
  }
  stepping = false;
}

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
      !Impl::Bind(impl_->config.trainer_port, &impl_->trainer_listener, &impl_->trainer_port, error)) {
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
  for (const StandinAgent& a : impl_->agents) {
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
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > s.config.wall_timeout_s) {
      reason = "wall-clock limit";
      break;
    }
    fds.clear();
    fds.push_back(pollfd{s.agent_listener, POLLIN, 0});
    if (s.trainer_listener >= 0) fds.push_back(pollfd{s.trainer_listener, POLLIN, 0});
    for (const StandinAgent& a : s.agents) fds.push_back(pollfd{a.connection.fd(), POLLIN, 0});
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
    for (StandinAgent& a : s.agents) s.Receive(a);
    s.trainers.erase(std::remove_if(s.trainers.begin(), s.trainers.end(), [&](Connection& t) { return !s.Trainer(t); }),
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
      if (s.config.play_cycles >= 0 && s.kickoff_cycle >= 0 && s.cycle - s.kickoff_cycle + 1 >= s.config.play_cycles) {
        reason = "play-cycle limit";
      }
    }
  }
  for (StandinAgent& a : s.agents) {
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
