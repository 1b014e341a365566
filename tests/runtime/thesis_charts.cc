// The thesis charts, from the Gaia templates, with the guards and activities their tests use.
#include "thesis_charts.h"

namespace kse::rt::testing {

Wumpie BuildWumpie(ChartBuilder& b) {
  Wumpie w{};
  w.root = b.Or(kNoState, "wumpie");
  const auto top = b.Sequence(w.root, {"init", "(Play|NoPlay)+"}, {Kind::kBasic, Kind::kOr});
  w.init = top[0];
  w.loop = top[1];
  w.play_or_no_play = b.Plus(w.loop, "(Play|NoPlay)", Kind::kOr);
  const auto pn = b.Choice(w.play_or_no_play, {"Play", "NoPlay"}, {Kind::kOr, Kind::kBasic});
  w.play = pn[0];
  w.no_play = pn[1];
  const auto pl = b.Sequence(w.play, {"percept", "Move"}, {Kind::kBasic, Kind::kOr});
  w.percept = pl[0];
  w.move = pl[1];
  w.moves = b.Choice(w.move, {"forward", "turnLeft", "turnRight", "grab", "shoot", "climb"});

  b.SetGuard(w.play_or_no_play, w.play_or_no_play, &NotFlag<0>);
  b.SetGuard(w.play_or_no_play, b.Child(w.loop, "end"), &Flag<0>);
  b.SetGuard(b.Child(w.play_or_no_play, "condition"), w.play, &NotFlag<1>);
  const StateId move_choice = b.Child(w.move, "condition");
  b.SetGuard(move_choice, w.moves[1], &Flag<2>);
  b.SetGuard(move_choice, w.moves[3], &Flag<3>);
  b.SetGuard(move_choice, w.moves[5], &Flag<4>);
  b.SetGuard(move_choice, w.moves[2], &Flag<15>);  // turnRight, shoot: never in these tests
  b.SetGuard(move_choice, w.moves[4], &Flag<15>);
  b.SetActivity(w.init, &Act<1>);
  b.SetActivity(w.percept, &Act<2>);
  b.SetActivity(w.no_play, &Act<3>);
  b.SetActivity(w.moves[0], &Act<10>);
  b.SetActivity(w.moves[1], &Act<11>);
  b.SetActivity(w.moves[2], &Act<12>);
  b.SetActivity(w.moves[3], &Act<13>);
  b.SetActivity(w.moves[4], &Act<14>);
  b.SetActivity(w.moves[5], &Act<15>);
  return w;
}

LogicalAgent BuildLogicalAgent(ChartBuilder& b) {
  LogicalAgent a{};
  a.root = b.Or(kNoState, "LogicalAgent");
  const auto top = b.Sequence(a.root, {"Init", "(Play|NoPlay)+"}, {Kind::kBasic, Kind::kOr});
  a.init = top[0];
  a.loop = top[1];
  a.play_or_no_play = b.Plus(a.loop, "(Play|NoPlay)", Kind::kOr);
  const auto pn = b.Choice(a.play_or_no_play, {"Play", "NoPlay"}, {Kind::kOr, Kind::kBasic});
  a.play = pn[0];
  a.no_play = pn[1];
  const auto pl = b.Sequence(a.play, {"[StandUp]", "(PlayBall|ScanBall)"}, {Kind::kOr, Kind::kOr});
  a.opt_stand_up = pl[0];
  a.ball = pl[1];
  a.stand_up = b.Option(a.opt_stand_up, "StandUp");
  const auto ball = b.Choice(a.ball, {"PlayBall", "ScanBall"}, {Kind::kOr, Kind::kBasic});
  a.play_ball = ball[0];
  a.scan_ball = ball[1];
  const auto tw = b.Choice(a.play_ball, {"Turn", "Walk"});
  a.turn = tw[0];
  a.walk = tw[1];

  b.SetGuard(a.play_or_no_play, a.play_or_no_play, &NotFlag<0>);
  b.SetGuard(a.play_or_no_play, b.Child(a.loop, "end"), &Flag<0>);
  b.SetGuard(b.Child(a.play_or_no_play, "condition"), a.play, &NotFlag<1>);
  b.SetGuard(b.Child(a.opt_stand_up, "condition"), a.stand_up, &Flag<5>);
  b.SetGuard(b.Child(a.ball, "condition"), a.play_ball, &Flag<6>);
  b.SetGuard(b.Child(a.play_ball, "condition"), a.turn, &Flag<7>);
  b.SetActivity(a.init, &Act<1>);
  b.SetActivity(a.no_play, &Act<3>);
  b.SetActivity(a.stand_up, &Act<4>);
  b.SetActivity(a.scan_ball, &Act<5>);
  b.SetActivity(a.turn, &Act<6>);
  b.SetActivity(a.walk, &Act<7>);
  return a;
}

std::string Label(const ChartBuilder& b, StateId state) {
  const auto& rows = b.states();
  std::string label;
  for (StateId s = state; rows[static_cast<size_t>(s)].parent != kNoState; s = rows[static_cast<size_t>(s)].parent) {
    int position = 1;
    for (StateId c = rows[static_cast<size_t>(rows[static_cast<size_t>(s)].parent)].first_child; c != s;
         c = rows[static_cast<size_t>(c)].next_sibling) {
      ++position;
    }
    label = "." + std::to_string(position) + label;
  }
  return "0" + label;
}

}  // namespace kse::rt::testing
