// S-expression parser for SimSpark messages: one pass, an explicit stack, bounded depth and size.
#include "simspark/sexp.h"

#include <array>
#include <charconv>
#include <limits>
#include <system_error>

namespace kse::simspark {
namespace {

bool IsSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
// Printable ASCII other than space and parentheses may form atoms; anything else is an error.
bool IsAtomByte(unsigned char c) { return c > 0x20 && c < 0x7f && c != '(' && c != ')'; }

}  // namespace

bool SexpDocument::Fail(std::size_t offset, std::string message) {
  nodes_.clear();
  error_offset_ = offset;
  error_ = std::move(message);
  return false;
}

bool SexpDocument::Parse(std::string_view text) {
  text_ = text;
  nodes_.clear();
  error_.clear();
  error_offset_ = 0;
  if (text.size() > std::numeric_limits<std::uint32_t>::max() / 2) {
    return Fail(0, "message too large");
  }
  nodes_.push_back(SexpNode{SexpNode::Kind::kList, 0, static_cast<std::uint32_t>(text.size()), -1, -1});
  // For each open list: its node index and the index of its last child so far.
  std::array<std::int32_t, kMaxDepth + 1> open{};
  std::array<std::int32_t, kMaxDepth + 1> last{};
  int depth = 0;
  open[0] = kRoot;
  last[0] = -1;
  auto append = [&](SexpNode n) {
    auto index = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(n);
    auto parent = static_cast<std::size_t>(open[static_cast<std::size_t>(depth)]);
    auto& prev = last[static_cast<std::size_t>(depth)];
    if (prev < 0) {
      nodes_[parent].first = index;
    } else {
      nodes_[static_cast<std::size_t>(prev)].next = index;
    }
    prev = index;
    return index;
  };
  std::size_t i = 0;
  while (i < text.size()) {
    auto c = static_cast<unsigned char>(text[i]);
    if (IsSpace(c)) {
      ++i;
      continue;
    }
    if (nodes_.size() >= kMaxNodes) return Fail(i, "too many elements");
    if (c == '(') {
      if (depth == kMaxDepth) return Fail(i, "nesting deeper than 32 levels");
      std::int32_t index =
          append(SexpNode{SexpNode::Kind::kList, static_cast<std::uint32_t>(i), 0, -1, -1});
      ++depth;
      open[static_cast<std::size_t>(depth)] = index;
      last[static_cast<std::size_t>(depth)] = -1;
      ++i;
    } else if (c == ')') {
      if (depth == 0) return Fail(i, "unexpected ')'");
      auto& n = nodes_[static_cast<std::size_t>(open[static_cast<std::size_t>(depth)])];
      n.size = static_cast<std::uint32_t>(i + 1 - n.begin);
      --depth;
      ++i;
    } else if (IsAtomByte(c)) {
      std::size_t start = i;
      while (i < text.size() && IsAtomByte(static_cast<unsigned char>(text[i]))) ++i;
      append(SexpNode{SexpNode::Kind::kAtom, static_cast<std::uint32_t>(start),
                      static_cast<std::uint32_t>(i - start), -1, -1});
    } else {
      return Fail(i, "unexpected byte " + std::to_string(static_cast<int>(c)));
    }
  }
  if (depth != 0) return Fail(text.size(), "unterminated list (missing ')')");
  return true;
}

std::string_view SexpDocument::Text(std::int32_t i) const {
  if (i < 0 || static_cast<std::size_t>(i) >= nodes_.size()) return {};
  const SexpNode& n = node(i);
  return text_.substr(n.begin, n.size);
}

std::string_view SexpDocument::Head(std::int32_t list) const {
  std::int32_t f = First(list);
  return IsAtom(f) ? Text(f) : std::string_view();
}

std::int32_t SexpDocument::FindChild(std::int32_t list, std::string_view name) const {
  for (std::int32_t c = First(list); c >= 0; c = Next(c)) {
    if (IsList(c) && Head(c) == name) return c;
  }
  return -1;
}

int SexpDocument::Count(std::int32_t list) const {
  int count = 0;
  for (std::int32_t c = First(list); c >= 0; c = Next(c)) ++count;
  return count;
}

std::int32_t SexpDocument::At(std::int32_t list, int k) const {
  std::int32_t c = First(list);
  for (; c >= 0 && k > 0; --k) c = Next(c);
  return c;
}

bool ParseNumber(std::string_view atom, double* out) {
  if (atom.empty()) return false;
  const char* begin = atom.data();
  const char* end = begin + atom.size();
  if (*begin == '+') ++begin;  // from_chars rejects a leading '+'
  double value = 0;
  auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end) return false;
  *out = value;
  return true;
}

bool ParseInt(std::string_view atom, int* out) {
  if (atom.empty()) return false;
  int value = 0;
  auto result = std::from_chars(atom.data(), atom.data() + atom.size(), value);
  if (result.ec != std::errc() || result.ptr != atom.data() + atom.size()) return false;
  *out = value;
  return true;
}

}  // namespace kse::simspark
