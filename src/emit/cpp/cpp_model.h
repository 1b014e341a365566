// Internal to the C++ emitter: what it derives from a chart and a profile before printing.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "emit/namer.h"
#include "emit/printer.h"
#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/statechart.h"

namespace kse::cpp {

/// How one activity (a unique basic-state name) is implemented.
struct ActivityPlan {
  enum class Kind { kProfile, kUser, kSkeleton };
  std::string name;  // the basic state's name: a validated identifier
  Kind kind = Kind::kSkeleton;
  const ProfileActivity* profile = nullptr;  // kProfile
  std::string call;                          // kUser: qualified function name
  std::string header;                        // kUser: header declaring it ("" = kse declares it)
};

/// One generated guard or action function.
struct FunctionPlan {
  std::string name;  // Guard_Init_to_Play, Action_Init_to_Play
  std::string body;  // C++ statements (guard: a `return` statement)
  bool uses_bb = false;
  bool uses_k = false;
};

/// Everything the printers need, in model order.
struct Plan {
  std::string model;      // namespace and file prefix
  std::string live_file;  // model-root relative file names for comments
  std::string annotations_file;
  std::vector<std::string> events;  // event table: model events, then profile events, then undeclared triggers
  std::vector<std::string> timers;  // in order of first use
  std::vector<ActivityPlan> activities;
  std::map<std::string, size_t> activity_index;  // basic-state name -> activities[i]
  std::vector<int> transition_order;             // transition indices grouped by source, model order inside
  std::vector<std::string> state_names;          // per state: its identifier (Namer::StateNames), kName is its enumerator
  std::vector<std::string> transition_names;     // per transition: Source_to_Target, unique (Guard_, Action_, Fire_ + it)
  std::vector<FunctionPlan> guards;              // per transition (empty name = unguarded)
  std::vector<FunctionPlan> actions;             // per transition (empty name = no action)
  std::vector<std::vector<FunctionPlan>> parts;  // per transition: subexpressions nested too deeply, callees first
  std::vector<int> transition_event;             // per transition: event index or -1
  std::vector<std::string> transition_source;    // per transition: "wumpie.kse.yaml:14" or "wumpie.live:3"
  std::vector<int> transition_line;              // per transition: the line for #line, 0 = none
  bool uses_messages = false;                    // some trigger tests a message payload
  std::string behavior_header, behavior_source, activities_header;
};

/// Builds the plan; reports names that cannot be C++ and unresolvable expressions. False on error.
bool BuildPlan(const Statechart& chart, const Profile& profile, const Namer& namer, Plan& plan,
               DiagnosticSink& sink);

/// The C++ type of a model or profile type name: bool, int, double, std::string, or the profile's spelling.
std::string CppType(const Profile& profile, const std::string& type);

/// The activity a basic state runs: its name without a `#N` repeat suffix (`a#2` -> `a`).
std::string ActivityOf(const State& state);

/// The file name part of a diagnostic file name: "models/wumpie/wumpie.live" -> "wumpie.live".
std::string BaseName(const std::string& file);

/// The printers (cpp_files.cc, cpp_project.cc); each returns the file's text.
std::string PrintBehaviorHeader(const Statechart& chart, const Profile& profile, const Plan& plan);
std::string PrintBehaviorSource(const Statechart& chart, const Profile& profile, const Plan& plan);
std::string PrintActivitiesHeader(const Profile& profile, const Plan& plan);
std::string PrintSkeleton(const Plan& plan, const ActivityPlan& activity);
/// NAME::CompiledMachine's definitions (cpp_step.cc): the chart's step as straight-line code.
std::string PrintCompiledStep(const Statechart& chart, const Plan& plan);
/// The behavior source's chart tables (cpp_tables.cc): kStates, kTransitions and kChart.
void PrintChartTables(Printer& p, const Statechart& chart, const Plan& plan);
/// CompiledMachine's private declarations (cpp_step.cc): one line per function PrintCompiledStep defines.
std::string PrintCompiledStepDeclarations(const Statechart& chart, const Plan& plan);
/// Charts up to this many states get a compiled step; larger ones run the table engine. The step is
/// plain functions, one `switch` per region, a function per child in a large region, yet g++ -O2
/// still spends about 12 ms per state on it (W4, a ring of 1000 states: 12.4 CPU s, 374 MiB, against
/// 3 s), where the table engine's chart is a row of constant data (docs/performance.md).
inline constexpr size_t kMaxCompiledStates = 256;
inline bool CompilesStep(const Statechart& chart) { return chart.states.size() <= kMaxCompiledStates; }
std::string PrintCMakeLists(const Profile& profile, const Plan& plan, const std::vector<std::string>& sources);

}  // namespace kse::cpp
