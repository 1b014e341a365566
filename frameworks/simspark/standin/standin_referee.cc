// The stand-in's referee (kick-off, its timeout, game over) and trainer commands (kickOff, playMode).
#include "standin/standin_world.h"

#include <string>

namespace kse::simspark {
void StandinServer::Impl::Referee() {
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

void StandinServer::Impl::SetMode(PlayMode m) {
  if (kickoff_cycle < 0 && m != PlayMode::kBeforeKickOff) {
    kickoff_cycle = stepping ? cycle : cycle + 1;
  }
  mode = m;
  mode_since = game_time;
}

// Returns false once the trainer has gone.
bool StandinServer::Impl::Trainer(Connection& t) {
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

}  // namespace kse::simspark
