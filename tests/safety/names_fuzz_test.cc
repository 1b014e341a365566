// The naming rule, fuzzed: seeded random identifiers (keywords, macros the compilers really define,
// names of the generated code and the runtime, accessor-style names, random ones) go through
// `kse check`; for every batch check accepts, `kse build` must succeed and the generated C++ must
// compile with g++ and clang++ (-std=gnu++17 -Wall -Wextra -Wpedantic -Werror).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shell.h"

namespace {

namespace fs = std::filesystem;
using kse::testing::ReadFile;
using kse::testing::Shell;
using kse::testing::WriteFile;

/// splitmix64: the same draws on every platform and standard library (std::*_distribution is not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  size_t Below(size_t n) { return static_cast<size_t>(Next() % n); }
  template <typename T>
  const T& Pick(const std::vector<T>& v) { return v[Below(v.size())]; }

 private:
  std::uint64_t state_;
};

bool IsIdentifier(const std::string& s) {
  static const std::regex kIdentifier("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, kIdentifier);
}

/// The identifiers of `text` (C++ source), each once.
std::set<std::string> Identifiers(const std::string& text) {
  static const std::regex kWord("[A-Za-z_][A-Za-z0-9_]*");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kWord); it != std::sregex_iterator(); ++it) {
    out.insert(it->str());
  }
  return out;
}

/// A translation unit including what generated code and a framework's headers typically include.
fs::path HeadersUnit(const fs::path& work) {
  const fs::path tu = work / "headers.cc";
  WriteFile(tu, "#include <cassert>\n#include <cerrno>\n#include <climits>\n#include <cmath>\n#include <csignal>\n"
                "#include <cstdint>\n#include <cstdio>\n#include <cstdlib>\n#include <cstring>\n#include <ctime>\n"
                "#include <iostream>\n#include <iterator>\n#include <string>\n#include <string_view>\n"
                "#include <thread>\n#include <vector>\n#include \"kse/runtime/runtime.h\"\n"
                "#include \"kse/runtime/message_hub.h\"\n#include \"kse/runtime/threaded_runner.h\"\n");
  return tu;
}

/// Every macro `compiler` defines in HeadersUnit (predefined ones too).
std::set<std::string> CompilerMacros(const std::string& compiler, const fs::path& work) {
  const fs::path tu = HeadersUnit(work);
  const fs::path out = work / "macros.txt";
  const std::string command = compiler + " -std=gnu++17 -dM -E -I " + KSE_RUNTIME_INCLUDE + " " + tu.string();
  EXPECT_EQ(Shell(command, out), 0) << ReadFile(out);
  std::set<std::string> names;
  std::istringstream lines(ReadFile(out));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#define ", 0) != 0) continue;
    const std::string name = line.substr(8, line.find_first_of(" (", 8) - 8);
    names.insert(name);
  }
  return names;
}

/// The pools a draw takes names from: each a class of names that could break generated C++.
/// Every identifier of HeadersUnit after preprocessing: the names the headers declare (global
/// functions and types such as snprintf or tm among them), their members and parameters.
std::set<std::string> LibraryIdentifiers(const std::string& compiler, const fs::path& work) {
  const fs::path out = work / "preprocessed.txt";
  EXPECT_EQ(Shell(compiler + " -std=gnu++17 -E -P -I " + KSE_RUNTIME_INCLUDE + " " + HeadersUnit(work).string(), out), 0);
  std::set<std::string> names;
  for (const std::string& n : Identifiers(ReadFile(out))) {
    if (n[0] != '_' && n.find("__") == std::string::npos) names.insert(n);
  }
  return names;
}

struct Pools {
  std::vector<std::string> keywords;   // keywords and alternative tokens
  std::vector<std::string> macros;     // macros g++ and clang++ define (predefined and from headers)
  std::vector<std::string> generated;  // identifiers of generated code and of the runtime's headers
  std::vector<std::string> library;    // identifiers of the standard headers (see LibraryIdentifiers)
  std::vector<std::string> plain;      // ordinary words a user would write
};

std::string RandomIdentifier(Rng& rng) {
  static const std::string kFirst = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_";
  static const std::string kRest = kFirst + "0123456789";
  std::string s(1, kFirst[rng.Below(kFirst.size())]);
  const size_t n = rng.Below(8);
  for (size_t i = 0; i < n; ++i) s += kRest[rng.Below(kRest.size())];
  return s;
}

/// One name: mostly risky, sometimes random, sometimes derived from a name drawn before.
std::string Draw(Rng& rng, const Pools& pools, const std::vector<std::string>& earlier) {
  switch (rng.Below(10)) {
    case 0: return rng.Pick(pools.keywords);
    case 1: return rng.Pick(pools.macros);
    case 2: return rng.Pick(pools.library);
    case 3:
    case 4: return rng.Pick(pools.generated);
    case 5: {  // a name the generator derives from another one
      static const std::vector<std::string> kPrefixes = {"getVar_", "setVar_", "kEvent_", "kTimer_", "kRole_",
                                                         "Act_", "Guard_", "Action_", "activities_"};
      return rng.Pick(kPrefixes) + (earlier.empty() ? std::string("x") : rng.Pick(earlier));
    }
    case 6: return "_" + rng.Pick(pools.plain);
    case 7: return rng.Pick(pools.plain) + "__" + rng.Pick(pools.plain);
    case 8: return RandomIdentifier(rng);
    default: return rng.Pick(pools.plain);
  }
}

/// A model of one draw: its name, variables, events, timers, roles and activities.
struct Batch {
  std::string model;
  std::vector<std::pair<std::string, std::string>> variables;  // name, type
  std::vector<std::string> events, timers, roles, activities;
};

std::string YamlKey(const std::string& s) { return "\"" + s + "\""; }

/// The .live and .kse.yaml of a batch: a sequence of its activities, each transition using some of
/// its names (a guard on a variable, an event trigger, a timer armed and checked, a message sent).
void WriteModel(const Batch& b, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string live = b.model + " = ";
  for (size_t i = 0; i < b.activities.size(); ++i) live += (i > 0 ? " . " : "") + b.activities[i];
  WriteFile(dir / (b.model + ".live"), live + "\n");
  std::string yaml = "variables:\n";
  for (const auto& [name, type] : b.variables) yaml += "  " + YamlKey(name) + ": " + type + "\n";
  yaml += "events: [";
  for (size_t i = 0; i < b.events.size(); ++i) yaml += (i > 0 ? ", " : "") + YamlKey(b.events[i]);
  yaml += "]\nroles: {";
  for (size_t i = 0; i < b.roles.size(); ++i) yaml += (i > 0 ? ", " : "") + YamlKey(b.roles[i]) + ": " + std::to_string(i + 1);
  yaml += "}\ntransitions:\n";
  std::vector<std::string> states = {"start"};
  states.insert(states.end(), b.activities.begin(), b.activities.end());
  states.push_back("end");
  for (size_t i = 0; i + 1 < states.size(); ++i) {
    std::string trigger, guard, actions;
    if (!b.events.empty() && i % 3 == 1) trigger = b.events[i % b.events.size()];
    if (!b.variables.empty()) {
      const auto& [name, type] = b.variables[i % b.variables.size()];
      guard = type == "bool" ? name : type == "string" ? name + " == \\\"a\\\"" : name + " > 0";
    }
    if (!b.timers.empty()) {
      const std::string& t = b.timers[i % b.timers.size()];
      actions = "TimeoutAction." + t + ".5";
      if (i > 0 && i - 1 < b.timers.size()) guard += (guard.empty() ? "" : " && ") + ("TimeoutCheck(" + b.timers[i - 1] + ")");
    }
    if (!b.events.empty() && !b.roles.empty() && i % 4 == 2) {
      actions += (actions.empty() ? "" : "; ") + ("send " + b.events[0] + "(" + b.roles[i % b.roles.size()] + ", hi)");
    }
    if (!b.variables.empty() && i % 2 == 0) {
      const auto& [name, type] = b.variables[(i / 2) % b.variables.size()];
      const std::string value = type == "bool" ? "true" : type == "string" ? "\\\"b\\\"" : "1";
      actions += (actions.empty() ? "" : "; ") + (name + " = " + value);
    }
    std::string expr = trigger + (guard.empty() ? "" : "[" + guard + "]") + (actions.empty() ? "" : "/" + actions);
    yaml += "  " + YamlKey(states[i] + " -> " + states[i + 1]) + ": \"" + expr + "\"\n";
  }
  // Every timer is armed above; one checked nowhere else is checked here (no "never checked" noise).
  WriteFile(dir / (b.model + ".kse.yaml"), yaml);
}

/// The names quoted in error lines of a `kse check` log: the ones check rejected.
std::set<std::string> RejectedNames(const std::string& log) {
  std::set<std::string> out;
  static const std::regex kQuoted("'([A-Za-z0-9_]+)'");
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(": error: ") == std::string::npos) continue;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), kQuoted); it != std::sregex_iterator(); ++it) {
      out.insert((*it)[1].str());
    }
  }
  return out;
}

bool Drop(std::vector<std::string>& names, const std::set<std::string>& rejected) {
  const size_t before = names.size();
  names.erase(std::remove_if(names.begin(), names.end(), [&](const std::string& n) { return rejected.count(n) != 0; }),
              names.end());
  return names.size() != before;
}

class NamesFuzz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in a process of its own, two at a time: each process gets a folder named
    // after its --gtest_filter, so one process's clean start never removes another's batches.
    std::string run = ::testing::GTEST_FLAG(filter);
    for (char& c : run) {
      if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '.' && c != '_') c = '_';
    }
    work_ = fs::path(KSE_FUZZ_WORK) / run;
    fs::remove_all(work_);
    fs::create_directories(work_);
    std::set<std::string> macros = CompilerMacros(KSE_CXX, work_);
    if (std::string(KSE_CLANGXX).empty() == false) {
      const std::set<std::string> more = CompilerMacros(KSE_CLANGXX, work_);
      macros.insert(more.begin(), more.end());
    }
    // The macros a user could name something: the others start with '_' and are drawn as such.
    for (const std::string& m : macros) {
      if (m[0] != '_' && m.find("__") == std::string::npos) pools_.macros.push_back(m);
    }
    const std::set<std::string> library = LibraryIdentifiers(KSE_CXX, work_);
    pools_.library.assign(library.begin(), library.end());
    pools_.keywords = {"alignas", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case",
                       "catch", "char", "char8_t", "class", "compl", "concept", "const", "constexpr",
                       "continue", "co_await", "decltype", "default", "delete", "do", "double", "else", "enum",
                       "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline",
                       "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr",
                       "operator", "or", "or_eq", "private", "protected", "public", "register", "requires",
                       "return", "short", "signed", "sizeof", "static", "struct", "switch", "template", "this",
                       "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
                       "virtual", "void", "volatile", "while", "xor", "xor_eq", "final", "override", "import",
                       "module"};
    pools_.plain = {"x", "y", "ball", "goal", "speed", "count", "seen", "done", "value", "name", "state", "step",
                    "mode", "kick", "Scan", "Walk", "timer", "text", "data", "k", "id", "self", "role", "event"};
    // Names of a generated behavior and of the runtime: what a model name could shadow.
    Batch reference{"ref", {{"seen", "bool"}, {"n", "int"}}, {"go"}, {"t"}, {"me"}, {"a", "b"}};
    const fs::path dir = work_ / "reference";
    WriteModel(reference, dir);
    const fs::path log = work_ / "reference.log";
    ASSERT_EQ(Shell(std::string(KSE_BIN) + " build -o " + (dir / "out").string() + " " + (dir / "ref.live").string(), log), 0)
        << ReadFile(log);
    std::set<std::string> generated;
    for (const auto& entry : fs::recursive_directory_iterator(dir / "out")) {
      if (entry.is_regular_file()) {
        const std::set<std::string> ids = Identifiers(ReadFile(entry.path()));
        generated.insert(ids.begin(), ids.end());
      }
    }
    for (const auto& entry : fs::directory_iterator(fs::path(KSE_RUNTIME_INCLUDE) / "kse" / "runtime")) {
      const std::set<std::string> ids = Identifiers(ReadFile(entry.path()));
      generated.insert(ids.begin(), ids.end());
    }
    pools_.generated.assign(generated.begin(), generated.end());
  }

  static fs::path work_;
  static Pools pools_;
};

fs::path NamesFuzz::work_;
Pools NamesFuzz::pools_;

// Batches of about 60 names each, through check, then build and compile: ~1 s of compilers each.
TEST_F(NamesFuzz, EveryNameCheckAcceptsCompilesWithGccAndClang) {
  constexpr int kBatches = 8;
  Rng rng(0x6b7365u);  // "kse"
  int drawn = 0;
  int accepted = 0;
  std::set<std::string> rejected_all;
  static const std::vector<std::string> kTypes = {"bool", "int", "double", "string"};
  for (int round = 0; round < kBatches; ++round) {
    Batch b;
    std::vector<std::string> earlier;
    auto draw = [&] {
      std::string n = Draw(rng, pools_, earlier);
      earlier.push_back(n);
      ++drawn;
      return n;
    };
    // The model's name is also the .live file's: only identifiers.
    do b.model = draw(); while (!IsIdentifier(b.model));
    for (int i = 0; i < 24; ++i) b.variables.push_back({draw(), kTypes[rng.Below(kTypes.size())]});
    for (int i = 0; i < 8; ++i) b.events.push_back(draw());
    for (int i = 0; i < 6; ++i) b.timers.push_back(draw());
    for (int i = 0; i < 3; ++i) b.roles.push_back(draw());
    for (int i = 0; i < 14; ++i) {
      const std::string n = draw();
      if (IsIdentifier(n)) b.activities.push_back(n);
    }
    // Duplicates within a kind are another error than naming: keep the first.
    auto unique = [](std::vector<std::string>& v) {
      std::set<std::string> seen;
      v.erase(std::remove_if(v.begin(), v.end(), [&](const std::string& n) { return !seen.insert(n).second; }), v.end());
    };
    unique(b.events);
    unique(b.timers);
    unique(b.roles);
    unique(b.activities);
    {
      std::set<std::string> seen;
      b.variables.erase(std::remove_if(b.variables.begin(), b.variables.end(),
                                       [&](const auto& v) { return !seen.insert(v.first).second; }),
                        b.variables.end());
    }
    // Check, dropping what it rejects, until it accepts what is left.
    const fs::path dir = work_ / ("batch" + std::to_string(round));
    const fs::path log = work_ / ("batch" + std::to_string(round) + ".check.log");
    bool ok = false;
    for (int attempt = 0; attempt < 8 && !ok; ++attempt) {
      WriteModel(b, dir);
      const std::string live = (dir / (b.model + ".live")).string();
      if (Shell(std::string(KSE_BIN) + " check " + live, log) == 0) {
        ok = true;
        break;
      }
      const std::set<std::string> rejected = RejectedNames(ReadFile(log));
      ASSERT_FALSE(rejected.empty()) << "check failed without naming a name:\n" << ReadFile(log);
      rejected_all.insert(rejected.begin(), rejected.end());
      if (rejected.count(b.model) != 0) b.model = "m" + std::to_string(round);
      std::vector<std::string> names;
      for (const auto& v : b.variables) names.push_back(v.first);
      const bool dropped_variable = Drop(names, rejected);
      if (dropped_variable) {
        b.variables.erase(std::remove_if(b.variables.begin(), b.variables.end(),
                                         [&](const auto& v) { return rejected.count(v.first) != 0; }),
                          b.variables.end());
      }
      Drop(b.events, rejected);
      Drop(b.timers, rejected);
      Drop(b.roles, rejected);
      Drop(b.activities, rejected);
      if (b.activities.empty()) b.activities.push_back("a" + std::to_string(round));
    }
    ASSERT_TRUE(ok) << "batch " << round << " still rejected:\n" << ReadFile(log);
    accepted += static_cast<int>(b.variables.size() + b.events.size() + b.timers.size() + b.roles.size() +
                                 b.activities.size() + 1);

    // Build, then compile every generated source with both compilers.
    const fs::path out = dir / "out";
    const fs::path build_log = work_ / ("batch" + std::to_string(round) + ".build.log");
    ASSERT_EQ(Shell(std::string(KSE_BIN) + " build -o " + out.string() + " " + (dir / (b.model + ".live")).string(),
                  build_log), 0)
        << "check accepted batch " << round << " but build failed:\n" << ReadFile(build_log) << ReadFile(dir / (b.model + ".kse.yaml"));
    // The skeletons in one translation unit (they only define NAME::activities functions).
    std::string unity;
    for (const auto& entry : fs::directory_iterator(out / "activities")) unity += "#include \"" + entry.path().string() + "\"\n";
    WriteFile(out / "all_activities.cc", unity);
    const std::string sources = (out / (b.model + "_behavior.cc")).string() + " " + (out / "console_main.cc").string() +
                                " " + (out / "all_activities.cc").string();
    for (const std::string& compiler : {std::string(KSE_CXX), std::string(KSE_CLANGXX)}) {
      if (compiler.empty()) continue;
      const fs::path compile_log = work_ / ("batch" + std::to_string(round) + ".compile.log");
      const std::string command = compiler + " -std=gnu++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -I " +
                                  out.string() + " -I " + KSE_RUNTIME_INCLUDE + " " + sources;
      EXPECT_EQ(Shell(command, compile_log), 0) << compiler << " rejects what check accepted (batch " << round << "):\n"
                                              << ReadFile(compile_log).substr(0, 4000)
                                              << ReadFile(dir / (b.model + ".live"))
                                              << ReadFile(dir / (b.model + ".kse.yaml"));
    }
  }
  std::printf("names drawn %d, accepted %d, distinct names rejected %zu\n", drawn, accepted, rejected_all.size());
  // The draw is risky by design: check must have had work to do, and must have left work for the compilers.
  EXPECT_GT(rejected_all.size(), 50u);
  EXPECT_GT(accepted, 100);
}

// The behavior name is a namespace in the global one: many draws through one `kse check`, then every
// accepted name opened as a namespace after the headers generated code includes, with both compilers.
TEST_F(NamesFuzz, EveryBehaviorNameCheckAcceptsIsANamespaceThatCompiles) {
  Rng rng(0x6e616d65u);  // "name"
  std::set<std::string> candidates;
  while (candidates.size() < 400) {
    const std::string n = rng.Below(2) == 0 ? rng.Pick(pools_.library) : Draw(rng, pools_, {});
    if (IsIdentifier(n)) candidates.insert(n);
  }
  const fs::path dir = work_ / "behavior_names";
  fs::remove_all(dir);
  std::string models;
  int index = 0;
  for (const std::string& n : candidates) {
    const fs::path model = dir / std::to_string(index++);
    fs::create_directories(model);
    WriteFile(model / (n + ".live"), n + " = a . b\n");
    models += " " + model.string();
  }
  const fs::path log = work_ / "behavior_names.check.log";
  Shell(std::string(KSE_BIN) + " check" + models, log);
  const std::set<std::string> rejected = RejectedNames(ReadFile(log));
  std::string unit = "#include <cstdio>\n#include <cstdlib>\n#include <iterator>\n#include <string>\n#include <string_view>\n"
                     "#include <vector>\n#include <cstring>\n#include <fstream>\n#include <iostream>\n#include <sstream>\n"
                     "#include \"kse/runtime/runtime.h\"\n\n";
  int accepted = 0;
  for (const std::string& n : candidates) {
    if (rejected.count(n) != 0) continue;
    ++accepted;
    unit += "namespace " + n + " {\nstruct Blackboard {};\n}  // namespace " + n + "\nnamespace " + n +
            "::activities {}\n";
  }
  WriteFile(dir / "namespaces.cc", unit);
  for (const std::string& compiler : {std::string(KSE_CXX), std::string(KSE_CLANGXX)}) {
    if (compiler.empty()) continue;
    const fs::path compile_log = work_ / "behavior_names.compile.log";
    EXPECT_EQ(Shell(compiler + " -std=gnu++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -I " + KSE_RUNTIME_INCLUDE +
                        " " + (dir / "namespaces.cc").string(), compile_log), 0)
        << compiler << " rejects behavior names check accepted:\n" << ReadFile(compile_log).substr(0, 4000);
  }
  std::printf("behavior names drawn %zu, accepted %d\n", candidates.size(), accepted);
  EXPECT_GT(accepted, 50);
  EXPECT_GT(rejected.size(), 50u);
}

}  // namespace
