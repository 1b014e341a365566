// Activity `init` of wumpie: this file is yours. `kse build` created it once and never overwrites it.
#include "wumpie_activities.h"

namespace wumpie::activities {

// Runs once each time a `init` state is entered; read and write the blackboard `bb`.
void init(Blackboard& bb) {
  // kse: skeleton (delete this line once the activity does something)
  static_cast<void>(bb);
}

}  // namespace wumpie::activities
