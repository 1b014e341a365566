// Printer: template expansion, indentation and column alignment for emitters.
#include "emit/printer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace kse {

bool ExpandTemplate(std::string_view text, const Printer::Vars& vars, std::string* out, std::string* missing) {
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t dollar = text.find('$', pos);
    if (dollar == std::string_view::npos) {
      out->append(text.substr(pos));
      break;
    }
    out->append(text.substr(pos, dollar - pos));
    const size_t close = text.find('$', dollar + 1);
    if (close == std::string_view::npos) {
      *missing = "$";
      return false;
    }
    const std::string name(text.substr(dollar + 1, close - dollar - 1));
    if (name.empty()) {
      out->push_back('$');
    } else {
      auto it = vars.find(name);
      if (it == vars.end()) {
        *missing = name;
        return false;
      }
      out->append(it->second);
    }
    pos = close + 1;
  }
  return true;
}

void Printer::Print(const Vars& vars, std::string_view text) {
  std::string expanded;
  std::string missing;
  if (!ExpandTemplate(text, vars, &expanded, &missing)) {
    std::fprintf(stderr, "kse internal error: template variable '%s' is not defined in:\n%.*s\n", missing.c_str(),
                 static_cast<int>(text.size()), text.data());
    std::abort();
  }
  Write(expanded);
}

void Printer::Block(const Vars& vars, std::string_view open, const std::function<void()>& body,
                    std::string_view close) {
  Print(vars, open);
  Indent();
  body();
  Outdent();
  Print(vars, close);
}

void Printer::Outdent() {
  if (indent_ < indent_step_) {
    std::fprintf(stderr, "kse internal error: Printer::Outdent without Indent\n");
    std::abort();
  }
  indent_ -= indent_step_;
}

void Printer::Write(std::string_view s) {
  for (char c : s) {
    if (c == '\n') {
      out_.push_back('\n');
      at_line_start_ = true;
      continue;
    }
    if (at_line_start_) {
      out_.append(static_cast<size_t>(indent_), ' ');
      at_line_start_ = false;
    }
    out_.push_back(c);
  }
}

std::string AlignColumns(const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> width;
  for (const auto& row : rows) {
    for (size_t i = 0; i + 1 < row.size(); ++i) {
      if (width.size() <= i) width.resize(i + 1, 0);
      width[i] = std::max(width[i], row[i].size());
    }
  }
  std::string out;
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      out += row[i];
      if (i + 1 < row.size()) out.append(width[i] - row[i].size() + 1, ' ');
    }
    out += '\n';
  }
  return out;
}

}  // namespace kse
