// hunter_play.cc: the hunter's activities: each move the knowledge plans, handed to the framework.
#include "hunter_play.h"

namespace hunter::play {
namespace {

// Every command ends here: the move for the framework, and whether it leaves the cave.
void Move(Blackboard& bb, Action action) {
  bb.action = action;
  bb.climbed = action == CLIMB;
}

}  // namespace

void Init(Blackboard& bb) { bb.knowledge.StartTry(); }
void Sense(Blackboard& bb) { bb.knowledge.Update(bb.percept); }
void Grab(Blackboard& bb) { Move(bb, bb.knowledge.Grab()); }
void Climb(Blackboard& bb) { Move(bb, bb.knowledge.Climb()); }
void MoveHome(Blackboard& bb) { Move(bb, bb.knowledge.NextMoveHome()); }
void FetchGold(Blackboard& bb) { Move(bb, bb.knowledge.NextGoldMove()); }
void Explore(Blackboard& bb) { Move(bb, bb.knowledge.NextExploreMove()); }
void Shoot(Blackboard& bb) { Move(bb, bb.knowledge.NextShootMove()); }
void TakeRisk(Blackboard& bb) { Move(bb, bb.knowledge.NextRiskyMove()); }

}  // namespace hunter::play
