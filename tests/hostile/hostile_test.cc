// Replays tests/hostile: hostile model, annotations and profile files, each with its exact diagnostics.
//
// cases/NAME.live (+ NAME.kse.yaml beside it) runs the `kse check` pipeline; cases/NAME.profile.yaml
// runs the profile reader. The big inputs (10 000-deep nesting, a 1 MB formula, huge files) are
// generated here at test time into the build tree, their expectations in generated/NAME.expected.
// An expectation is every diagnostic's `file:line:col: severity: message` line and the summary;
// each case must also finish in bounded time. KSE_UPDATE_GOLDENS=1 rewrites the expectations.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "casefile/case_file.h"
#include "cli/pipeline.h"
#include "parse/profile_loader.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxSeconds = 90;  // generous for Debug + ASan on a busy machine (the 1 MB formula: 20 s)

/// The diagnostics without source lines (SourceFiles is empty), then the summary.
std::string Headers(const DiagnosticSink& sink) { return RenderDiagnostics(sink, SourceFiles{}) + DiagnosticSummary(sink) + "\n"; }

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Runs the case whose main file is `dir/file`, with file names in diagnostics relative to `dir`.
std::string RunCase(const fs::path& dir, const std::string& file) {
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  DiagnosticSink sink;
  SourceFiles sources;
  const auto start = std::chrono::steady_clock::now();
  if (EndsWith(file, ".profile.yaml")) {
    const std::string text = testing::ReadFile(file);
    sources.Add(file, text);
    ParseProfile(text, file, "", sink);
  } else {
    RunPipeline(file, sources, sink);
  }
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  EXPECT_LT(took.count(), kMaxSeconds) << file << " took too long";
  (void)RenderDiagnostics(sink, sources);  // the caret renderer must cope with the text too
  fs::current_path(before);
  return Headers(sink);
}

std::vector<std::string> CommittedCases() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(std::string(KSE_HOSTILE_DIR) + "/cases")) {
    const std::string file = e.path().filename().string();
    if (EndsWith(file, ".live") || EndsWith(file, ".profile.yaml")) names.push_back(file);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string Stem(const std::string& file) {
  for (const std::string suffix : {".profile.yaml", ".live"}) {
    if (EndsWith(file, suffix)) return file.substr(0, file.size() - suffix.size());
  }
  return file;
}

class HostileCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileCase, ReportsExactlyTheExpectedDiagnostics) {
  const fs::path dir = std::string(KSE_HOSTILE_DIR) + "/cases";
  const std::string actual = RunCase(dir, GetParam());
  EXPECT_EQ(testing::CheckGoldenFile((dir / (Stem(GetParam()) + ".expected")).string(), actual), "");
}

INSTANTIATE_TEST_SUITE_P(Committed, HostileCase, ::testing::ValuesIn(CommittedCases()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string name = Stem(p.param);
                           std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                           return name;
                         });

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

/// A generated case: file name -> contents; the first `.live` or `.profile.yaml` is the one checked.
struct Generated {
  std::string name;
  std::function<std::map<std::string, std::string>()> files;
};

/// A `.kse.yaml` for model `a = b . c` with one transition expression.
std::string YamlWithExpression(const std::string& expression) {
  return "variables:\n  x: int\ntransitions:\n  \"b -> c\": \"" + expression + "\"\n";
}

std::vector<Generated> GeneratedCases() {
  const int kDeep = 10000;
  return {
      {"deep_parentheses_formula", [=] { return std::map<std::string, std::string>{{"m.live", "a = " + Repeat("(", kDeep) + "b" + Repeat(")", kDeep) + "\n"}}; }},
      {"deep_brackets_formula", [=] { return std::map<std::string, std::string>{{"m.live", "a = " + Repeat("[", kDeep) + "b" + Repeat("]", kDeep) + "\n"}}; }},
      {"deep_suffixes_formula", [=] { return std::map<std::string, std::string>{{"m.live", "a = b" + Repeat("*", kDeep) + "\n"}}; }},
      {"deep_copies_formula", [=] { return std::map<std::string, std::string>{{"m.live", "a = " + Repeat("| ", kDeep) + "b~" + Repeat(" |2~", kDeep) + "\n"}}; }},
      // At the bound: 256 nested composites parse; Gaia bounds the state tree on its own.
      {"nesting_at_the_bound_formula", [] { return std::map<std::string, std::string>{{"m.live", "a = " + Repeat("(b.", 255) + "c" + Repeat(")", 255) + "\n"}}; }},
      {"nesting_past_the_bound_formula", [] { return std::map<std::string, std::string>{{"m.live", "a = " + Repeat("(b.", 257) + "c" + Repeat(")", 257) + "\n"}}; }},
      {"megabyte_formula", [] {
         std::string f = "a = b0";
         for (int i = 1; f.size() < (1 << 20); ++i) f += ".b" + std::to_string(i % 1000);
         return std::map<std::string, std::string>{{"m.live", f + "\n"}};
       }},
      {"megabyte_choice_without_parentheses", [] {
         std::string f = "a = b0";
         for (int i = 1; f.size() < (1 << 20); ++i) f += (i % 2 ? "|b" : ".b") + std::to_string(i);
         return std::map<std::string, std::string>{{"m.live", f + "\n"}};
       }},
      {"huge_file_of_comments", [] {
         return std::map<std::string, std::string>{{"m.live", Repeat("# a comment line that says nothing at all\n", 200000) + "a = b\n"}};
       }},
      {"many_formulas", [] {
         std::string f = "a = f0";
         std::string rest;
         for (int i = 0; i < 2000; ++i) {
           f += ".f" + std::to_string(i + 1);
           rest += "f" + std::to_string(i) + " = x" + std::to_string(i) + "\n";
         }
         return std::map<std::string, std::string>{{"m.live", f + "\n" + rest + "f2000 = y\n"}};
       }},
      {"deep_parentheses_expression", [=] {
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", YamlWithExpression("[" + Repeat("(", kDeep) + "x" + Repeat(")", kDeep) + " > 0]")}};
       }},
      {"deep_unary_expression", [] {
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", YamlWithExpression("[" + Repeat("!", 5000) + "true]")}};
       }},
      {"long_binary_chain_expression", [] {
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", YamlWithExpression("[x" + Repeat(" + x", 1500) + " > 0]/x = x" + Repeat("*x", 500))}};
       }},
      {"megabyte_expression", [] {
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", YamlWithExpression("[x" + Repeat(" + 1", 1 << 18) + " > 0]")}};
       }},
      {"deep_yaml_lists", [=] {
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", "variables: " + Repeat("[", kDeep) + Repeat("]", kDeep) + "\n"}};
       }},
      {"deep_yaml_mappings", [=] {
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", "variables: " + Repeat("{a: ", kDeep) + "1" + Repeat("}", kDeep) + "\n"}};
       }},
      {"deep_yaml_block_mappings", [] {
         std::string y = "events:\n";
         for (int i = 1; i <= 3000; ++i) y += std::string(static_cast<size_t>(i), ' ') + "k:\n";
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", y}};
       }},
      {"huge_yaml_file", [] {
         std::string y = "variables:\n";
         for (int i = 0; i < 20000; ++i) y += "  v" + std::to_string(i) + ": {type: int, init: " + std::to_string(i) + "}\n";
         return std::map<std::string, std::string>{{"m.live", "a = b . c\n"}, {"m.kse.yaml", y}};
       }},
      {"deep_yaml_profile", [=] {
         return std::map<std::string, std::string>{{"m.profile.yaml", "name: m\ndescription: d\ntypes: " + Repeat("[", kDeep) + Repeat("]", kDeep) + "\n"}};
       }},
  };
}

/// gtest prints the case by name, not as bytes.
void PrintTo(const Generated& g, std::ostream* os) { *os << g.name; }

class GeneratedHostileCase : public ::testing::TestWithParam<Generated> {};

TEST_P(GeneratedHostileCase, ReportsExactlyTheExpectedDiagnosticsInBoundedTime) {
  const fs::path dir = fs::path(KSE_HOSTILE_WORK) / GetParam().name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string main_file;
  for (const auto& [file, text] : GetParam().files()) {
    std::ofstream(dir / file, std::ios::binary) << text;
    if (main_file.empty() && (EndsWith(file, ".live") || EndsWith(file, ".profile.yaml"))) main_file = file;
  }
  ASSERT_FALSE(main_file.empty());
  const std::string actual = RunCase(dir, main_file);
  const std::string expected = std::string(KSE_HOSTILE_DIR) + "/generated/" + GetParam().name + ".expected";
  EXPECT_EQ(testing::CheckGoldenFile(expected, actual), "");
  fs::remove_all(dir);  // megabytes: not left behind
}

INSTANTIATE_TEST_SUITE_P(Generated, GeneratedHostileCase, ::testing::ValuesIn(GeneratedCases()),
                         [](const ::testing::TestParamInfo<Generated>& p) { return p.param.name; });

}  // namespace
}  // namespace kse
