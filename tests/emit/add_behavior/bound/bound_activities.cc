// The user's activities of the bound model, kept beside the model (compiled in by the generated project).
#include "bound_activities.h"

namespace mine {

void A(bound::Blackboard& bb) { static_cast<void>(bb); }
void B(bound::Blackboard& bb) { static_cast<void>(bb); }

}  // namespace mine
