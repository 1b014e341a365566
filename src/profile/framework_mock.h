// MockFramework: a profile-to-profile pass that lets the console host run a model written for another framework.
//
// `kse build --framework console models/starcraft_bot` type-checks the model against the framework it
// declares (starcraft) and then generates C++ for the profile this pass returns: the console profile
// (its glue and host) plus a stand-in for every name of the framework profile, so the model's
// expressions and activity bindings compile unchanged (docs/profiles.md "Mocked frameworks"):
//   - each instance becomes an owned, scenario-settable blackboard member (`percept.Glitter=true`);
//   - a type with `members:` becomes a plain struct with those fields, an opaque type a small value
//     type its constants tell apart (`Action{1}`, `Action{2}` ...);
//   - each function becomes a stub returning a blackboard field the scenario sets (`idleWorkers()=3`
//     on the console is `stubs.idleWorkers=3`), its arguments evaluated and ignored;
//   - each activity prints `activity NAME` when it runs; the events are the framework's.
// With `real_types` (a model with C++ of its own, written against the framework's real types, e.g.
// models/hunter) the framework's includes, types, constants and build stay, and only its functions,
// activities, glue and host are replaced.
#pragma once

#include <string>

#include "model/profile.h"

namespace kse {

struct MockOptions {
  std::string model;        // the behavior's name: the stand-ins live in namespace MODEL_mock
  bool real_types = false;  // keep the framework's types (and its headers, sources and libraries)
};

/// The type and the blackboard instance that hold the stubbed functions' results.
inline constexpr const char kStubsType[] = "FunctionStubs";
inline constexpr const char kStubsInstance[] = "stubs";

/// The console profile standing in for `framework`; `console` gives the glue, host and naming.
Profile MockFramework(const Profile& framework, const Profile& console, const MockOptions& options);

}  // namespace kse
