// The stand-in's commands: an agent's frames read, and last cycle's init, beam, say and effectors applied.
#include "standin/standin_world.h"

#include <string>

#include "simspark/angles.h"
#include "simspark/team_messages.h"

namespace kse::simspark {
namespace {

int EffectorJoint(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (EffectorName(j) == name) return j;
  }
  return -1;
}

}  // namespace

void StandinServer::Impl::Receive(StandinAgent& a) {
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

void StandinServer::Impl::Init(StandinAgent& a, std::int32_t n) {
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
      for (const StandinAgent& o : agents) taken |= o.initialised && o.team == team && o.unum == unum;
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

void StandinServer::Impl::Apply(StandinAgent& a) {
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
      bool allowed = mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft || mode == PlayMode::kGoalRight;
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

}  // namespace kse::simspark
