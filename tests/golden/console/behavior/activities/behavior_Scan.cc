// Activity `Scan` of behavior: this file is yours. `kse build` created it once and never overwrites it.
#include "behavior_activities.h"

namespace behavior::activities {

// Runs once each time a `Scan` state is entered; read and write the blackboard `bb`.
void Scan(Blackboard& bb) {
  // kse: skeleton (delete this line once the activity does something)
  static_cast<void>(bb);
}

}  // namespace behavior::activities
