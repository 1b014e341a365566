// hunter_play.h: the hunter statechart's user activities, bound in hunter.kse.yaml.
//
// Each activity runs once per entry of its basic state and gets the generated blackboard. `Sense`
// feeds the percept to the hunter's knowledge and writes the answers of its queries into the
// blackboard variables the guards read; each command activity asks the knowledge for its next
// move and puts it into the framework's `action`.
#ifndef HUNTER_PLAY_H
#define HUNTER_PLAY_H

#include "hunter_behavior.h"

namespace hunter::play {

/// `init`: a new try (same world) or, for a fresh blackboard, a new world.
void Init(Blackboard& bb);
/// `sense`: takes in the percept, then updates the guard variables.
void Sense(Blackboard& bb);
/// `grab`, `climb`: GRAB, CLIMB.
void Grab(Blackboard& bb);
void Climb(Blackboard& bb);
/// `goHome`, `giveUp`: the next step home over safe squares (CLIMB once there).
void MoveHome(Blackboard& bb);
/// `fetchGold`: the next step to the gold seen in an earlier try (or of the shot that opens the way).
void FetchGold(Blackboard& bb);
/// `explore`: the next step to the nearest safe unvisited square.
void Explore(Blackboard& bb);
/// `shoot`: the next step of the most useful shot (walk, turn, SHOOT).
void Shoot(Blackboard& bb);

}  // namespace hunter::play

#endif  // HUNTER_PLAY_H
