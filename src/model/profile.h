// A framework profile (frameworks/NAME/profile.yaml): what the generated code may use and how it is hosted.
// Owned by the emitter work (issue 5); extend it there, keep field names stable.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/source_location.h"

namespace kse {

/// A member the blackboard holds for the framework (a profile's `instances:`, docs/profiles.md).
struct ProfileInstance {
  std::string name;
  std::string type;          // C++ type, or a profile type name
  bool by_reference = false;  // bound to a framework object instead of owned
  bool writable = false;     // may the statechart assign it?
  std::string init;          // optional C++ initialiser of a value instance
  std::string doc;
  SourceRange origin;
};

/// A member function of a type, from a C++-like signature `bool (int, Location) const`.
struct ProfileMethod {
  std::string name;
  std::string return_type = "void";
  std::vector<std::string> parameter_types;
  bool is_const = false;  // only const methods may be called in guards
  SourceRange origin;
};

/// A type expressions may use, with its members (name, type) for member access checks.
struct ProfileType {
  std::string name;
  std::string cpp;  // C++ spelling
  std::vector<std::pair<std::string, std::string>> members;
  std::vector<ProfileMethod> methods;
  std::string header;  // model types only: the quoted include path, relative to the model folder
  std::string doc;
  SourceRange origin;

  /// The method called `n`, or nullptr.
  const ProfileMethod* FindMethod(const std::string& n) const {
    for (const ProfileMethod& m : methods) {
      if (m.name == n) return &m;
    }
    return nullptr;
  }
};

/// A named value expressions may use (an enum value, a framework constant).
struct ProfileConstant {
  std::string name;
  std::string type;
  std::string cpp;  // C++ spelling
  SourceRange origin;
};

/// An event the framework raises, with optional payload fields (name, type).
struct ProfileEvent {
  std::string name;
  std::vector<std::pair<std::string, std::string>> fields;
  std::string doc;
  SourceRange origin;
};

/// A function expressions may call, with its signature so the checker can type calls.
struct ProfileFunction {
  std::string name;
  std::string return_type;
  std::vector<std::string> parameter_types;
  std::string cpp;  // C++ expression template, e.g. "bb.world.Idle($0)"
  std::string doc;
  SourceRange origin;
};

/// A base activity the framework provides: a name and the C++ statement it runs.
struct ProfileActivity {
  std::string name;
  std::string cpp;
  std::string doc;
  SourceRange origin;
};

/// A file the glue generates: a path inside the output folder and a `$placeholder$` template.
struct ProfileGlueFile {
  std::string path;
  std::string text;
  SourceRange origin;
};

/// The entry point the framework calls, generated so the user writes no glue.
struct ProfileGlue {
  std::string entry;  // one line for docs and `kse frameworks`
  std::vector<ProfileGlueFile> files;
};

/// A program the generated CMake project builds beside the behavior library.
struct ProfileHost {
  std::string name;
  std::vector<std::string> sources;  // relative to the framework folder
};

/// A loadable module (a CMake MODULE library, named after the model) the framework's own host loads,
/// e.g. a BWAPI AIModule exporting newAIModule/gameInit; built beside the behavior library.
struct ProfileModule {
  std::vector<std::string> sources;    // compiled into the module: glue file paths or framework-relative
  std::vector<std::string> libraries;  // linked into the module besides the behavior library
};

/// Hints for the generated CMakeLists.txt; paths are relative to the framework folder.
struct ProfileBuild {
  std::vector<std::string> include_dirs;
  std::vector<std::string> sources;
  std::vector<std::string> packages;     // find_package(NAME REQUIRED)
  std::vector<std::string> libraries;    // linked into the behavior library
  std::vector<std::string> definitions;  // compile definitions
  std::optional<ProfileHost> host;
  std::optional<ProfileModule> module;
};

/// File suffixes and extra reserved words (framework globals no model name may take).
struct ProfileNaming {
  std::string header_suffix = ".h";
  std::string source_suffix = ".cc";
  std::vector<std::string> reserved;
};

struct Profile {
  std::string name;
  std::string description;
  std::string file;  // the profile.yaml it was read from
  std::string dir;   // the framework folder (build paths are relative to it); "" when embedded
  std::vector<std::string> includes;
  std::vector<ProfileInstance> instances;
  std::vector<ProfileType> types;
  std::vector<ProfileConstant> constants;
  std::vector<ProfileFunction> functions;
  std::vector<ProfileEvent> events;
  std::vector<ProfileActivity> activities;
  ProfileGlue glue;
  ProfileBuild build;
  ProfileNaming naming;
  bool line_directives = false;  // options.line_directives

  /// Lookups by name; nullptr when absent.
  const ProfileInstance* FindInstance(const std::string& n) const { return FindIn(instances, n); }
  const ProfileType* FindType(const std::string& n) const { return FindIn(types, n); }
  const ProfileConstant* FindConstant(const std::string& n) const { return FindIn(constants, n); }
  const ProfileFunction* FindFunction(const std::string& n) const { return FindIn(functions, n); }
  const ProfileEvent* FindEvent(const std::string& n) const { return FindIn(events, n); }
  const ProfileActivity* FindActivity(const std::string& n) const { return FindIn(activities, n); }

 private:
  template <typename T>
  static const T* FindIn(const std::vector<T>& items, const std::string& n) {
    for (const T& item : items) {
      if (item.name == n) return &item;
    }
    return nullptr;
  }
};

}  // namespace kse
