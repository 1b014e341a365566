// No-loss tests of `kse fmt` on every bundled model file and on hand-made files full of comments:
// the comments and the parsed model are the same before and after, and a second run changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/fmt_file.h"
#include "model/source_files.h"
#include "model/statechart_printer.h"
#include "parse/annotations_loader.h"
#include "parse/liveness_parser.h"
#include "transform/bind_annotations.h"
#include "transform/gaia_pass.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Every `#` comment of a YAML or liveness text (outside quoted scalars), without trailing blanks,
/// sorted. Written independently of the formatter: a comment it dropped or changed shows here.
std::vector<std::string> Comments(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    char quote = 0;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quote != 0) {
        if (c == '\\' && quote == '"') {
          ++i;
        } else if (c == quote) {
          quote = 0;
        }
      } else if (c == '"' || c == '\'') {
        if (i == 0 || line[i - 1] == ' ' || line[i - 1] == ':' || line[i - 1] == '{' || line[i - 1] == ',') quote = c;
      } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        std::string comment = line.substr(i);
        comment.erase(comment.find_last_not_of(" \t\r") + 1);
        out.push_back(comment);
        break;
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> LiveComments(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t hash = line.find('#');
    if (hash == std::string::npos) continue;
    std::string comment = line.substr(hash);
    comment.erase(comment.find_last_not_of(" \t\r") + 1);
    out.push_back(comment);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string ChartDump(const std::string& live_text) {
  DiagnosticSink sink;
  const std::optional<Statechart> chart = RunGaiaPass(ParseLiveness(live_text, "m.live", sink), sink);
  EXPECT_FALSE(sink.has_errors());
  return chart ? PrintStatechart(*chart) : "";
}

/// The statechart of `live_text` with the annotations `yaml` bound to it, as the passes see it.
std::string BoundDump(const std::string& live_text, const std::string& yaml) {
  DiagnosticSink sink;
  const std::optional<Statechart> chart = RunGaiaPass(ParseLiveness(live_text, "m.live", sink), sink);
  const std::optional<Annotations> annotations = LoadAnnotations(yaml, "m.kse.yaml", sink);
  if (!chart || !annotations) return "";
  const std::optional<Statechart> bound = BindAnnotations(*chart, *annotations, sink);
  if (!bound) return "";
  std::string out = PrintStatechart(*bound);
  for (const Variable& v : bound->variables) out += "variable " + v.name + " " + v.type + " " + v.init.value_or("") + "\n";
  for (const EventDecl& e : bound->events) out += "event " + e.name + "\n";
  for (const ActivityBinding& b : bound->activities) out += "activity " + b.state + " " + b.target + " " + b.header + "\n";
  out += "framework " + bound->framework + "\n";
  return out;
}

/// Every bundled model file, and the hand-made ones of tests/fmt/odd.
std::vector<fs::path> Files() {
  std::vector<fs::path> files;
  for (const fs::path& root : {fs::path(KSE_SOURCE_DIR) / "models", fs::path(KSE_SOURCE_DIR) / "tests/fmt/odd"}) {
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && (EndsWith(name, ".live") || EndsWith(name, ".kse.yaml"))) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FmtNoLoss, CoversEveryBundledModel) {
  int lives = 0;
  int yamls = 0;
  for (const fs::path& f : Files()) (EndsWith(f.string(), ".live") ? lives : yamls)++;
  EXPECT_GE(lives, 10);  // 9 bundled models and odd.live
  EXPECT_GE(yamls, 10);
}

TEST(FmtNoLoss, CommentsAndModelSurviveAndASecondRunChangesNothing) {
  for (const fs::path& path : Files()) {
    SCOPED_TRACE(path.string());
    const std::string text = Read(path);
    SourceFiles sources;
    DiagnosticSink sink;
    const std::optional<std::string> once = FormatFileText(path.string(), text, sources, sink);
    ASSERT_TRUE(once.has_value()) << RenderDiagnostics(sink, sources);
    const std::optional<std::string> twice = FormatFileText(path.string(), *once, sources, sink);
    ASSERT_TRUE(twice.has_value()) << RenderDiagnostics(sink, sources);
    EXPECT_EQ(*twice, *once) << "not idempotent";
    const bool live = EndsWith(path.string(), ".live");
    if (live) {
      EXPECT_EQ(LiveComments(*once), LiveComments(text));
      EXPECT_EQ(ChartDump(*once), ChartDump(text));
    } else {
      EXPECT_EQ(Comments(*once), Comments(text));
      fs::path model = path;
      model.replace_extension("").replace_extension(".live");
      const std::string live_text = Read(model);
      EXPECT_EQ(BoundDump(live_text, *once), BoundDump(live_text, text));
    }
  }
}

TEST(FmtNoLoss, TheOddFilesReallyChange) {
  for (const char* name : {"odd.live", "odd.kse.yaml"}) {
    const fs::path path = fs::path(KSE_SOURCE_DIR) / "tests/fmt/odd" / name;
    SourceFiles sources;
    DiagnosticSink sink;
    const std::string text = Read(path);
    EXPECT_NE(FormatFileText(path.string(), text, sources, sink).value_or(text), text) << name;
  }
}

TEST(FmtNoLoss, TheOddAnnotationsComeOutInModelOrder) {
  const fs::path path = fs::path(KSE_SOURCE_DIR) / "tests/fmt/odd/odd.kse.yaml";
  SourceFiles sources;
  DiagnosticSink sink;
  const std::string out = FormatFileText(path.string(), Read(path), sources, sink).value_or("");
  const std::vector<std::string> order = {"framework:", "variables:", "events:", "transitions:", "\"start -> init\"",
                                          "\"init -> (Play|NoPlay)+\"", "\"choice -> forward\"",
                                          "\"choice -> turnLeft\"", "\"stale -> key\"", "\"choice -> climb\"",
                                          "activities:"};
  size_t at = 0;
  for (const std::string& s : order) {
    const size_t found = out.find(s, at);
    ASSERT_NE(found, std::string::npos) << s << " not after position " << at << " in\n" << out;
    at = found;
  }
}

}  // namespace
}  // namespace kse
