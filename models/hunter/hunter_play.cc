// hunter_play.cc: the hunter's activities: the knowledge behind the guards and the moves.
#include "hunter_play.h"

#include <map>
#include <mutex>

#include "hunter_knowledge.h"

namespace hunter::play {
namespace {

// Where each blackboard's knowledge lives. WORKAROUND until a model variable may have a user C++
// type with its header (requested of the emitter; see README.md): then it becomes the blackboard variable
// `knowledge: {type: hunter::HunterKnowledge, header: hunter_knowledge.h}` and this table goes.
// Keyed by the blackboard's address: a blackboard whose `knows` is still false is a new one (a new
// trial, a new world), so whatever an earlier, destroyed blackboard left at that address is replaced.
std::mutex table_mutex;
std::map<const Blackboard*, HunterKnowledge> table;

HunterKnowledge& Knowledge(Blackboard& bb) {
  const std::lock_guard<std::mutex> lock(table_mutex);
  return table[&bb];
}

// Every command ends here: the move for the framework, and whether it leaves the cave.
void Move(Blackboard& bb, Action action) {
  bb.action = action;
  bb.climbed = action == CLIMB;
}

}  // namespace

void Init(Blackboard& bb) {
  if (!bb.knows) {
    {
      const std::lock_guard<std::mutex> lock(table_mutex);
      table[&bb] = HunterKnowledge();
    }
    bb.knows = true;
  }
  Knowledge(bb).StartTry();
}

void Sense(Blackboard& bb) {
  HunterKnowledge& k = Knowledge(bb);
  k.Update(bb.percept);
  bb.glitterHere = k.GlitterHere();
  bb.hasGold = k.HasGold();
  bb.atHome = k.AtHome();
  bb.goldWithinReach = k.GoldWithinReach();
  bb.safeUnvisited = k.SafeUnvisitedReachable();
  bb.shotWorthIt = k.ShotWorthIt();
}

void Grab(Blackboard& bb) { Move(bb, Knowledge(bb).Grab()); }
void Climb(Blackboard& bb) { Move(bb, Knowledge(bb).Climb()); }
void MoveHome(Blackboard& bb) { Move(bb, Knowledge(bb).NextMoveHome()); }
void FetchGold(Blackboard& bb) { Move(bb, Knowledge(bb).NextGoldMove()); }
void Explore(Blackboard& bb) { Move(bb, Knowledge(bb).NextExploreMove()); }
void Shoot(Blackboard& bb) { Move(bb, Knowledge(bb).NextShootMove()); }

}  // namespace hunter::play
