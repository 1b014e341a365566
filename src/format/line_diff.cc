// UnifiedDiff: LCS table over lines, then hunks with context.
#include "format/line_diff.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace kse {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

/// One line of the edit script: ' ' kept, '-' removed, '+' added.
struct Op {
  char kind;
  size_t old_line;  // 0-based index in the old text (for ' ' and '-')
  size_t new_line;  // 0-based index in the new text (for ' ' and '+')
};

std::vector<Op> EditScript(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  // Common prefix and suffix first: a reformat usually touches few lines.
  size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix]) {
    ++suffix;
  }
  const size_t n = a.size() - prefix - suffix;
  const size_t m = b.size() - prefix - suffix;
  std::vector<Op> ops;
  for (size_t i = 0; i < prefix; ++i) ops.push_back({' ', i, i});
  if (n * m > 4000000) {
    for (size_t i = 0; i < n; ++i) ops.push_back({'-', prefix + i, prefix});
    for (size_t j = 0; j < m; ++j) ops.push_back({'+', prefix + n, prefix + j});
  } else {
    // lcs[i][j] = length of the LCS of a[prefix+i..] and b[prefix+j..].
    std::vector<uint32_t> lcs((n + 1) * (m + 1), 0);
    auto at = [&](size_t i, size_t j) -> uint32_t& { return lcs[i * (m + 1) + j]; };
    for (size_t i = n; i-- > 0;) {
      for (size_t j = m; j-- > 0;) {
        at(i, j) = a[prefix + i] == b[prefix + j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
      }
    }
    size_t i = 0;
    size_t j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[prefix + i] == b[prefix + j]) {
        ops.push_back({' ', prefix + i++, prefix + j++});
      } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
        ops.push_back({'-', prefix + i++, prefix + j});  // removals first, as diff -u prints them
      } else {
        ops.push_back({'+', prefix + i, prefix + j++});
      }
    }
  }
  for (size_t k = 0; k < suffix; ++k) ops.push_back({' ', prefix + n + k, prefix + m + k});
  return ops;
}

}  // namespace

std::string UnifiedDiff(const std::string& old_text, const std::string& new_text, const std::string& old_name,
                        const std::string& new_name, int context) {
  if (old_text == new_text) return "";
  const std::vector<std::string> a = Lines(old_text);
  const std::vector<std::string> b = Lines(new_text);
  const std::vector<Op> ops = EditScript(a, b);
  std::string out = "--- " + old_name + "\n+++ " + new_name + "\n";
  const size_t ctx = static_cast<size_t>(std::max(0, context));
  size_t k = 0;
  while (k < ops.size()) {
    while (k < ops.size() && ops[k].kind == ' ') ++k;
    if (k == ops.size()) break;
    // A hunk: from `ctx` lines before this change to `ctx` lines after the last change that is
    // at most 2*ctx unchanged lines from the previous one.
    const size_t begin = k >= ctx ? k - ctx : 0;
    size_t end = k;
    size_t quiet = 0;
    for (size_t i = k; i < ops.size(); ++i) {
      if (ops[i].kind != ' ') {
        end = i + 1;
        quiet = 0;
      } else if (++quiet > 2 * ctx) {
        break;
      }
    }
    end = std::min(ops.size(), end + ctx);
    size_t old_count = 0;
    size_t new_count = 0;
    for (size_t i = begin; i < end; ++i) {
      if (ops[i].kind != '+') ++old_count;
      if (ops[i].kind != '-') ++new_count;
    }
    const size_t old_start = old_count == 0 ? ops[begin].old_line : ops[begin].old_line + 1;
    const size_t new_start = new_count == 0 ? ops[begin].new_line : ops[begin].new_line + 1;
    out += "@@ -" + std::to_string(old_start) + "," + std::to_string(old_count) + " +" + std::to_string(new_start) +
           "," + std::to_string(new_count) + " @@\n";
    for (size_t i = begin; i < end; ++i) {
      out += ops[i].kind;
      out += ops[i].kind == '+' ? b[ops[i].new_line] : a[ops[i].old_line];
      out += "\n";
    }
    k = end;
  }
  return out;
}

}  // namespace kse
