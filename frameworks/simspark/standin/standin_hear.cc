// The stand-in's say and hear: who hears which message this cycle, by the real server's rules.
#include "standin/standin_world.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "simspark/angles.h"

namespace kse::simspark {
// Who hears what this cycle, by the real server's rules: a player always hears its own message;
// of the others' only those said within hear_range metres, and at most one per speaking team
// (team mates and opponents apart) every hear_interval cycles, the first said winning.
void StandinServer::Impl::Hear() {
  const int full = std::max(1, config.hear_interval);
  for (StandinAgent& a : agents) {
    a.hears.clear();
    if (!a.scene || !a.initialised) continue;
    a.mate_capacity = std::min(full, a.mate_capacity + 1);
    a.opponent_capacity = std::min(full, a.opponent_capacity + 1);
    for (const Said& s : says) {
      std::string h = "(hear " + s.team + " ";
      AppendNumber(&h, game_time);
      if (s.from == &a) {
        h += " self ";
      } else {
        const double dx = s.x - a.x, dy = s.y - a.y;
        if (std::hypot(dx, dy) > config.hear_range) continue;
        int& capacity = s.team == a.team ? a.mate_capacity : a.opponent_capacity;
        if (capacity < full) continue;
        capacity -= full;
        h += ' ';
        AppendNumber(&h, Wrap180(std::atan2(dy, dx) / kDeg - a.theta));
        h += ' ';
        ++a.heard_count;
      }
      h += s.text + ")";
      a.hears.push_back(std::move(h));
    }
  }
}

}  // namespace kse::simspark
