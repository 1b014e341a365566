// Diagnostic rendering in the `file:line:col: severity: message` form editors parse.
#include "model/source_files.h"

#include <algorithm>
#include <string>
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
  std::string line = sources.Line(d.range.file, d.range.begin.line);
  if (line.empty()) return;
  out += line;
  out += '\n';
  // The caret line keeps tabs so the caret lines up under the same column.
  const int column = std::max(1, d.range.begin.column);
  std::string caret;
  for (int i = 0; i + 1 < column && i < static_cast<int>(line.size()); ++i) caret += line[i] == '\t' ? '\t' : ' ';
  caret += '^';
  if (d.range.end.line == d.range.begin.line && d.range.end.column > column + 1) {
    caret.append(static_cast<size_t>(d.range.end.column - column - 1), '~');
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

std::string SourceFiles::Line(const std::string& name, int line) const {
  auto it = files_.find(name);
  if (it == files_.end() || line < 1) return "";
  const File& file = it->second;
  const size_t index = static_cast<size_t>(line) - 1;
  if (index >= file.line_starts.size()) return "";
  const size_t start = file.line_starts[index];
  const size_t end = index + 1 < file.line_starts.size() ? file.line_starts[index + 1] - 1 : file.text.size();
  std::string result = file.text.substr(start, end - start);
  if (!result.empty() && result.back() == '\r') result.pop_back();
  return result;
}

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
