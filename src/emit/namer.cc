// Namer: identifier validation through model/cpp_names plus the profile's reserved words; literal escaping.
#include "emit/namer.h"

#include <algorithm>
#include <map>
#include <set>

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

namespace {

/// A state's own name as identifier text: the formula operators as words ("(Play|NoPlay)+" ->
/// "Play_or_NoPlay_plus", so that it differs from "(Play|NoPlay)"), runs of other characters as
/// one `_`, none at the ends.
std::string Sanitized(std::string_view name) {
  std::string out;
  auto word = [&](const char* w) {
    if (!out.empty() && out.back() != '_') out += '_';
    out += w;
    out += '_';
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) {
      out += c;
    } else if (name.compare(i, 2, "||") == 0) {
      word("and");
      ++i;
    } else if (c == '|') {
      word("or");
    } else if (c == '.') {
      word("then");
    } else if (c == '+') {
      word("plus");
    } else if (c == '*') {
      word("star");
    } else if (c == '~' || name.compare(i, 2, "\xcf\x89") == 0) {  // ~ or ω
      word("forever");
      if (c != '~') ++i;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

}  // namespace

std::vector<std::string> Namer::StateNames(const Statechart& chart, const std::vector<std::string>& taken,
                                           const std::vector<std::string>& taken_prefixes) {
  const size_t n = chart.states.size();
  // parts[s]: the sanitized names from s up to the root (empty ones left out), the root as the model.
  std::vector<std::vector<std::string>> parts(n);
  for (size_t s = 0; s < n; ++s) {
    for (StateId x = static_cast<StateId>(s); x != kNoState; x = chart.state(x).parent) {
      const std::string part = Sanitized(x == 0 ? chart.name : chart.state(x).name);
      if (!part.empty()) parts[s].push_back(part);
    }
    if (parts[s].empty()) parts[s].push_back("State");
  }
  auto name_of = [&](size_t s, size_t depth) {
    std::string out;
    for (size_t i = depth; i-- > 0;) out += (out.empty() ? "" : "_") + parts[s][i];
    if (!out.empty() && out[0] >= 'a' && out[0] <= 'z') out[0] = static_cast<char>(out[0] - 'a' + 'A');
    return out;
  };
  auto blocked = [&](const std::string& name) {
    const std::string k = "k" + name;
    if (std::find(taken.begin(), taken.end(), k) != taken.end()) return true;
    return std::any_of(taken_prefixes.begin(), taken_prefixes.end(),
                       [&](const std::string& p) { return k.compare(0, p.size(), p) == 0; });
  };
  std::vector<size_t> depth(n, 1);
  std::vector<std::string> names(n);
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, std::vector<size_t>> users;
    for (size_t s = 0; s < n; ++s) users[names[s] = name_of(s, depth[s])].push_back(s);
    for (const auto& [name, states] : users) {
      if (states.size() < 2 && !blocked(name)) continue;
      for (size_t s : states) {
        if (depth[s] < parts[s].size()) {
          ++depth[s];
          changed = true;
        }
      }
    }
  }
  // What a full path cannot tell apart (or a name the generated code uses already): the id decides.
  std::map<std::string, int> count;
  for (const std::string& name : names) ++count[name];
  for (size_t s = 0; s < n; ++s) {
    if (count[names[s]] > 1 || blocked(names[s])) names[s] += "_" + std::to_string(s);
  }
  return names;
}

}  // namespace kse
