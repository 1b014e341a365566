// Case-file loading, comparison with a line diff, and golden rewriting.
#include "casefile/case_file.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace kse::testing {
namespace {

constexpr const char* kSplit = "-----";
constexpr const char* kArrow = "==>";

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

bool Updating() {
  const char* v = std::getenv("KSE_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// A small LCS-free diff: marks lines that differ position by position, which is enough for goldens.
std::string Diff(const std::string& expected, const std::string& actual) {
  const std::vector<std::string> e = Lines(expected);
  const std::vector<std::string> a = Lines(actual);
  std::string out = "--- expected\n+++ actual\n";
  for (size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    const bool has_e = i < e.size();
    const bool has_a = i < a.size();
    if (has_e && has_a && e[i] == a[i]) {
      out += "  " + e[i] + "\n";
      continue;
    }
    if (has_e) out += "- " + e[i] + "\n";
    if (has_a) out += "+ " + a[i] + "\n";
  }
  return out + "(run with KSE_UPDATE_GOLDENS=1 to accept the actual output)\n";
}

}  // namespace

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Case> LoadCases(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) {
    std::fprintf(stderr, "cannot open case file %s\n", path.c_str());
    std::abort();
  }
  std::vector<Case> cases;
  Case current;
  current.file = path;
  bool in_expected = false;
  auto finish = [&]() {
    if (current.input.empty() && current.expected.empty() && !in_expected) return;
    current.index = static_cast<int>(cases.size());
    if (current.name.empty()) current.name = "case" + std::to_string(current.index);
    cases.push_back(current);
    current = Case{};
    current.file = path;
    in_expected = false;
  };
  for (const std::string& line : Lines(ReadFile(path))) {
    if (line == kSplit) {
      finish();
    } else if (line == kArrow && !in_expected) {
      in_expected = true;
    } else if (in_expected) {
      current.expected += line + "\n";
    } else {
      if (current.name.empty() && line.rfind("# name:", 0) == 0) {
        current.name = line.substr(7);
        while (!current.name.empty() && current.name.front() == ' ') current.name.erase(0, 1);
      }
      current.input += line + "\n";
    }
  }
  finish();
  return cases;
}

std::string CaseTestName(const Case& c) {
  std::string stem = c.file.substr(c.file.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find('.'));
  std::string name = stem + "_";
  for (char ch : c.name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9');
    name += ok ? ch : '_';
  }
  return name;
}

std::string CheckCase(const Case& c, const std::string& actual) {
  if (actual == c.expected) return "";
  if (!Updating()) return Diff(c.expected, actual);
  // Rewrite this case in place: re-read the file (earlier cases may have been updated already).
  std::vector<Case> all = LoadCases(c.file);
  all[static_cast<size_t>(c.index)].expected = actual;
  std::string text;
  for (size_t i = 0; i < all.size(); ++i) {
    if (i > 0) text += std::string(kSplit) + "\n";
    text += all[i].input + kArrow + "\n" + all[i].expected;
  }
  WriteFile(c.file, text);
  return "";
}

std::string CheckGoldenFile(const std::string& path, const std::string& actual) {
  const std::string expected = ReadFile(path);
  if (actual == expected) return "";
  if (!Updating()) return Diff(expected, actual);
  WriteFile(path, actual);
  return "";
}

}  // namespace kse::testing
