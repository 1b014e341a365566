// DiffReportText / DiffReportMarkdown: one shared walk over the changes, two spellings.
#include "emit/diff/diff_report.h"

#include <algorithm>
#include <string>
#include <vector>

namespace kse {
namespace {

using Subject = ModelChange::Subject;
using Kind = ModelChange::Kind;

int Count(const ModelDiff& diff, bool behavioral) {
  return static_cast<int>(std::count_if(diff.changes.begin(), diff.changes.end(),
                                        [&](const ModelChange& c) { return c.behavioral == behavioral; }));
}

std::string Changes(int n) { return std::to_string(n) + (n == 1 ? " change" : " changes"); }

/// `NAME: behavior changed (3 changes)`, `NAME: no behavior change (1 change of names or docs)`, `NAME: no change`.
std::string Summary(const ModelDiff& diff, const std::string& name) {
  const int behavioral = Count(diff, true);
  const int cosmetic = Count(diff, false);
  if (behavioral > 0) {
    return name + ": behavior changed (" + Changes(behavioral) +
           (cosmetic > 0 ? ", and " + Changes(cosmetic) + " of names or docs" : "") + ")";
  }
  if (cosmetic > 0) return name + ": no behavior change (" + Changes(cosmetic) + " of names or docs)";
  return name + ": no change";
}

std::string Where(const SourceRange& r) {
  if (!r.known()) return "";
  return r.file + ":" + std::to_string(r.begin.line);
}

/// The old and new values as a reader wants them: an unguarded transition says so.
std::string Value(const ModelChange& c, const std::string& value, bool present) {
  if (!value.empty() || !present) return value;
  return c.subject == Subject::kTransition ? "(unguarded)" : "(empty)";
}

/// States show their kind inline; everything else shows its values on - / + lines.
bool Inline(const ModelChange& c) { return c.subject == Subject::kState && c.kind != Kind::kChanged; }

/// `text` as one markdown code span, with a fence longer than any backtick run inside.
std::string Code(const std::string& text) {
  size_t longest = 0;
  size_t run = 0;
  for (const char c : text) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  const std::string fence(longest + 1, '`');
  const bool pad = !text.empty() && (text.front() == '`' || text.back() == '`');
  return fence + (pad ? " " : "") + text + (pad ? " " : "") + fence;
}

const char* SectionTitle(Subject s) {
  switch (s) {
    case Subject::kFramework: return "Framework";
    case Subject::kState: return "States";
    case Subject::kTransition: return "Transitions";
    case Subject::kPriority: return "Priorities";
    case Subject::kVariable: return "Variables";
    case Subject::kEvent: return "Events";
    case Subject::kActivity: return "Activity bindings";
    case Subject::kType: return "Model types";
    case Subject::kRole: return "Message roles";
  }
  return "";
}

}  // namespace

std::string DiffReportText(const ModelDiff& diff, const std::string& name) {
  std::string text = Summary(diff, name) + "\n";
  for (const ModelChange& c : diff.changes) {
    text += std::string(ChangeSubjectName(c.subject)) + " " + ChangeKindName(c.kind) + (c.what.empty() ? "" : ": " + c.what);
    if (!c.aspect.empty()) text += " (" + c.aspect + ")";
    if (Inline(c)) text += " (" + (c.kind == Kind::kAdded ? c.after : c.before) + ")";
    if (!c.behavioral) text += " [no behavior change]";
    const std::string where = Where(c.origin);
    if (!where.empty()) text += "  " + where;
    text += "\n";
    if (Inline(c)) continue;
    const std::string before = Value(c, c.before, c.kind != Kind::kAdded);
    const std::string after = Value(c, c.after, c.kind != Kind::kRemoved);
    if (!before.empty()) text += "  - " + before + "\n";
    if (!after.empty()) text += "  + " + after + "\n";
  }
  return text;
}

std::string DiffReportMarkdown(const ModelDiff& diff, const std::string& name) {
  std::string text = "### " + Summary(diff, Code(name)) + "\n";
  bool first = true;
  Subject section = Subject::kFramework;
  for (const ModelChange& c : diff.changes) {
    if (first || c.subject != section) {
      text += std::string("\n#### ") + SectionTitle(c.subject) + "\n\n";
      section = c.subject;
      first = false;
    }
    text += std::string("- **") + ChangeKindName(c.kind) + "**" + (c.what.empty() ? "" : " " + Code(c.what));
    if (!c.aspect.empty()) text += " (" + c.aspect + ")";
    if (Inline(c)) text += " (" + (c.kind == Kind::kAdded ? c.after : c.before) + ")";
    if (!c.behavioral) text += " *(no behavior change)*";
    const std::string where = Where(c.origin);
    if (!where.empty()) text += " — " + Code(where);
    text += "\n";
    if (Inline(c)) continue;
    const std::string before = Value(c, c.before, c.kind != Kind::kAdded);
    const std::string after = Value(c, c.after, c.kind != Kind::kRemoved);
    if (before.empty() && after.empty()) continue;
    std::string fence = "```";
    while ((before + after).find(fence) != std::string::npos) fence += '`';
    text += "  " + fence + "diff\n";
    if (!before.empty()) text += "  - " + before + "\n";
    if (!after.empty()) text += "  + " + after + "\n";
    text += "  " + fence + "\n";
  }
  return text;
}

}  // namespace kse
