// The C++ emitter: a behavior for the kse runtime and one framework profile (`kse build`).
#pragma once

#include <memory>

#include "emit/emitter.h"

namespace kse {

/// Generates `<model>_behavior.{h,cc}`, `<model>_activities.h`, the profile's glue, a CMakeLists.txt
/// and (user-owned) activity skeletons; see docs/profiles.md "Generated files".
std::unique_ptr<Emitter> NewCppEmitter();

}  // namespace kse
