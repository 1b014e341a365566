// The editor files of editors/: strict JSON, the VS Code extension wired to files that exist, its
// copies equal to the originals, the problem matcher reading real kse diagnostics, and the
// TextMate grammar giving a scope to every token kind of grammar/Liveness.g4.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "json.h"
#include "model/source_files.h"
#include "parse/liveness_parser.h"

namespace kse::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot(KSE_SOURCE_DIR);

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Json Load(const fs::path& path) {
  Json value;
  std::string error;
  EXPECT_TRUE(ParseJson(Read(path), value, error)) << path << ": " << error;
  return value;
}

TEST(Editors, EveryJsonFileIsStrictJson) {
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "editors")) {
    if (e.path().extension() != ".json") continue;
    Load(e.path());
    ++count;
  }
  EXPECT_GE(count, 6);  // grammar, its copy, package.json, language configuration, two schemas
}

TEST(Editors, TheExtensionCopiesEqualTheOriginals) {
  EXPECT_EQ(Read(kRoot / "editors/vscode/syntaxes/liveness.tmLanguage.json"),
            Read(kRoot / "editors/textmate/liveness.tmLanguage.json"));
  for (const char* schema : {"kse.schema.json", "profile.schema.json"}) {
    EXPECT_EQ(Read(kRoot / "editors/vscode/schemas" / schema), Read(kRoot / "schemas" / schema)) << schema;
  }
}

TEST(VsCodeExtension, WiresTheGrammarTheLanguageConfigurationAndTheSchemas) {
  const fs::path dir = kRoot / "editors/vscode";
  const Json package = Load(dir / "package.json");
  const Json* contributes = package.Find("contributes");
  ASSERT_NE(contributes, nullptr);
  const Json& language = contributes->Find("languages")->items.at(0);
  EXPECT_EQ(language.Find("id")->string, "liveness");
  EXPECT_EQ(language.Find("extensions")->items.at(0).string, ".live");
  EXPECT_TRUE(fs::is_regular_file(dir / language.Find("configuration")->string));
  const Json& grammar = contributes->Find("grammars")->items.at(0);
  EXPECT_EQ(grammar.Find("language")->string, "liveness");
  ASSERT_TRUE(fs::is_regular_file(dir / grammar.Find("path")->string));
  EXPECT_EQ(Load(dir / grammar.Find("path")->string).Find("scopeName")->string, grammar.Find("scopeName")->string);
  std::set<std::string> matched;
  for (const Json& v : contributes->Find("yamlValidation")->items) {
    EXPECT_TRUE(fs::is_regular_file(dir / v.Find("url")->string)) << v.Find("url")->string;
    matched.insert(v.Find("fileMatch")->string);
  }
  EXPECT_TRUE(matched.count("*.kse.yaml"));
  const Json configuration = Load(dir / language.Find("configuration")->string);
  EXPECT_EQ(configuration.Find("comments")->Find("lineComment")->string, "#");
}

TEST(VsCodeExtension, TheProblemMatcherReadsKseDiagnostics) {
  const Json package = Load(kRoot / "editors/vscode/package.json");
  const Json& matcher = package.Find("contributes")->Find("problemMatchers")->items.at(0);
  const Json& pattern = *matcher.Find("pattern");
  const std::regex regexp(pattern.Find("regexp")->string);
  DiagnosticSink sink;
  ParseLiveness("m = a.b|c\n", "models/m/m.live", sink);    // an error
  ParseLiveness("m = a\nz = b\n", "models/m/m.live", sink);  // a warning: 'z' is not used
  ASSERT_GE(sink.diagnostics().size(), 2u);
  for (const Diagnostic& d : sink.diagnostics()) {
    Diagnostic plain = d;
    plain.notes.clear();
    std::string first = RenderDiagnostic(plain, SourceFiles());
    first = first.substr(0, first.find('\n'));
    std::smatch m;
    ASSERT_TRUE(std::regex_match(first, m, regexp)) << first;
    auto group = [&](const char* what) { return m[static_cast<size_t>(pattern.Find(what)->number)].str(); };
    EXPECT_EQ(group("file"), "models/m/m.live");
    EXPECT_EQ(group("line"), std::to_string(d.range.begin.line));
    EXPECT_EQ(group("column"), std::to_string(d.range.begin.column));
    EXPECT_EQ(group("severity"), d.severity == Severity::kError ? "error" : "warning");
    EXPECT_EQ(group("message"), d.message);
  }
}

/// The grammar's match rules in the order TextMate tries them at one position.
struct Rule {
  std::regex regex;
  std::string source;
  std::string name;                    // the rule's scope ("" if only captures have one)
  std::map<size_t, std::string> captures;
};

void Flatten(const Json& grammar, const Json& pattern, std::vector<Rule>& out) {
  if (const Json* include = pattern.Find("include")) {
    const Json* target = grammar.Find("repository")->Find(include->string.substr(1));
    ASSERT_NE(target, nullptr) << include->string;
    Flatten(grammar, *target, out);
    return;
  }
  if (const Json* list = pattern.Find("patterns")) {
    for (const Json& p : list->items) Flatten(grammar, p, out);
    return;
  }
  const Json* match = pattern.Find("match");
  ASSERT_NE(match, nullptr) << "only match rules are expected";
  Rule rule{std::regex(match->string), match->string, "", {}};
  if (const Json* name = pattern.Find("name")) rule.name = name->string;
  if (const Json* captures = pattern.Find("captures")) {
    for (const auto& [index, capture] : captures->members) rule.captures[std::stoul(index)] = capture.Find("name")->string;
  }
  out.push_back(std::move(rule));
}

std::vector<Rule> GrammarRules() {
  const Json grammar = Load(kRoot / "editors/textmate/liveness.tmLanguage.json");
  std::vector<Rule> rules;
  for (const Json& p : grammar.Find("patterns")->items) Flatten(grammar, p, rules);
  return rules;
}

/// The scope of each byte of `line`, as TextMate assigns it: at each position the rule whose match
/// starts first wins, ties going to the earlier rule.
std::vector<std::string> Scopes(const std::vector<Rule>& rules, const std::string& line) {
  std::vector<std::string> scopes(line.size());
  size_t at = 0;
  while (at < line.size()) {
    const Rule* best = nullptr;
    std::smatch best_match;
    size_t best_start = line.size();
    for (const Rule& rule : rules) {
      std::smatch m;
      auto flags = at == 0 ? std::regex_constants::match_default
                           : std::regex_constants::match_prev_avail | std::regex_constants::match_not_bol;
      if (!std::regex_search(line.begin() + static_cast<long>(at), line.end(), m, rule.regex, flags)) continue;
      const size_t start = at + static_cast<size_t>(m.position(0));
      if (start < best_start && m.length(0) > 0) {
        best = &rule;
        best_match = m;
        best_start = start;
      }
    }
    if (best == nullptr) break;
    const size_t end = best_start + static_cast<size_t>(best_match.length(0));
    for (size_t i = best_start; i < end; ++i) scopes[i] = best->name;
    for (const auto& [index, name] : best->captures) {
      if (!best_match[index].matched) continue;
      const size_t from = at + static_cast<size_t>(best_match.position(index));
      for (size_t i = from; i < from + static_cast<size_t>(best_match.length(index)); ++i) scopes[i] = name;
    }
    at = end;
  }
  return scopes;
}

/// Token kinds of grammar/Liveness.g4: the quoted literals of its parser rules and its lexer rules.
std::set<std::string> TokenKinds() {
  std::string g4 = Read(kRoot / "grammar/Liveness.g4");
  g4 = std::regex_replace(g4, std::regex("//[^\n]*"), "");
  std::set<std::string> kinds;
  std::stringstream rules(g4);
  std::string rule;
  while (std::getline(rules, rule, ';')) {
    std::smatch m;
    if (!std::regex_search(rule, m, std::regex(R"(^\s*(fragment\s+)?([A-Za-z_][A-Za-z0-9_]*)\s*:)"))) continue;
    const std::string name = m[2].str();
    if (m[1].matched) continue;
    if (std::isupper(static_cast<unsigned char>(name[0]))) {
      kinds.insert(name);
    } else {
      const std::regex literal("'([^']+)'");
      for (std::sregex_iterator it(rule.begin(), rule.end(), literal), end; it != end; ++it) {
        kinds.insert((*it)[1].str());
      }
    }
  }
  return kinds;
}

TEST(LivenessGrammar, ScopesEveryTokenKindOfLivenessG4) {
  // A sample of each lexer token; a literal is its own sample. Whitespace needs no scope.
  const std::map<std::string, std::vector<std::string>> samples = {
      {"FOREVER", {"~", "\xCF\x89"}}, {"NAME", {"Play", "_x1"}}, {"NUMBER", {"12"}}, {"COMMENT", {"# a note"}},
      {"NEWLINE", {}},                {"SPACE", {}},
  };
  const std::vector<Rule> rules = GrammarRules();
  const std::set<std::string> kinds = TokenKinds();
  EXPECT_GE(kinds.size(), 16u);  // 10 literals and 6 lexer tokens
  for (const std::string& kind : kinds) {
    std::vector<std::string> texts;
    if (std::isupper(static_cast<unsigned char>(kind[0]))) {
      ASSERT_TRUE(samples.count(kind)) << "token " << kind << " is new: give it a sample here and a scope in the grammar";
      texts = samples.at(kind);
    } else {
      texts = {kind};
    }
    for (const std::string& text : texts) {
      const std::vector<std::string> scopes = Scopes(rules, text);
      for (size_t i = 0; i < text.size(); ++i) {
        EXPECT_FALSE(scopes[i].empty()) << kind << " '" << text << "' has no scope at " << i;
        EXPECT_EQ(scopes[i].find("invalid"), std::string::npos) << kind << " '" << text << "' is scoped " << scopes[i];
      }
    }
  }
}

TEST(LivenessGrammar, ScopesEveryBundledFormulaAndFlagsStrayCharacters) {
  const std::vector<Rule> rules = GrammarRules();
  int lines = 0;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "models")) {
    if (e.path().extension() != ".live") continue;
    std::istringstream in(Read(e.path()));
    std::string line;
    while (std::getline(in, line)) {
      ++lines;
      const std::vector<std::string> scopes = Scopes(rules, line);
      for (size_t i = 0; i < line.size(); ++i) {
        if (line[i] == ' ' || line[i] == '\t') continue;
        EXPECT_FALSE(scopes[i].empty() || scopes[i].find("invalid") != std::string::npos)
            << e.path() << ": '" << line << "' at " << i << ": '" << scopes[i] << "'";
      }
    }
  }
  EXPECT_GE(lines, 9);
  const std::string line = "m = init.(Play | NoPlay)+ || |x~|3  # c";
  const std::vector<std::string> scopes = Scopes(rules, line);
  EXPECT_EQ(scopes[0], "entity.name.function.capability.liveness");
  EXPECT_EQ(scopes[line.find('.')], "keyword.operator.sequence.liveness");
  EXPECT_EQ(scopes[line.find(" | ") + 1], "keyword.operator.choice.liveness");
  EXPECT_EQ(scopes[line.find("||")], "keyword.operator.parallel.liveness");
  EXPECT_EQ(scopes[line.find('3')], "constant.numeric.integer.liveness");
  EXPECT_EQ(scopes[line.find('#')], "punctuation.definition.comment.liveness");
  EXPECT_EQ(Scopes(rules, "a = b $ c")[6], "invalid.illegal.liveness");
}

}  // namespace
}  // namespace kse::testing
