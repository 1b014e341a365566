// The console host for LogicalAgent: one scenario line -> variable assignments and events -> one step.
//
//   console [--tick MS] [SCENARIO]      (no SCENARIO: read stdin)
//
// Each scenario line holds items separated by spaces; `#` starts a comment:
//   NAME=VALUE   sets a model variable (true/false, 3, 2.5, text) or an instance member (percept.Bump=true)
//   NAME()=VALUE sets what the stub of function NAME returns (a model of another framework, mocked)
//   NAME         posts the event NAME
//   +MS          advances the clock by MS more milliseconds before this step
//   tick         nothing: just step
// Lines with no item (blank or comment only) do not step. Before each step the clock advances by
// --tick milliseconds (default 100). After each step it prints `N: <active leaf states>`.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "LogicalAgent_behavior.h"
#include "kse/runtime/clock.h"

namespace {

const char kUsage[] = "usage: console [--tick MS] [SCENARIO]\n";

bool ParseMs(const std::string& text, long* out) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 0) return false;
  *out = value;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  long tick = 100;
  const char* scenario = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg == "--tick" && i + 1 < argc && ParseMs(argv[i + 1], &tick)) {
      ++i;
    } else if (arg[0] != '-' && scenario == nullptr) {
      scenario = argv[i];
    } else {
      std::fprintf(stderr, "console: bad argument '%s'\n%s", argv[i], kUsage);
      return 2;
    }
  }
  std::ifstream file;
  std::istream* in = &std::cin;
  if (scenario != nullptr) {
    file.open(scenario);
    if (!file) {
      std::fprintf(stderr, "console: cannot open '%s'\n", scenario);
      return 2;
    }
    in = &file;
  }
  kse::rt::ManualClock clock;
  LogicalAgent::Behavior behavior(&clock);
  if (!behavior.machine().IsValid()) return 1;
  behavior.Start();
  std::printf("start: %s\n", behavior.ConfigurationText().c_str());
  int errors = 0;
  int line_number = 0;
  int step = 0;
  std::string line;
  while (std::getline(*in, line)) {
    ++line_number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream items(line);
    std::string item;
    bool any = false;
    long extra = 0;
    while (items >> item) {
      any = true;
      const size_t eq = item.find('=');
      long ms = 0;
      if (item == "tick") continue;
      if (item[0] == '+' && ParseMs(item.substr(1), &ms)) {
        extra += ms;
      } else if (eq != std::string::npos) {
        std::string name = item.substr(0, eq);
        // A mocked framework's function stubs are the blackboard's `stubs` members.
        if (name.size() > 2 && name.compare(name.size() - 2, 2, "()") == 0) name = "stubs." + name.substr(0, name.size() - 2);
        if (!behavior.SetVariable(name, item.substr(eq + 1))) {
          std::fprintf(stderr, "console: line %d: unknown variable or bad value in '%s'\n", line_number, item.c_str());
          ++errors;
        }
      } else if (!behavior.PostEvent(item)) {
        std::fprintf(stderr, "console: line %d: unknown event '%s'\n", line_number, item.c_str());
        ++errors;
      }
    }
    if (!any) continue;
    clock.Advance(tick + extra);
    const kse::rt::StepResult result = behavior.Step();
    ++step;
    std::printf("%d: %s\n", step, behavior.ConfigurationText().c_str());
    if (result.status == kse::rt::StepStatus::kError) {
      std::fprintf(stderr, "console: the behavior stopped with an error at step %d\n", step);
      return 1;
    }
  }
  std::printf("%s after %d steps\n", behavior.machine().IsFinished() ? "finished" : "running", step);
  return errors == 0 ? 0 : 1;
}
