// Activity `NoPlay` of behavior: this file is yours. `kse build` created it once and never overwrites it.
#include "behavior_activities.h"

namespace behavior::activities {

// Runs once each time a `NoPlay` state is entered; read and write the blackboard `bb`.
void NoPlay(Blackboard& bb) {
  // kse: skeleton (delete this line once the activity does something)
  static_cast<void>(bb);
}

}  // namespace behavior::activities
