// Activity `ScanBall` of LogicalAgent: this file is yours. `kse build` created it once and never overwrites it.
#include "LogicalAgent_activities.h"

namespace LogicalAgent::activities {

// Runs once each time a `ScanBall` state is entered; read and write the blackboard `bb`.
void ScanBall(Blackboard& bb) {
  // kse: skeleton (delete this line once the activity does something)
  static_cast<void>(bb);
}

}  // namespace LogicalAgent::activities
