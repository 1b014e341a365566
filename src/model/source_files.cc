// Diagnostic rendering in the `file:line:col: severity: message` form editors parse.
#include "model/source_files.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>

namespace kse {
namespace {

const char* SeverityName(Severity severity) {
  switch (severity) {
    case Severity::kError: return "error";
    case Severity::kWarning: return "warning";
    case Severity::kNote: return "note";
  }
  return "error";
}

constexpr size_t kMaxQuoted = 240;   // bytes of a source line quoted under a diagnostic
constexpr size_t kBeforeCaret = 80;  // of which before the caret, when the line is longer

void RenderOne(const Diagnostic& d, const SourceFiles& sources, std::string& out) {
  if (!d.range.file.empty()) {
    out += d.range.file;
    if (d.range.known()) {
      out += ':' + std::to_string(d.range.begin.line) + ':' + std::to_string(d.range.begin.column);
    }
    out += ": ";
  }
  out += SeverityName(d.severity);
  out += ": ";
  // Messages quote model text: a control byte in it must not start a line that looks like a
  // diagnostic of its own (or move the terminal's cursor), so it is shown escaped.
  static const char kHex[] = "0123456789abcdef";
  for (char ch : d.message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if ((c < 0x20 && c != '\t') || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  out += '\n';
  if (!d.range.known()) return;
  const std::string_view line = sources.LineView(d.range.file, d.range.begin.line);
  if (line.empty()) return;
  const size_t caret_at = std::min(static_cast<size_t>(std::max(1, d.range.begin.column) - 1), line.size());
  // A long line is quoted as a window around the caret: a 10 000-way choice on one line has a
  // warning per branch, and quoting the whole line each time made the output quadratic (1 GB).
  size_t from = 0;
  size_t to = line.size();
  if (line.size() > kMaxQuoted) {
    from = caret_at > kBeforeCaret ? caret_at - kBeforeCaret : 0;
    to = std::min(line.size(), from + kMaxQuoted);
    from = to - kMaxQuoted;  // near the end of the line: a full window still
    // Whole UTF-8 characters only.
    while (from > 0 && (static_cast<unsigned char>(line[from]) & 0xC0) == 0x80) --from;
    while (to < line.size() && (static_cast<unsigned char>(line[to]) & 0xC0) == 0x80) ++to;
  }
  const std::string_view ellipsis = "...";
  std::string caret;
  if (from > 0) {
    out += ellipsis;
    caret.append(ellipsis.size(), ' ');
  }
  out += line.substr(from, to - from);
  if (to < line.size()) out += ellipsis;
  out += '\n';
  // The caret line keeps tabs so the caret lines up under the same column.
  for (size_t i = from; i < caret_at; ++i) caret += line[i] == '\t' ? '\t' : ' ';
  caret += '^';
  const int column = std::max(1, d.range.begin.column);
  if (d.range.end.line == d.range.begin.line && d.range.end.column > column + 1) {
    const size_t tildes = static_cast<size_t>(d.range.end.column - column - 1);
    // Up to the end of the quoted text (and under its "..." when clipped).
    const size_t room = to > caret_at + 1 ? to - caret_at - 1 : 0;
    caret.append(std::min(tildes, room + (to < line.size() ? ellipsis.size() : tildes)), '~');
  }
  out += caret;
  out += '\n';
}

}  // namespace

void SourceFiles::Add(const std::string& name, std::string contents) {
  File& file = files_[name];
  file.text = std::move(contents);
  file.line_starts.assign(1, 0);
  for (size_t at = file.text.find('\n'); at != std::string::npos; at = file.text.find('\n', at + 1)) {
    file.line_starts.push_back(at + 1);
  }
}

const std::string* SourceFiles::Find(const std::string& name) const {
  auto it = files_.find(name);
  return it == files_.end() ? nullptr : &it->second.text;
}

std::string_view SourceFiles::LineView(const std::string& name, int line) const {
  auto it = files_.find(name);
  if (it == files_.end() || line < 1) return {};
  const File& file = it->second;
  const size_t index = static_cast<size_t>(line) - 1;
  if (index >= file.line_starts.size()) return {};
  const size_t start = file.line_starts[index];
  size_t end = index + 1 < file.line_starts.size() ? file.line_starts[index + 1] - 1 : file.text.size();
  if (end > start && file.text[end - 1] == '\r') --end;
  return std::string_view(file.text).substr(start, end - start);
}

std::string SourceFiles::Line(const std::string& name, int line) const { return std::string(LineView(name, line)); }

std::string RenderDiagnostic(const Diagnostic& diagnostic, const SourceFiles& sources) {
  std::string out;
  RenderOne(diagnostic, sources, out);
  for (const Diagnostic& note : diagnostic.notes) RenderOne(note, sources, out);
  return out;
}

std::string RenderDiagnostics(const DiagnosticSink& sink, const SourceFiles& sources) {
  std::string out;
  for (const Diagnostic& d : sink.diagnostics()) out += RenderDiagnostic(d, sources);
  return out;
}

}  // namespace kse
