// FormatAnnotations: a `.kse.yaml` file as line blocks, reordered and re-spaced.
//
// Why lines and not a YAML emitter: yaml-cpp drops comments and rewrites scalars, and "values
// untouched, comments kept" is the contract. So the YAML reader gives only where the keys are
// (model/yaml_layout.h) and this file cuts the text into blocks at those lines:
//   file    = header, top-level blocks, trailer
//   block   = gap (the blank and comment lines before its key) + body (the key line up to its
//             last content line)
//   section = the same cut one level down, for the entries of a block mapping
// A line that is blank or a comment no deeper than the key it precedes is a gap line; every other
// line (block scalars, multi-line flow values, deeper comments) is content and stays where it is
// relative to its key. YAML guarantees the content of a value is indented deeper than its key,
// which is what makes this cut safe; `kse fmt` re-reads the result and compares every value anyway.
#include "format/annotations_formatter.h"

#include <algorithm>
#include <regex>
#include <tuple>
#include <utility>

namespace kse {
namespace {

using Lines = std::vector<std::string>;

bool IsBlank(const std::string& line) { return line.find_first_not_of(" \t") == std::string::npos; }

int Indent(const std::string& line) {
  const size_t first = line.find_first_not_of(' ');
  return first == std::string::npos ? static_cast<int>(line.size()) : static_cast<int>(first);
}

bool IsComment(const std::string& line) {
  const size_t first = line.find_first_not_of(" \t");
  return first != std::string::npos && line[first] == '#';
}

std::string TrimRight(const std::string& s) {
  const size_t end = s.find_last_not_of(" \t");
  return end == std::string::npos ? "" : s.substr(0, end + 1);
}

/// Blank and comment lines before a key: whether a blank line opened them, and the rest with runs
/// of blank lines collapsed to one (no blank at either end).
struct Gap {
  bool blank_before = false;
  Lines lines;
};

Gap MakeGap(const Lines& lines) {
  Gap gap;
  size_t i = 0;
  while (i < lines.size() && IsBlank(lines[i])) ++i;
  gap.blank_before = i > 0;
  for (; i < lines.size(); ++i) {
    if (IsBlank(lines[i]) && (gap.lines.empty() || IsBlank(gap.lines.back()))) continue;
    gap.lines.push_back(IsBlank(lines[i]) ? "" : lines[i]);
  }
  if (!gap.lines.empty() && IsBlank(gap.lines.back())) gap.lines.pop_back();
  return gap;
}

/// Splits the lines before the first key: those up to the last blank line stay in place (a file
/// or section header), the others belong to the key. A first `# yaml-language-server:` line (the
/// schema modeline editors read) always stays.
std::pair<Lines, Lines> SplitHeader(const Lines& before) {
  size_t split = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    if (IsBlank(before[i])) split = i + 1;
  }
  if (split == 0 && !before.empty() && before[0].rfind("# yaml-language-server:", 0) == 0) split = 1;
  return {Lines(before.begin(), before.begin() + static_cast<long>(split)),
          Lines(before.begin() + static_cast<long>(split), before.end())};
}

/// Header lines with blank runs collapsed and no leading blank; a trailing blank is kept.
Lines NormalizeHeader(const Lines& header) {
  Lines out;
  for (const std::string& line : header) {
    if (IsBlank(line) && (out.empty() || IsBlank(out.back()))) continue;
    out.push_back(IsBlank(line) ? "" : line);
  }
  return out;
}

void AppendGap(const Gap& gap, bool first, Lines& out) {
  if (gap.blank_before && !first) out.push_back("");
  out.insert(out.end(), gap.lines.begin(), gap.lines.end());
}

/// Splits the blank and comment lines between two keys at the last blank line: the comments
/// before it stay with the first key (its tail), the blank line and what follows go with the
/// second key. Without a blank line everything goes with the second key.
std::pair<Gap, Gap> SplitGap(const Lines& lines) {
  size_t last_blank = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (IsBlank(lines[i])) last_blank = i;
  }
  if (last_blank == lines.size()) return {Gap{}, MakeGap(lines)};
  Gap tail = MakeGap(Lines(lines.begin(), lines.begin() + static_cast<long>(last_blank)));
  Gap head = MakeGap(Lines(lines.begin() + static_cast<long>(last_blank) + 1, lines.end()));
  head.blank_before = true;
  return {tail, head};
}

/// A tail is written only when it holds a comment (its blank lines belong to the next key).
void AppendTail(const Gap& tail, Lines& out) {
  if (!tail.lines.empty()) AppendGap(tail, false, out);
}

/// One key with the comments it carries: those directly above it (`gap`) and those below its
/// content that a blank line separates from the next key (`tail`). `rank` orders `transitions:`.
struct Entry {
  Gap gap;
  Lines body;
  Gap tail;
  int rank = -1;
};

/// Cuts `lines[begin, end)` at `keys` (0-based line indexes, ascending, all inside the range).
/// A line after a key is content when it is not blank and not a comment at most `indent` deep.
/// Returns false when something other than blank or comment lines precedes the first key.
bool Cut(const Lines& lines, size_t begin, size_t end, const std::vector<size_t>& keys, int indent, Lines& before,
         std::vector<Entry>& entries, Lines& after) {
  for (size_t i = begin; i < keys.front(); ++i) {
    if (!IsBlank(lines[i]) && !IsComment(lines[i])) return false;
    before.push_back(lines[i]);
  }
  std::vector<Lines> gaps(1);
  for (size_t k = 0; k < keys.size(); ++k) {
    const size_t stop = k + 1 < keys.size() ? keys[k + 1] : end;
    size_t last = keys[k];
    for (size_t i = keys[k] + 1; i < stop; ++i) {
      if (!IsBlank(lines[i]) && !(IsComment(lines[i]) && Indent(lines[i]) <= indent)) last = i;
    }
    Entry entry;
    entry.body.assign(lines.begin() + static_cast<long>(keys[k]), lines.begin() + static_cast<long>(last) + 1);
    entries.push_back(std::move(entry));
    gaps.emplace_back(lines.begin() + static_cast<long>(last) + 1, lines.begin() + static_cast<long>(stop));
  }
  // Between two keys, what a blank line separates from the second key stays with the first.
  for (size_t k = 1; k < entries.size(); ++k) {
    std::tie(entries[k - 1].tail, entries[k].gap) = SplitGap(gaps[k]);
  }
  after = gaps.back();
  return true;
}

/// Moves every line after the first of `body` by `delta` columns (a negative delta only when no
/// content line would lose a non-blank character). Comments are clamped at column 1.
void Shift(Lines& body, int delta) {
  if (delta == 0) return;
  for (size_t i = 1; i < body.size(); ++i) {
    if (!IsBlank(body[i]) && !IsComment(body[i]) && Indent(body[i]) + delta < 0) return;
  }
  for (size_t i = 1; i < body.size(); ++i) {
    std::string& line = body[i];
    if (IsBlank(line)) continue;
    if (delta > 0) {
      line.insert(0, static_cast<size_t>(delta), ' ');
    } else {
      line.erase(0, static_cast<size_t>(std::min(-delta, Indent(line))));
    }
  }
}

/// Drops trailing blanks, except on the lines of block scalars (`|`, `>`), whose blanks are text.
void TrimTrailingBlanks(Lines& lines) {
  static const std::regex kBlockIndicator(R"((^|[\s:-])[|>][0-9+-]{0,2}\s*(#.*)?$)");
  int scalar_indent = -1;  // >= 0 while inside a block scalar opened by a line of this indent
  for (std::string& line : lines) {
    if (scalar_indent >= 0 && (IsBlank(line) || Indent(line) > scalar_indent)) continue;
    scalar_indent = -1;
    if (!IsComment(line) && std::regex_search(line, kBlockIndicator)) scalar_indent = Indent(line);
    line = TrimRight(line);
  }
}

/// The lines of a top-level block's body re-cut into entries (when its value is a block mapping),
/// indented by two, and for `transitions:` sorted by rank.
Lines FormatSection(const Lines& lines, size_t begin, size_t end, const YamlMappingLayout& section,
                    const std::vector<int>* ranks) {
  Lines body(lines.begin() + static_cast<long>(begin), lines.begin() + static_cast<long>(end));
  int content_indent = -1;
  for (size_t i = 1; i < body.size() && content_indent < 0; ++i) {
    if (!IsBlank(body[i]) && !IsComment(body[i])) content_indent = Indent(body[i]);
  }
  std::vector<size_t> keys;
  bool movable = section.block && !section.keys.empty();
  for (const YamlKeyPosition& key : section.keys) {
    const size_t at = static_cast<size_t>(key.line - 1);
    movable = movable && at > begin && at < end && key.column - 1 == Indent(lines[at]) &&
              key.column - 1 == content_indent && (keys.empty() || at > keys.back());
    keys.push_back(at);
  }
  if (movable) {
    Lines before;
    Lines after;
    std::vector<Entry> entries;
    movable = Cut(lines, begin + 1, end, keys, content_indent, before, entries, after);
    if (movable) {
      // The section's own header comment stays below `key:`; the rest goes with the first entry.
      auto [head, first_gap] = SplitHeader(before);
      entries.front().gap = MakeGap(first_gap);
      if (ranks != nullptr && ranks->size() == entries.size()) {
        int rank = -1;
        for (size_t k = 0; k < entries.size(); ++k) {
          if ((*ranks)[k] >= 0) rank = (*ranks)[k];
          entries[k].rank = rank;  // a key naming no transition stays after the one it followed
        }
        std::stable_sort(entries.begin(), entries.end(),
                         [](const Entry& a, const Entry& b) { return a.rank < b.rank; });
      }
      Lines out{body.front()};
      const Lines normal_head = NormalizeHeader(head);
      out.insert(out.end(), normal_head.begin(), normal_head.end());
      for (size_t k = 0; k < entries.size(); ++k) {
        AppendGap(entries[k].gap, k == 0, out);
        out.insert(out.end(), entries[k].body.begin(), entries[k].body.end());
        AppendTail(entries[k].tail, out);
      }
      AppendGap(MakeGap(after), false, out);
      body = std::move(out);
    }
  }
  if (content_indent > 0) Shift(body, 2 - content_indent);
  return body;
}

bool IsDocumentMarker(const std::string& line) {
  return line == "---" || line.rfind("--- ", 0) == 0 || line == "..." || line.rfind("... ", 0) == 0;
}

Lines SplitLines(const std::string& text) {
  Lines lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    std::string line = text.substr(start, nl - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = nl + 1;
  }
  return lines;
}

std::string Join(const Lines& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

}  // namespace

std::string AnnotationsContentDump(const Annotations& a) {
  std::string out = "framework " + a.framework + "\n";
  for (const Variable& v : a.variables) {
    out += "variable " + v.name + " : " + v.type + " = " + (v.init ? *v.init : "<none>") + " doc " + v.doc + "\n";
  }
  for (const EventDecl& e : a.events) {
    out += "event " + e.name;
    for (const auto& [field, type] : e.fields) out += " " + field + ":" + type;
    out += "\n";
  }
  std::vector<std::string> transitions;
  for (const TransitionAnnotation& t : a.transitions) transitions.push_back("transition " + t.key + " = " + t.text + "\n");
  std::sort(transitions.begin(), transitions.end());
  for (const std::string& t : transitions) out += t;
  for (const ActivityBinding& b : a.activities) {
    out += "activity " + b.state + " kind " + std::to_string(static_cast<int>(b.kind)) + " " + b.target + " " + b.header +
           "\n";
  }
  return out;
}

int TopLevelKeyRank(const std::string& key) {
  // `types` and `roles` are model types and message roles, read where the loader reads them.
  static const char* const kOrder[] = {"framework", "types", "variables", "events", "roles", "transitions", "activities"};
  for (int i = 0; i < 7; ++i) {
    if (key == kOrder[i]) return i;
  }
  return 7;
}

AnnotationsFormat FormatAnnotations(const std::string& text, const AnnotationsLayout& layout,
                                    const std::vector<int>& transition_rank) {
  AnnotationsFormat result;
  result.text = text;
  const Lines lines = SplitLines(text);
  const std::vector<YamlKeyPosition>& top = layout.top.keys;
  if (top.empty()) {
    Lines out = NormalizeHeader(lines);
    while (!out.empty() && IsBlank(out.back())) out.pop_back();
    TrimTrailingBlanks(out);
    result.text = Join(out);
    return result;
  }
  for (const YamlKeyPosition& key : top) {
    if (key.column != 1 || key.line < 1 || static_cast<size_t>(key.line) > lines.size()) {
      result.unsupported = "the top-level keys are not at column 1";
      return result;
    }
  }
  for (size_t i = static_cast<size_t>(top.front().line); i < lines.size(); ++i) {
    if (IsDocumentMarker(lines[i])) {
      result.unsupported = "the file holds a document marker ('---' or '...') after its first key";
      return result;
    }
  }
  // Top-level blocks: a line is content of the block above unless it is blank or a column-1 comment.
  Lines before(lines.begin(), lines.begin() + top.front().line - 1);
  auto [header, first_gap] = SplitHeader(before);
  struct Block {
    int rank;
    Gap gap;
    Lines body;
    Gap tail;
  };
  std::vector<Block> blocks;
  Lines pending = first_gap;
  for (size_t k = 0; k < top.size(); ++k) {
    const size_t begin = static_cast<size_t>(top[k].line - 1);
    const size_t stop = k + 1 < top.size() ? static_cast<size_t>(top[k + 1].line - 1) : lines.size();
    size_t last = begin;
    for (size_t i = begin + 1; i < stop; ++i) {
      if (!IsBlank(lines[i]) && lines[i][0] != '#') last = i;
    }
    const YamlMappingLayout empty;
    const YamlMappingLayout& section = k < layout.sections.size() ? layout.sections[k] : empty;
    const bool transitions = top[k].key == "transitions";
    blocks.push_back(Block{TopLevelKeyRank(top[k].key), MakeGap(pending),
                           FormatSection(lines, begin, last + 1, section, transitions ? &transition_rank : nullptr),
                           Gap{}});
    pending.assign(lines.begin() + static_cast<long>(last) + 1, lines.begin() + static_cast<long>(stop));
    if (k + 1 < top.size()) {
      // Comments a blank line separates from the next key stay with this section.
      size_t last_blank = pending.size();
      for (size_t i = 0; i < pending.size(); ++i) {
        if (IsBlank(pending[i])) last_blank = i;
      }
      if (last_blank < pending.size()) {
        blocks.back().tail = MakeGap(Lines(pending.begin(), pending.begin() + static_cast<long>(last_blank)));
        pending.erase(pending.begin(), pending.begin() + static_cast<long>(last_blank) + 1);
      }
    }
  }
  std::stable_sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.rank < b.rank; });
  Lines out = NormalizeHeader(header);
  for (size_t k = 0; k < blocks.size(); ++k) {
    if (k > 0) out.push_back("");  // one blank line between top-level sections
    out.insert(out.end(), blocks[k].gap.lines.begin(), blocks[k].gap.lines.end());
    out.insert(out.end(), blocks[k].body.begin(), blocks[k].body.end());
    AppendTail(blocks[k].tail, out);
  }
  AppendGap(MakeGap(pending), false, out);
  TrimTrailingBlanks(out);
  result.text = Join(out);
  return result;
}

}  // namespace kse
