// Activity `GoToPosition` of Goalie: this file is yours. `kse build` created it once and never overwrites it.
#include "Goalie_activities.h"

namespace Goalie::activities {

// Runs once each time a `GoToPosition` state is entered; read and write the blackboard `bb`.
void GoToPosition(Blackboard& bb) {
  // kse: skeleton (delete this line once the activity does something)
  static_cast<void>(bb);
}

}  // namespace Goalie::activities
