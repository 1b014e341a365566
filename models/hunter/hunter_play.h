// hunter_play.h: the hunter statechart's user activities, bound in hunter.kse.yaml.
//
// Each activity runs once per entry of its basic state and gets the generated blackboard, which
// holds the hunter's knowledge (`bb.knowledge`, a hunter::HunterKnowledge). `Sense` feeds it the
// percept; the guards then call its const queries; each command activity asks it for its next
// move and puts that into the framework's `action`.
#ifndef HUNTER_PLAY_H
#define HUNTER_PLAY_H

#include "hunter_behavior.h"

namespace hunter::play {

/// `init`: a new try in the same world (the knowledge of earlier tries is kept).
void Init(Blackboard& bb);
/// `sense`: takes in the percept of this move.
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
/// `takeRisk`: the next step onto the unproven square worth the risk (walk, turn, step in).
void TakeRisk(Blackboard& bb);

}  // namespace hunter::play

#endif  // HUNTER_PLAY_H
