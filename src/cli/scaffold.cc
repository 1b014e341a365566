// ScaffoldText / UpdateScaffold: .kse.yaml skeletons and missing-entry insertion at the text level.
#include "cli/scaffold.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "parse/annotations_loader.h"
#include "profile/profile_search.h"
#include "transform/bind_annotations.h"

namespace kse {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// `  "KEY": ""   # 0.1 -> 0.2`, the comments aligned over the whole block.
std::vector<std::string> TransitionLines(const Statechart& chart, const std::vector<size_t>& which,
                                         const std::string& indent) {
  const std::vector<std::string> keys = TransitionKeys(chart);
  std::vector<std::string> entries;
  size_t width = 0;
  for (size_t i : which) {
    entries.push_back(indent + Quote(keys[i]) + ": \"\"");
    width = std::max(width, entries.back().size());
  }
  for (size_t k = 0; k < which.size(); ++k) {
    const Transition& t = chart.transitions[which[k]];
    entries[k].append(width - entries[k].size() + 2, ' ');
    entries[k] += "# " + chart.state(t.source).label + " -> " + chart.state(t.target).label;
  }
  return entries;
}

/// The distinct activities of the basic states, in model order.
std::vector<std::string> Activities(const Statechart& chart) {
  std::vector<std::string> names;
  for (const State& s : chart.states) {
    if (s.kind != StateKind::kBasic) continue;
    const std::string name = ActivityName(s);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return lines;
}

bool IsTopLevelKey(const std::string& line) {
  return !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#' && line[0] != '-' && line[0] != '\r';
}

bool IsBlank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

/// Adds `entries` to the top-level section `key` of `lines`; returns an error message or "".
std::string InsertIntoSection(std::vector<std::string>& lines, const std::string& key,
                              const std::vector<std::string>& entries) {
  if (entries.empty()) return "";
  size_t header = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (IsTopLevelKey(lines[i]) && (lines[i].rfind(key + ":", 0) == 0 || lines[i].rfind("\"" + key + "\":", 0) == 0)) {
      header = i;
      break;
    }
  }
  if (header == lines.size()) {
    if (!lines.empty() && !IsBlank(lines.back())) lines.push_back("");
    lines.push_back(key + ":");
    lines.insert(lines.end(), entries.begin(), entries.end());
    return "";
  }
  // What follows `key:` on its line, without a comment: nothing, or an empty flow mapping `{}`.
  std::string& head = lines[header];
  const size_t colon = head.find(':');
  std::string rest = head.substr(colon + 1);
  const size_t hash = rest.find(" #");
  const std::string value = rest.substr(0, hash);
  const size_t b = value.find_first_not_of(" \t\r");
  if (b != std::string::npos) {
    const std::string v = value.substr(b, value.find_last_not_of(" \t\r") - b + 1);
    if (v != "{}") return "the '" + key + ":' section is written in flow style; write it one entry per line to update it";
    head.erase(colon + 1 + b, 2);  // `key: {}` becomes `key: ` (a block mapping follows)
  }
  size_t end = header + 1;
  while (end < lines.size() && !IsTopLevelKey(lines[end])) ++end;
  // After the last indented line of the section: trailing blank lines and column-0 comments stay
  // with whatever follows.
  size_t insert_at = header + 1;
  for (size_t i = header + 1; i < end; ++i) {
    if (!IsBlank(lines[i]) && (lines[i][0] == ' ' || lines[i][0] == '\t')) insert_at = i + 1;
  }
  lines.insert(lines.begin() + static_cast<long>(insert_at), entries.begin(), entries.end());
  return "";
}

/// The indentation the file already uses for entries of `key` (two spaces by default).
std::string SectionIndent(const std::vector<std::string>& lines, const std::string& key) {
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!IsTopLevelKey(lines[i]) || lines[i].rfind(key + ":", 0) != 0) continue;
    for (size_t j = i + 1; j < lines.size() && !IsTopLevelKey(lines[j]); ++j) {
      const size_t first = lines[j].find_first_not_of(' ');
      if (first != std::string::npos && first > 0 && lines[j][first] != '#') return std::string(first, ' ');
    }
  }
  return "  ";
}

}  // namespace

std::string DefaultSchemaReference(const std::string& model_folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // <prefix>/share/kse/schemas when this kse runs as an installed <prefix>/bin/kse.
  const std::string prefix = InstalledPrefix();
  fs::path schema = prefix.empty() ? fs::path(KSE_SOURCE_DIR) / "schemas" : fs::path(prefix) / "share/kse/schemas";
  schema /= "kse.schema.json";
  const fs::path folder = fs::absolute(model_folder.empty() ? "." : model_folder, ec);
  const fs::path relative = fs::weakly_canonical(schema, ec).lexically_relative(fs::weakly_canonical(folder, ec));
  return relative.empty() ? schema.string() : relative.string();
}

std::string ScaffoldText(const Statechart& chart, const std::string& live_file_name, const std::string& schema) {
  std::vector<size_t> all;
  for (size_t i = 0; i < chart.transitions.size(); ++i) all.push_back(i);
  std::string out;
  if (!schema.empty()) out += "# yaml-language-server: $schema=" + schema + "\n";
  out += "# Annotations of the model '" + chart.name + "' (" + live_file_name + "), started by `kse scaffold`.\n";
  out += "# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.\n";
  out += "framework: console\n\n";
  out += "# Blackboard variables: `name: type` (bool, int, double, string or a profile type),\n";
  out += "# or `name: {type: int, init: 0, doc: \"what it means\"}`.\n";
  out += "variables:\n\n";
  out += "# Events transitions wait for or raise: `name:`, or `name: {fields: {field: type}}`.\n";
  out += "events:\n\n";
  out += "# Every transition in model order; the comment gives its original Gaia labels.\n";
  out += "transitions:\n";
  for (const std::string& line : TransitionLines(chart, all, "  ")) out += line + "\n";
  out += "\n# Basic activities: empty = a user skeleton, a profile activity name, or\n";
  out += "# `{call: \"ns::Function\", header: \"file.h\"}`.\n";
  out += "activities:\n";
  for (const std::string& name : Activities(chart)) out += "  " + name + ":\n";
  return out;
}

ScaffoldUpdate UpdateScaffold(const Statechart& chart, const Annotations& annotations, const std::string& text) {
  ScaffoldUpdate result;
  result.text = text;
  std::vector<bool> covered(chart.transitions.size(), false);
  const TransitionKeyIndex keys(chart);
  for (const TransitionAnnotation& a : annotations.transitions) {
    const std::vector<size_t> found = keys.Match(a.source_ref, a.target_ref, a.index);
    if (found.size() == 1) covered[found[0]] = true;
  }
  std::vector<size_t> missing;
  for (size_t i = 0; i < covered.size(); ++i) {
    if (!covered[i]) missing.push_back(i);
  }
  std::vector<std::string> activities;
  for (const std::string& name : Activities(chart)) {
    const bool bound = std::any_of(annotations.activities.begin(), annotations.activities.end(),
                                   [&](const ActivityBinding& b) { return b.state == name; });
    if (!bound) activities.push_back(name);
  }
  std::vector<std::string> lines = SplitLines(text);
  const std::string indent = SectionIndent(lines, "transitions");
  std::string error = InsertIntoSection(lines, "transitions", TransitionLines(chart, missing, indent));
  if (error.empty()) {
    const std::string activity_indent = SectionIndent(lines, "activities");
    std::vector<std::string> entries;
    for (const std::string& name : activities) entries.push_back(activity_indent + name + ":");
    error = InsertIntoSection(lines, "activities", entries);
  }
  if (!error.empty()) {
    result.error = error;
    return result;
  }
  result.text.clear();
  for (const std::string& line : lines) result.text += line + "\n";
  result.added_transitions = static_cast<int>(missing.size());
  result.added_activities = static_cast<int>(activities.size());
  return result;
}

}  // namespace kse
