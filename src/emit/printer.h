// A `$var$` template printer with indentation: generated code is templates plus escaped values.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace kse {

/// Writes text into a buffer. `$name$` in a template is replaced by vars[name] and `$$` by `$`;
/// a missing variable or an unmatched `$` is a programmer error (the process aborts with a message).
/// Every line written is prefixed by the current indentation (empty lines stay empty).
class Printer {
 public:
  using Vars = std::map<std::string, std::string>;

  explicit Printer(int indent_step = 2) : indent_step_(indent_step) {}

  void Print(const Vars& vars, std::string_view text);
  void Print(std::string_view text) { Print(Vars{}, text); }
  /// Prints `open` (a template line ending in `{` or similar), indents, runs `body`, outdents, prints `close`.
  void Block(const Vars& vars, std::string_view open, const std::function<void()>& body, std::string_view close);

  void Indent() { indent_ += indent_step_; }
  void Outdent();

  const std::string& text() const { return out_; }
  std::string Release() { return std::move(out_); }

 private:
  void Write(std::string_view s);

  std::string out_;
  int indent_ = 0;
  int indent_step_;
  bool at_line_start_ = true;
};

/// Expands `$name$` placeholders of `text` from `vars` (`$$` -> `$`) without indentation.
/// Returns false with `missing` set to the first unknown name (or "$" for an unmatched `$`).
bool ExpandTemplate(std::string_view text, const Printer::Vars& vars, std::string* out, std::string* missing);

/// Lays out rows of cells as aligned columns: every cell but the last of a row is padded to the
/// widest cell of its column; rows end with "\n". Rows may have different lengths.
std::string AlignColumns(const std::vector<std::vector<std::string>>& rows);

}  // namespace kse
