// Namer: identifier validation through model/cpp_names plus the profile's reserved words; literal escaping.
#include "emit/namer.h"

#include <algorithm>

#include "model/cpp_names.h"

namespace kse {

Namer::Namer(const Profile& profile)
    : header_suffix_(profile.naming.header_suffix),
      source_suffix_(profile.naming.source_suffix),
      reserved_(profile.naming.reserved) {}

std::string Namer::Problem(std::string_view name) const {
  std::string problem = CppIdentifierProblem(name);
  if (problem.empty() && std::find(reserved_.begin(), reserved_.end(), name) != reserved_.end()) {
    problem = "'" + std::string(name) + "' is reserved by the framework profile";
  }
  return problem;
}

bool Namer::Check(std::string_view name, const SourceRange& at, const std::string& what, DiagnosticSink& sink) const {
  const std::string problem = Problem(name);
  if (problem.empty()) return true;
  sink.Error(at, what + " " + problem);
  return false;
}

std::string Namer::StringLiteral(std::string_view text) {
  static const char kOctal[] = "01234567";
  std::string out = "\"";
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '?': out += "\\?"; break;
      default:
        if (c < 0x20 || c >= 0x7f) {
          out += '\\';
          out += kOctal[(c >> 6) & 7];
          out += kOctal[(c >> 3) & 7];
          out += kOctal[c & 7];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

std::string Namer::CommentText(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    // Bidirectional controls (U+202A-U+202E, U+2066-U+2069, U+200E/F) could make a comment read
    // differently from what the compiler sees ("Trojan Source"); g++ rejects them with -Werror.
    const auto c1 = i + 2 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    const auto c2 = i + 2 < text.size() ? static_cast<unsigned char>(text[i + 2]) : 0;
    if (c == 0xe2 && ((c1 == 0x80 && ((c2 >= 0xaa && c2 <= 0xae) || c2 == 0x8e || c2 == 0x8f)) ||
                      (c1 == 0x81 && c2 >= 0xa6 && c2 <= 0xa9))) {
      out += ' ';
      i += 2;
      continue;
    }
    out += (c < 0x20 || c == 0x7f) ? ' ' : text[i];
  }
  while (!out.empty() && (out.back() == '\\' || out.back() == ' ')) out.pop_back();
  // "??/" would be a trigraph line splice in pre-C++17 dialects.
  for (size_t pos = out.find("??"); pos != std::string::npos; pos = out.find("??", pos)) out.insert(pos + 1, " ");
  return out;
}

std::string Namer::LabelPart(std::string_view label) {
  std::string out;
  for (char c : label) out += (c == '.') ? '_' : c;
  return out;
}

}  // namespace kse
