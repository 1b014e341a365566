// CheckYamlDocument: one pass of yaml-cpp's event parser for extra documents and unknown tags.
#include "parse/yaml_document_check.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <sstream>

namespace kse {
namespace {

SourceRange At(const std::string& file, const YAML::Mark& mark, int length) {
  if (mark.line < 0) return SourceRange{file, {}, {}};
  return SourceRange{file, {mark.line + 1, mark.column + 1}, {mark.line + 1, mark.column + 1 + length}};
}

bool KnownTag(const std::string& tag) {
  // "?": no tag (a plain scalar, a collection); "!": the non-specific tag (a quoted scalar, `! x`).
  if (tag.empty() || tag == "?" || tag == "!") return true;
  static const char* const kCore[] = {"str", "int", "float", "bool", "null", "map", "seq"};
  for (const char* name : kCore) {
    if (tag == std::string("tag:yaml.org,2002:") + name) return true;
  }
  return false;
}

/// Reports unknown tags of one document; remembers where the document started.
class Events : public YAML::EventHandler {
 public:
  Events(const std::string& file, DiagnosticSink& sink, bool check_tags)
      : file_(file), sink_(sink), check_tags_(check_tags) {}

  bool started() const { return started_; }
  const YAML::Mark& start() const { return start_; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    started_ = true;
    start_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string&) override {
    Tag(mark, tag);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Tag(mark, tag);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Tag(mark, tag);
  }
  void OnMapEnd() override {}

 private:
  void Tag(const YAML::Mark& mark, const std::string& tag) {
    if (!check_tags_ || KnownTag(tag)) return;
    // yaml-cpp gives `!!x` and `!<uri>` resolved: show them as spelt.
    const std::string core = "tag:yaml.org,2002:";
    const std::string shown =
        tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : (tag[0] == '!' ? tag : "!<" + tag + ">");
    sink_.Error(At(file_, mark, static_cast<int>(shown.size())),
                "unknown YAML tag '" + shown + "': kse gives tags no meaning, so the value would be read without it; "
                "remove the tag (only the core tags !!str, !!int, !!float, !!bool, !!null, !!map, !!seq are accepted)");
  }

  const std::string& file_;
  DiagnosticSink& sink_;
  bool check_tags_;
  bool started_ = false;
  YAML::Mark start_;
};

}  // namespace

void CheckYamlDocument(const std::string& text, const std::string& file, DiagnosticSink& sink) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  try {
    Events first(file, sink, true);
    if (!parser.HandleNextDocument(first)) return;
  } catch (const YAML::Exception&) {
    return;  // Load() read this document: it reported any error already
  }
  Events second(file, sink, false);
  try {
    if (!parser.HandleNextDocument(second)) return;
  } catch (const YAML::Exception& e) {
    if (!second.started()) {
      sink.Error(At(file, e.mark, 1), "invalid YAML after the end of the document: " + e.msg);
      return;
    }
  }
  const size_t at = static_cast<size_t>(std::max(0, second.start().pos));
  const bool marker = text.compare(at, 3, "---") == 0;
  sink.Error(At(file, second.start(), marker ? 3 : 1),
             std::string("a second YAML document starts here; a .kse.yaml holds one document and kse would ignore "
                         "this one (remove the ") +
                 (marker ? "'---'" : "'...' before it") + " to merge it into the first)");
}

}  // namespace kse
