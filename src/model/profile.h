// A framework profile (frameworks/NAME/profile.yaml): what the generated code may use and how it is hosted.
// Owned by the emitter work (issue 5); extend it there, keep field names stable.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/source_location.h"

namespace kse {

/// A member the blackboard holds for the framework (SPEC §7 "instances").
struct ProfileInstance {
  std::string name;
  std::string type;          // C++ type, or a profile type name
  bool by_reference = false;  // bound to a framework object instead of owned
  bool writable = false;     // may the statechart assign it?
  std::string doc;
  SourceRange origin;
};

/// A type expressions may use, with its members (name, type) for member access checks.
struct ProfileType {
  std::string name;
  std::string cpp;  // C++ spelling
  std::vector<std::pair<std::string, std::string>> members;
  SourceRange origin;
};

/// A function expressions may call, with its signature so the checker can type calls.
struct ProfileFunction {
  std::string name;
  std::string return_type;
  std::vector<std::string> parameter_types;
  std::string cpp;  // C++ expression template, e.g. "bb.world.Idle($0)"
  SourceRange origin;
};

/// A base activity the framework provides: a name and the C++ statement it runs.
struct ProfileActivity {
  std::string name;
  std::string cpp;
  std::string doc;
  SourceRange origin;
};

struct Profile {
  std::string name;
  std::string description;
  std::string file;  // the profile.yaml it was read from
  std::vector<std::string> includes;
  std::vector<ProfileInstance> instances;
  std::vector<ProfileType> types;
  std::vector<ProfileFunction> functions;
  std::vector<ProfileActivity> activities;
};

}  // namespace kse
