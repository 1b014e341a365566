// S-expression parser for SimSpark messages: a flat node array over the message text, no copies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kse::simspark {

/// One node of a parsed message: an atom (a run of non-space, non-paren bytes) or a list.
struct SexpNode {
  enum class Kind : std::uint8_t { kAtom, kList };
  Kind kind = Kind::kAtom;
  std::uint32_t begin = 0;   // offset of the atom text or of the '('
  std::uint32_t size = 0;    // atom length, or list length up to and including ')'
  std::int32_t first = -1;   // first child of a list, -1 when empty
  std::int32_t next = -1;    // next sibling, -1 when last
};

/// A parsed message. Node 0 is a synthetic list holding the top-level expressions.
/// Reusing one SexpDocument across messages keeps its capacity: no allocation once warmed up.
class SexpDocument {
 public:
  static constexpr int kMaxDepth = 32;
  static constexpr std::size_t kMaxNodes = 1 << 16;

  /// Parses `text`, which must outlive the document's use. On failure, error() says why and
  /// where; the document then holds no nodes.
  bool Parse(std::string_view text);

  const std::string& error() const { return error_; }
  std::size_t error_offset() const { return error_offset_; }

  std::string_view text() const { return text_; }
  const SexpNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  std::size_t size() const { return nodes_.size(); }
  static constexpr std::int32_t kRoot = 0;

  /// The atom's text, or the whole list's source text.
  std::string_view Text(std::int32_t i) const;
  bool IsAtom(std::int32_t i) const { return i >= 0 && node(i).kind == SexpNode::Kind::kAtom; }
  bool IsList(std::int32_t i) const { return i >= 0 && node(i).kind == SexpNode::Kind::kList; }
  std::int32_t First(std::int32_t i) const { return IsList(i) ? node(i).first : -1; }
  std::int32_t Next(std::int32_t i) const { return i >= 0 ? node(i).next : -1; }
  /// The list's first element when it is an atom (its "head"), else "".
  std::string_view Head(std::int32_t list) const;
  /// The first child list of `list` whose head is `name`, or -1.
  std::int32_t FindChild(std::int32_t list, std::string_view name) const;
  /// The number of elements of a list.
  int Count(std::int32_t list) const;
  /// The k-th element (0-based) of a list, or -1.
  std::int32_t At(std::int32_t list, int k) const;

 private:
  bool Fail(std::size_t offset, std::string message);

  std::string_view text_;
  std::vector<SexpNode> nodes_;
  std::string error_;
  std::size_t error_offset_ = 0;
};

/// Parses an atom as a number ("-0.00", "22.59", "-8.74228e-08", "3"); false on anything else.
bool ParseNumber(std::string_view atom, double* out);
/// Parses an atom as a base-10 int; false on anything else or on overflow.
bool ParseInt(std::string_view atom, int* out);

}  // namespace kse::simspark
