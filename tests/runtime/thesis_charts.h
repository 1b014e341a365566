// The thesis's wumpie and LogicalAgent charts, built by hand from the Gaia templates of docs/gaia-templates.md.
#pragma once

#include <string>
#include <vector>

#include "test_chart.h"

namespace kse::rt::testing {

/// wumpie = init.(Play|NoPlay)+ / Play = percept.Move / Move = forward|turnLeft|turnRight|grab|shoot|climb
/// Guards: the + loop continues while !flag[0] and ends on flag[0]; Play is taken while !flag[1]
/// (NoPlay is the else); turnLeft on flag[2], grab on flag[3], climb on flag[4], forward is the else.
/// Activities: init Act<1>, percept Act<2>, NoPlay Act<3>, forward..climb Act<10>..Act<15>.
struct Wumpie {
  StateId root, init, loop, play_or_no_play, play, percept, move, no_play;
  std::vector<StateId> moves;  // forward, turnLeft, turnRight, grab, shoot, climb
};
Wumpie BuildWumpie(ChartBuilder& b);

/// LogicalAgent = Init.(Play|NoPlay)+ / Play = [StandUp].(PlayBall|ScanBall) / PlayBall = Turn | Walk
/// Guards: loop while !flag[0]; Play while !flag[1]; StandUp when flag[5] (else skipped); PlayBall
/// when flag[6] (ballFound; ScanBall is the else); Turn when flag[7] (else Walk).
/// Activities: Init 1, NoPlay 3, StandUp 4, ScanBall 5, Turn 6, Walk 7.
struct LogicalAgent {
  StateId root, init, loop, play_or_no_play, play, no_play, opt_stand_up, stand_up, ball, play_ball, scan_ball, turn,
      walk;
};
LogicalAgent BuildLogicalAgent(ChartBuilder& b);

/// The positional Gaia label ("0.3.2.3.3") of a state in a builder's chart.
std::string Label(const ChartBuilder& b, StateId state);

}  // namespace kse::rt::testing
